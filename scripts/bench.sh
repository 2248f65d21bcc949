#!/bin/bash
# make bench: our engine and Debian's LAMMPS paired in one run, on the same packings, with the
# host's CPU named. For each state (phi = 0.87, the paper's densest, and 0.8457, just above the
# frictionless phi_c ~ 0.8456 of N = 4000, where the study spends its time):
#   - bench_engine: 1 and 2 threads in one run, the speed-up and the host's ceiling;
#   - LAMMPS (pair granular, the same law; bench/lammps/in.shear.lmp) on the packing
#     bench_engine prepared, one process, the same timed steps;
#   - the ratio ours (one thread) / LAMMPS, against the goal of 5x, and the speed-up against
#     1.8x or 90% of the ceiling where that is lower (issue 42).
# Without lmp on the PATH the LAMMPS columns say so (scripts/setup-debian.sh installs it).
# Usage: scripts/bench.sh [BIN]   (env: N=4000 STEPS=20000 REPEAT=5 PHIS="0.87 0.8457")
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build/bin}
N=${N:-4000}; STEPS=${STEPS:-20000}; REPEAT=${REPEAT:-5}; PHIS=${PHIS:-"0.87 0.8457"}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cpu=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -1)
family=$(grep -m1 '^cpu family' /proc/cpuinfo | awk '{print $NF}')
simd=$(grep -m1 -o -w 'avx512f' /proc/cpuinfo || grep -m1 -o -w 'avx2' /proc/cpuinfo || echo sse2)
echo "host: $cpu (family $family, $simd), $(nproc) CPUs, $(date -u +%Y-%m-%dT%H:%MZ)"
echo "system: N = $N, mu = 0.01, gamma0 = 1e-3, omega = 1e-3, dt = 0.05, $STEPS timed steps"
printf '%-7s %-13s %-13s %-7s %-9s %-8s %-13s %-7s %s\n' phi ours_1thread lammps ratio speedup ceiling goal_speedup c/disk verdict
for phi in $PHIS; do
  out=$("$bin/bench_engine" --n "$N" --phi "$phi" --steps "$STEPS" --threads 2 --scaling \
        --repeat "$REPEAT" --lammps-data "$work/pack.data")
  one=$(sed -n 's/^particle-steps\/s (1 thread): //p' <<<"$out")
  speedup=$(sed -n 's/^speed-up: //p' <<<"$out")
  ceiling=$(sed -n 's/^ceiling ([^)]*): //p' <<<"$out")
  contacts=$(sed -n 's/.*contacts\/disk: \([0-9.]*\),.*/\1/p' <<<"$out")
  lammps=none
  if command -v lmp >/dev/null; then
    (cd "$work" && mkdir -p logs && cp "$here"/bench/lammps/*.lmp . &&
     lmp -in in.shear.lmp -var data pack.data -var mu 0.01 -var g0 1e-3 -var nper 125664 \
         -var nrun "$STEPS" -var nrelax 100 -var sout "$STEPS" -var thevery "$STEPS" \
         -var tag bench -log logs/bench.log > /dev/null)
    lammps=$(python3 - "$work/logs/bench.log" <<'PY'
import re, sys
t = open(sys.argv[1]).read()
m = list(re.finditer(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", t))[-1]
print(f"{int(m.group(3)) * int(m.group(4)) / float(m.group(1)):.4e}")
PY
)
  fi
  python3 - "$phi" "$one" "$lammps" "$speedup" "$ceiling" "$contacts" <<'PY'
import sys
phi, one, lammps, speedup, ceiling, contacts = sys.argv[1:]
one, speedup, ceiling = float(one), float(speedup), float(ceiling)
goal = min(1.8, 0.9 * ceiling)
ratio = "-" if lammps == "none" else f"{one / float(lammps):.2f}"
ok = (lammps == "none" or one / float(lammps) >= 5.0) and speedup >= goal
note = ("meets" if ok else "misses") + " the goal" + ("" if lammps != "none" else " (speed-up only: no lmp)")
print(f"{phi:<7} {one:<13.4e} {lammps:<13} {ratio:<7} {speedup:<9.2f} {ceiling:<8.2f} {goal:<13.2f} {contacts:<7} {note}")
PY
done
