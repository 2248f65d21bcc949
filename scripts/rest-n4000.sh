#!/usr/bin/env bash
# One N = 4000 compression per mu under the rule of rest (docs/rest.md, "N = 4000"): n4000's
# preset (seed 1, Delta phi = 1e-4, 0.75 to 0.87, states saved 0.80-0.86) with relax.rule = rest
# at its defaults; the mu run side by side, one thread each. Then the static phi_c (linear,
# find_phic) and check_rest (5000 tau) on the states the claims use: phi_c, the states just
# below it, and phi_c + the dphi of Figs 4, S1 and S4. Prints CPU seconds per stage and
# check_rest's rows; /usr/bin/time -v output in RESULTS/*.time.
#
# A compression keeps a checkpoint (every 10 min): the same command run again goes on from it.
# TIME_LIMIT=<seconds> stops each compression there with a fresh checkpoint (exit 4).
# COMPRESS_THREADS=<n> (default 1) threads per compression: the artifact is the same bit for bit.
# REST_SET="--set relax.force_tol=1e-2 --set relax.P_floor=1e-7" runs the rule at other
# tolerances (into another RESULTS: the .path files are per mu, not per tolerance).
# GEN_SET: sets of the generate run (default none); CHECK_SET: sets of check_rest (default the
# compression's). FIRE (docs/rest.md, "Relaxation by FIRE"), checked by today's dynamics:
#   FIRE="--set relax.rule=rest --set relax.method=fire"
#   GEN_SET="$FIRE" REST_SET="--set relax.method=fire --set compress.save_fine=[0.77,0.86]" \
#     CHECK_SET="--set relax.rule=rest --set relax.t_relax_min=1" scripts/rest-n4000.sh build/bin results/fire-n4000
#
#   scripts/rest-n4000.sh [BIN] [RESULTS] [MU...]    e.g. scripts/rest-n4000.sh build/bin
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=$(realpath "${1:-build/bin}")
ROOT=${2:-results/rest-n4000}
shift $(( $# > 2 ? 2 : $# ))
MUS=${*:-0.01 1.0}
PARAMS=$(realpath params/n4000.yaml)
REST="--set relax.rule=rest --set relax.t_relax_min=1 ${REST_SET:-}"
mkdir -p "$ROOT" && cd "$ROOT"
timed() { /usr/bin/time -v -o "$1.time" "${@:2}"; }
cpu() { awk -F': ' '/User time|System time/{s+=$2} END{printf "%.0f", s}' "$1.time"; }
scalar() { h5dump -y -d "/fit/scalars/$2/value" "$1" | awk '/^ *[-0-9.]/{print $1; exit}'; }

if [ ! -f "$(cat generate.path 2>/dev/null)" ]; then  # a stage always computes: generate once
  # shellcheck disable=SC2086
  timed generate "$BIN"/generate --params "$PARAMS" --root . --seed 1 --threads "${GEN_THREADS:-2}" \
    ${GEN_SET:-} > generate.path 2> generate.err
fi
gen=$(cat generate.path)
pids=()
for mu in $MUS; do
  # shellcheck disable=SC2086
  timed compress-mu$mu "$BIN"/compress --params "$PARAMS" --root . --in "$gen" --mu "$mu" \
    --threads "${COMPRESS_THREADS:-1}" $REST ${TIME_LIMIT:+--time-limit "$TIME_LIMIT"} \
    > compress-mu$mu.path 2>> compress-mu$mu.err &
  pids+=($!)
done
done_all=1
for p in "${pids[@]}"; do wait "$p" || done_all=0; done
if [ "$done_all" = 0 ]; then
  echo "a compression stopped (exit 4: paused at TIME_LIMIT with a checkpoint; run again)" >&2
  exit 4
fi
for mu in $MUS; do
  c=$(cat compress-mu$mu.path)
  # shellcheck disable=SC2086
  timed linear-mu$mu "$BIN"/linear --params "$PARAMS" --root . --in "$c" --threads 2 $REST \
    > linear-mu$mu.path 2> linear-mu$mu.err
  # shellcheck disable=SC2086
  f=$("$BIN"/find_phic --params "$PARAMS" --root . --in "$c" --linear "$(cat linear-mu$mu.path)" \
        --threads 2 $REST 2> find_phic-mu$mu.err)
  phic=$(scalar "$f" phi_c)
  printf "mu %s: phi_c %s Z0 %s; CPU s: generate %s compress %s linear %s\n" "$mu" "$phic" \
    "$(scalar "$f" Z0)" "$(cpu generate)" "$(cpu compress-mu$mu)" "$(cpu linear-mu$mu)"
  for d in -1e-3 -5e-4 -2e-4 -1e-4 0 1e-4 2e-4 2e-3 3e-3 2e-2; do
    phi=$(awk -v a="$phic" -v b="$d" 'BEGIN{printf "%.4f", a + b}')
    # shellcheck disable=SC2086
    "$BIN"/check_rest --params "$PARAMS" --root . --in "$c" --threads 2 ${CHECK_SET:-$REST} \
      --phi-min "$(awk -v p="$phi" 'BEGIN{print p - 5e-5}')" \
      --phi-max "$(awk -v p="$phi" 'BEGIN{print p + 5e-5}')" 2>> check_rest-mu$mu.err || true
  done | tee check_rest-mu$mu.tsv
done
