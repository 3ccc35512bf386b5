#!/usr/bin/env bash
# The whole command's real-time factor (issue 15), as committed beside it:
#   docs/performance/2026-12-17-whole-command/run.sh OUT_PREFIX LABEL [swarm-launch options...]
# Runs the paper's free-space scenario (7 agents, 40 s, lockstep, swarm-record
# in the barrier) through swarm-launch inside a private network namespace and
# prints uptime before and after (the machine is shared: the load is part of
# the figure).
set -euo pipefail
prefix=$1; label=$2; shift 2
echo "== $label: $(date -u +%FT%TZ)"
echo "uptime before: $(uptime)"
echo "command: tests/netns_run.sh build/bin/swarm-launch config/scenarios/paper_free_space.yaml --out ${prefix}-${label} $*"
/usr/bin/time -f "time: %e s wall, %U s user, %S s sys (whole command, netns included)" \
  tests/netns_run.sh build/bin/swarm-launch config/scenarios/paper_free_space.yaml --out "${prefix}-${label}" "$@" 2>&1
echo "uptime after: $(uptime)"
echo "report: $(cat "${prefix}-${label}/logs/report.log" | grep -E 'report: read|log size' | tr '\n' ' ')"
echo "log: $(stat -c %s "${prefix}-${label}/swarm.lcmlog") bytes"
