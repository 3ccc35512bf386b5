"""swarm-export LOG --mcap OUT.mcap: a run's LCM log (swarm.lcmlog) as MCAP
for Foxglove (topics: swarm/mcap_export.py). Exit 0 written, 2 bad input."""
import argparse
import os
import sys

from swarm.mcap_export import ExportError, export


def main(argv=None):
    p = argparse.ArgumentParser(prog="swarm-export", description=__doc__.split("\n")[0])
    p.add_argument("log", help="the run's LCM log, e.g. runs/default/swarm.lcmlog")
    p.add_argument("--mcap", required=True, metavar="OUT.mcap", help="MCAP file to write (Foxglove: File > Open)")
    a = p.parse_args(argv)
    if not os.path.isfile(a.log):
        print(f"swarm-export: {a.log}: no such file", file=sys.stderr)
        return 2
    try:
        counts = export(a.log, a.mcap)
    except ExportError as e:
        if os.path.exists(a.mcap):
            os.remove(a.mcap)  # no half-written file that looks like a result
        print(f"swarm-export: {e}", file=sys.stderr)
        return 2
    print(f"swarm-export: {a.mcap}: " + ", ".join(f"{t} {n}" for t, n in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
