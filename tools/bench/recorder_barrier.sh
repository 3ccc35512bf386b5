#!/bin/sh
# The simulator's lockstep figure with the recorder in the barrier (the
# default: swarm-record, the log holds every tick before the next starts)
# beside the figure without it (the stock lcm-logger outside the barrier):
# the paper's 7 agents, 150 s, twice each, alternating.
#   tools/bench/recorder_barrier.sh > docs/results/recorder_barrier_lockstep.txt
# Needs root (a private network namespace per run: tests/netns_run.sh).
set -eu
cd "$(dirname "$0")/../.."
out=${OUT:-/tmp/recorder_barrier}
echo "# $(date -u +%FT%TZ), $(nproc) cores, load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# per run: tests/netns_run.sh build/bin/swarm-launch config/scenarios/paper_free_space.yaml --mode lockstep --duration 150 --no-report --quiet --out DIR [--no-recorder-barrier]"
echo "# x: the simulator's own figure (simulated time / wall time of its loop); whole command: swarm-launch from start to exit"
for i in 1 2; do
  for mode in barrier outside; do
    extra=""
    [ "$mode" = outside ] && extra="--no-recorder-barrier"
    d=$out/$mode-$i
    rm -rf "$d"
    mkdir -p "$out"
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    tests/netns_run.sh build/bin/swarm-launch config/scenarios/paper_free_space.yaml --mode lockstep --duration 150 \
      --no-report --quiet --out "$d" $extra > "$d.out" 2>&1 || true
    end=$(date +%s.%N)
    echo "run $i, recorder $mode: $(grep 'swarm-sim: done' "$d/logs/sim.log" | sed 's/.*done: //;s/, commands.*//');" \
         "whole command $(echo "$end - $start" | bc) s wall; $(tail -n 1 "$d.out")"
  done
done
