#!/usr/bin/env python3
"""Plots what one agent costs against N from swarm-bench-system's JSON:
per-agent CPU, messages received and wake-ups per second (median agent, the
busiest agent as error bar top), and the simulator's tick cost per drone.

    plot_scale.py SWEEP_JSON OUT_PNG

Points that were not measured (their "error" is set) are left out and named
in the title. Uses gnuplot (Debian's gnuplot-nox)."""
import json
import subprocess
import sys
import tempfile


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sweep_path, png = sys.argv[1], sys.argv[2]
    points = json.load(open(sweep_path))["points"]
    measured = [p for p in points if not p.get("error")]
    missing = [str(p["agents"]) for p in points if p.get("error")]
    if not measured:
        sys.exit(f"plot_scale: no measured point in {sweep_path}")
    rows = []
    for p in measured:
        cpu, rx, wk = p["cpu_per_agent_cores"], p["receive_rate_per_agent_hz"], p["wakeups_per_agent_hz"]
        per_drone_us = p["sim_tick_cost_us"]["mean"] / max(1, p["physical_drones"])
        rows.append(f'{p["agents"]} {100 * cpu["median"]} {100 * cpu["max"]} {rx["median"]} {rx["max"]} '
                    f'{wk["median"]} {wk["max"]} {per_drone_us}')
    title = "not measured: N = " + ", ".join(missing) if missing else "every point measured"
    with tempfile.NamedTemporaryFile("w", suffix=".dat", delete=False) as data:
        data.write("# N cpu% cpu%max rx/s rx/s-max wake/s wake/s-max sim-us-per-drone\n" + "\n".join(rows) + "\n")
    script = f"""
set terminal pngcairo size 1200,800 font ',10'
set output '{png}'
set multiplot layout 2,2 title "Cost per agent against N (swarm-bench-system, real time; {title})"
set logscale x 2
set xlabel 'agents N'
set grid
set key top left
set style data linespoints
set title 'CPU per agent [% of one core]'
plot '{data.name}' u 1:2:2:3 w yerrorlines t 'median (bar: busiest agent)'
set title 'messages received per agent per second'
plot '{data.name}' u 1:4:4:5 w yerrorlines t 'median (bar: busiest agent)'
set title 'wake-ups per agent per second (voluntary context switches)'
plot '{data.name}' u 1:6:6:7 w yerrorlines t 'median (bar: busiest agent)'
set title 'simulator tick cost per physical drone [us]'
plot '{data.name}' u 1:8 t 'mean tick cost / drones'
unset multiplot
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


if __name__ == "__main__":
    main()
