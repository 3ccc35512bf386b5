"""A run's LCM log event by event, with one error type for a log that cannot
be opened or read (swarm-export and swarm-view report it and exit 2)."""
import lcm


def events(path, error):
    """Yields the log's events (channel, data, timestamp); raises `error`
    (an Exception class) with a message naming the file when it cannot be
    opened or is not a readable LCM log."""
    try:
        log = lcm.EventLog(path, "r")
    except (IOError, OSError, ValueError) as e:
        raise error(f"{path}: cannot open the LCM log ({e})")
    try:
        yield from log
    except (IOError, OSError, ValueError) as e:
        raise error(f"{path}: not a readable LCM log ({e})")
    finally:
        log.close()
