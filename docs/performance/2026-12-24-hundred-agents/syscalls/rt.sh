#!/usr/bin/env bash
# rt.sh BIN N SECONDS OUT: one real-time scale_grid run, its summary lines.
bin=$1 n=$2 secs=$3 out=$4
rm -rf "$out"; mkdir -p "$out"
"$bin/swarm-launch" config/scenarios/scale_grid.yaml --agents "$n" --mode realtime --duration "$secs" \
   --no-report --allow-incomplete-log --out "$out/run" > "$out/launch.txt" 2>&1
echo "exit $?" >> "$out/launch.txt"
grep -E "whole command|log complete|run incomplete|deadline|miss|exit" "$out/launch.txt" | cut -c1-400
