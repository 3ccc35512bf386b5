#!/usr/bin/env bash
# Copies the raw output of one tools/swarm-bench run (its --out folder) into a
# folder under docs/performance/, without the flight logs (tens of MB):
#   docs/performance/collect.sh runs/bench-1 docs/performance/2026-12-17-run1
set -euo pipefail
src="$1" dst="$2"
mkdir -p "$dst/lockstep-paper"
cp "$src"/*.json "$src"/*.txt "$dst"/
for f in metrics.json log_audit.json; do
  [ -f "$src/lockstep-paper/$f" ] && cp "$src/lockstep-paper/$f" "$dst/lockstep-paper/"
done
[ -f "$src.out" ] && cp "$src.out" "$dst/swarm-bench.out"
[ -f "$src.load" ] && cp "$src.load" "$dst/load.txt"
true
