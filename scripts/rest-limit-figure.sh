#!/usr/bin/env bash
# The protocol figure (phi_c against the relaxation per step) of every compression a results root
# holds a find_phic of: the by-hand runs of scripts/rest-convergence.sh (docs/rest.md, "Does
# phi_c(mu) have a quasi-static limit?"), rendered by the pipeline's own render stage from a
# manifest written here (every find_phic in the group phic, with its compression).
#
#   scripts/rest-limit-figure.sh [BIN] [RESULTS] [OUT]   e.g. scripts/rest-limit-figure.sh build/bin results/qs figures/gallery-rest-limit
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/bin}
ROOT=${2:-results/rest-convergence}
OUT=${3:-figures/gallery-rest-limit}
MANIFEST=$ROOT/manifests/protocol.txt
mkdir -p "$ROOT/manifests" "$OUT"
{
  echo "# fricjam manifest 1"
  echo "product protocol"
  echo "preset rest_convergence"
  for f in "$ROOT"/store/find_phic/*.h5; do
    compress=$(h5dump -a /input_keys "$f" | grep -o '"[0-9a-f]\{64\}"' | head -1 | tr -d '"')
    echo "input phic find_phic $(basename "$f" .h5)"
    echo "input compress compress $compress"
  done
} > "$MANIFEST.tmp"
mv "$MANIFEST.tmp" "$MANIFEST"
"$BIN"/render --manifest "$MANIFEST" --script figures/protocol.gp --out-dir "$OUT" --root "$ROOT"
