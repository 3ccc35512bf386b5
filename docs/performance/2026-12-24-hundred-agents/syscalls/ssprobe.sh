#!/usr/bin/env bash
# ssprobe.sh BIN N SECONDS AT OUT: which UDP sockets fill up in a real-time run.
bin=$1 n=$2 secs=$3 at=$4 out=$5
rm -rf "$out"; mkdir -p "$out"
"$bin/swarm-launch" config/scenarios/scale_grid.yaml --agents "$n" --mode realtime --duration "$secs" \
   --no-report --allow-incomplete-log --quiet --out "$out/run" > "$out/launch.txt" 2>&1 &
lp=$!
sleep "$at"
ss -u -a -n -m -p > "$out/ss.txt" 2>&1
wait $lp
