"""A run's LCM log (swarm.lcmlog) as pandas data frames, one per channel.

    from swarm.log_frames import read_log
    frames = read_log("runs/default/swarm.lcmlog")
    poses = frames["SWARM_POSE_4"]          # one row per message
    poses[["t_s", "p_W_0", "p_W_1", "p_W_2"]]

Columns: `log_utime` (the logger's wall-clock receive time [us]), `t_s`
(the message's own utime in seconds, when it has one), then the message's
fields: fixed-size numeric arrays are split into columns (p_W -> p_W_0..2,
A[3][3] -> A_0_0..A_2_2), nested messages are prefixed (state.p_W_0), and
variable-length arrays (range beams) stay lists in one column.
"""
import lcm
import pandas as pd

from swarm import types


def _flatten(msg, prefix, row):
    for name in msg.__slots__:
        value = getattr(msg, name)
        key = prefix + name
        if hasattr(value, "__slots__"):
            _flatten(value, key + ".", row)
        elif isinstance(value, (list, tuple)) and _fixed_size(msg, name):
            for i, inner in enumerate(value):
                if isinstance(inner, (list, tuple)):
                    for j, v in enumerate(inner):
                        row[f"{key}_{i}_{j}"] = v
                else:
                    row[f"{key}_{i}"] = inner
        else:
            row[key] = list(value) if isinstance(value, tuple) else value


def _fixed_size(msg, name):
    """Whether the array field has a size fixed by the type (p_W[3]), not by
    another field (dir_W[num_beams]): only those are split into columns, so
    every row of a channel has the same columns."""
    return len(getattr(type(msg)(), name)) > 0


def read_log(path, channels=None):
    """{channel: DataFrame} for every channel of the log at `path` (or only
    those in `channels`). Messages no swarmmsg type decodes are counted in
    frames' attrs["undecoded"] of the channel they came on and left out."""
    rows = {}
    undecoded = {}
    log = lcm.EventLog(path, "r")
    try:
        for event in log:
            if channels is not None and event.channel not in channels:
                continue
            msg = types.decode(event.data)
            if msg is None:
                undecoded[event.channel] = undecoded.get(event.channel, 0) + 1
                continue
            row = {"log_utime": event.timestamp}
            if hasattr(msg, "utime"):
                row["t_s"] = msg.utime * 1e-6
            _flatten(msg, "", row)
            rows.setdefault(event.channel, []).append(row)
    finally:
        log.close()
    frames = {ch: pd.DataFrame(r) for ch, r in rows.items()}
    for ch, n in undecoded.items():
        frames.setdefault(ch, pd.DataFrame()).attrs["undecoded"] = n
    return frames
