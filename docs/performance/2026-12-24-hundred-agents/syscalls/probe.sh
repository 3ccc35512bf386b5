#!/usr/bin/env bash
# probe.sh BIN N SECONDS OUT: real-time scale_grid run; per-thread context
# switches and CPU of agents, simulator and logger over a window; strace -c
# of one agent and perf of the simulator for 3 s.
set -u
bin=$1 n=$2 secs=$3 out=$4
mkdir -p "$out"
"$bin/swarm-launch" config/scenarios/scale_grid.yaml --agents "$n" --mode realtime --duration "$secs" \
   --no-report --allow-incomplete-log --quiet --out "$out/run" > "$out/launch.txt" 2>&1 &
lp=$!
sleep $(( 3 + n / 25 ))
a=$(pgrep -x swarm-agent | sed -n "$(( n / 2 ))p"); s=$(pgrep -x swarm-sim)
timeout -s INT 3 strace -c -f -p "$a" -o "$out/strace_agent.txt" >/dev/null 2>&1 &
timeout -s INT 3 strace -c -f -p "$s" -o "$out/strace_sim.txt" >/dev/null 2>&1 &
wait %2 %3 2>/dev/null
perf record -q -F 499 -g -p "$s" -o "$out/perf_sim.data" -- sleep 3 >/dev/null 2>&1
snap() {
  for p in $(pgrep -x swarm-agent) $(pgrep -x swarm-sim) $(pgrep -x lcm-logger); do
    for t in /proc/$p/task/*; do
      echo "$(cat /proc/$p/comm) $p $(basename $t) $(grep -E '^(voluntary|nonvoluntary)_ctxt' $t/status | awk '{print $2}' | tr '\n' ' ') $(awk '{print $14+$15}' $t/stat)"
    done
  done
}
t0=$(date +%s.%N); snap > "$out/ctx0.txt"; sleep 4; t1=$(date +%s.%N); snap > "$out/ctx1.txt"
echo "$t0 $t1" > "$out/window.txt"
wait $lp
echo "launch exit $?" >> "$out/launch.txt"
perf report -i "$out/perf_sim.data" --stdio --no-children --percent-limit 1.5 2>/dev/null | grep -v "^$" | head -60 > "$out/perf_sim.txt"
python3 - "$out" <<'PY'
import sys,collections
d=sys.argv[1]
t0,t1=map(float,open(d+'/window.txt').read().split()); w=t1-t0
def rd(f):
  r={}
  for l in open(f):
    x=l.split()
    if len(x)<6: continue
    r[(x[0],x[1],x[2])]=(int(x[3]),int(x[4]),int(x[5]))
  return r
a,b=rd(d+'/ctx0.txt'),rd(d+'/ctx1.txt')
agg=collections.defaultdict(lambda:[0,0,0,0,set()])
for k,v in b.items():
  if k not in a: continue
  role=k[0]+(" main" if k[1]==k[2] else " thread")
  g=agg[role]; g[0]+=v[0]-a[k][0]; g[1]+=v[1]-a[k][1]; g[2]+=v[2]-a[k][2]; g[3]+=1; g[4].add(k[1])
print(f"window {w:.2f} s (snapshots of every thread, so +-the time a snapshot takes)")
for role,g in sorted(agg.items()):
  n=len(g[4])
  print(f"{role:22s} procs {n:4d} threads {g[3]:4d}: per process per s: voluntary {g[0]/n/w:8.1f} involuntary {g[1]/n/w:7.1f} cpu {g[2]/n/w:5.2f}% ")
PY
