#!/usr/bin/env bash
# dropwatch.sh OUT: swarm-bench-system 100 agents 15 s; samples /proc/net/udp
# drops per socket every second and maps socket inodes to processes.
out=$1; mkdir -p "$out"
build/bin/swarm-bench-system --agents 100 --duration 15 --lockstep-duration 0 --run-root "$out/runs" --json "$out/s.json" > "$out/s.txt" 2>&1 &
bp=$!
i=0
while kill -0 $bp 2>/dev/null; do
  awk 'NR>1 && $NF>0 {print $10, $2, $NF}' /proc/net/udp > "$out/udp-$i.txt"   # inode local_address drops
  if [ -s "$out/udp-$i.txt" ]; then
    for ino in $(awk '{print $1}' "$out/udp-$i.txt"); do
      p=$(ls -l /proc/[0-9]*/fd 2>/dev/null | grep -l "socket:\[$ino\]" 2>/dev/null | head -1)
      for d in /proc/[0-9]*; do ls -l $d/fd 2>/dev/null | grep -q "socket:\[$ino\]" && { echo "$ino $(cat $d/comm) ${d#/proc/} $(ls -l $d/task | wc -l)"; break; }; done
    done > "$out/owners-$i.txt"
  fi
  i=$((i+1)); sleep 1
done
sed -n '/^  100 /p' "$out/s.txt"
ls "$out" | grep -c owners
