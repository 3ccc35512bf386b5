#!/usr/bin/env bash
# cpu.sh BIN N SECONDS OUT: real-time scale_grid run; sample.py over 4 s after warm-up.
set -u
bin=$1 n=$2 secs=$3 out=$4
rm -rf "$out"; mkdir -p "$out"
"$bin/swarm-launch" config/scenarios/scale_grid.yaml --agents "$n" --mode realtime --duration "$secs" \
   --no-report --allow-incomplete-log --quiet --out "$out/run" > "$out/launch.txt" 2>&1 &
lp=$!
sleep $(( 4 + n / 25 ))
python3 "$(dirname "$0")/sample.py" 4 > "$out/sample.txt"
wait $lp
grep -E "whole command|log complete|run incomplete" "$out/launch.txt" | cut -c1-300
cat "$out/sample.txt"
