#!/usr/bin/env bash
# The rate-convergence table of docs/rest.md: phi_c and Z0 (static, SPEC §7) of N = 1000
# compressions at mu = 0.01 and 1, seeds 1-3, under the cold rule (t_relax_min = 20, 100 tau;
# RULE_ORDER=cold-1000 for 1000 tau, ~0.5 CPU h a compression) and the rule of rest at two
# tolerances ten times apart. Runs the stages by hand into
# RESULTS (default results/rest-convergence); prints one tab-separated row per compression.
#
# MUS and SEEDS choose a part of the table (default "0.01 1.0" and "1 2 3"), e.g. to run the two
# mu side by side: MUS=1.0 RULE_ORDER=cold-1000 SEEDS=1 scripts/rest-convergence.sh &
#
#   scripts/rest-convergence.sh [BIN] [RESULTS]      e.g. scripts/rest-convergence.sh build/bin
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/bin}
ROOT=${2:-results/rest-convergence}
PARAMS=$ROOT/rest-convergence.yaml
mkdir -p "$ROOT"
# The quick preset at N = 1000 with the paper's Delta phi, states saved from 0.80 to 0.86.
sed -e 's/^preset: quick/preset: rest_convergence/' -e 's/N: 500/N: 1000/' \
    -e 's/delta_phi: 5.0e-4/delta_phi: 1.0e-4/' -e 's/save_fine: \[0.80, 0.88\]/save_fine: [0.80, 0.86]/' \
    -e 's/phi_max: 0.88/phi_max: 0.86/' params/quick.yaml > "$PARAMS"
scalar() { h5dump -y -d "/fit/scalars/$2/value" "$1" | awk '/^ *[-0-9.]/{print $1; exit}'; }
declare -A RULES=(
  [cold-20]="--set relax.t_relax_min=20"
  [cold-100]="--set relax.t_relax_min=100"
  [cold-1000]="--set relax.t_relax_min=1000"
  [rest-1e-2]="--set relax.rule=rest --set relax.t_relax_min=1 --set relax.force_tol=1e-2 --set relax.P_floor=1e-7"
  [rest-1e-3]="--set relax.rule=rest --set relax.t_relax_min=1 --set relax.force_tol=1e-3 --set relax.P_floor=1e-8"
  [rest-1e-9]="--set relax.rule=rest --set relax.t_relax_min=1 --set relax.force_tol=1e-3 --set relax.P_floor=1e-9"
  [rest-1e-10]="--set relax.rule=rest --set relax.t_relax_min=1 --set relax.force_tol=1e-3 --set relax.P_floor=1e-10"
)
printf "rule\tmu\tseed\tphi_c\tZ0\tcompress_wall_s\n"
for rule in ${RULE_ORDER:-rest-1e-3 rest-1e-2 cold-20 cold-100}; do
  for mu in ${MUS:-0.01 1.0}; do
    for seed in ${SEEDS:-1 2 3}; do
      gen=$(cat "$ROOT/generate-seed$seed.path" 2>/dev/null || true)
      if [ ! -f "$gen" ]; then  # a stage always computes: generate each seed once
        gen=$("$BIN"/generate --params "$PARAMS" --root "$ROOT" --seed $seed --threads 1 2>/dev/null)
        echo "$gen" > "$ROOT/generate-seed$seed.path"
      fi
      t0=$(date +%s.%N)
      # shellcheck disable=SC2086
      c=$("$BIN"/compress --params "$PARAMS" --root "$ROOT" --in "$gen" --mu $mu --threads 1 \
            ${RULES[$rule]} 2>/dev/null)
      t1=$(date +%s.%N)
      l=$("$BIN"/linear --params "$PARAMS" --root "$ROOT" --in "$c" --threads 1 2>/dev/null)
      f=$("$BIN"/find_phic --params "$PARAMS" --root "$ROOT" --in "$c" --linear "$l" --threads 1 2>/dev/null)
      printf "%s\t%s\t%s\t%s\t%s\t%.0f\n" $rule $mu $seed "$(scalar "$f" phi_c)" "$(scalar "$f" Z0)" \
        "$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b - a}')"
    done
  done
done
