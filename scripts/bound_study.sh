#!/usr/bin/env bash
# A dynamic design study (issue 31, deliverable 4; docs/results.md, "Bounds, pronks and jumps"): Dog V3's
# legs optimized for PZR on a bound under the centroidal MPC (tasks/bound.toml), with the exact adjoint
# gradient through the MPC's plans; its start and its optimum then bound in both engines, and the
# optimum runs Table I's flat tasks beside the start. Runs resume where they stopped.
#   bash scripts/bound_study.sh [OUT_DIR]      (default docs/results/dynamic)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results/dynamic}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
mkdir -p "$OUT"
name=V3-PZR-bound
if [ -f "$OUT/$name/result.json" ]; then :
elif [ -f "$OUT/$name/config.json" ]; then "$LEGOPT" optimize --out "$OUT/$name" --resume
else "$LEGOPT" optimize --robot dog-v3 --metric pzr --tasks tasks/bound.toml --out "$OUT/$name"; fi
"$LEGOPT" table "$OUT/$name" > "$OUT/$name.txt"
for design in start optimum; do  # the start is Dog V3's defaults; a fall is a finding, recorded in the JSON
  d=(); [ $design = optimum ] && d=(--design "$OUT/$name/design.json")
  "$LEGOPT" evaluate --robot dog-v3 "${d[@]}" --tasks tasks/bound.toml --json > "$OUT/$name.$design-evaluate.json" || true
  "$LEGOPT" validate --robot dog-v3 "${d[@]}" --tasks tasks/bound.toml --task all --json \
    > "$OUT/$name.$design-validate.json" || true
  "$LEGOPT" evaluate --robot dog-v3 "${d[@]}" --json > "$OUT/$name.$design-table1-evaluate.json" || true
  "$LEGOPT" validate --robot dog-v3 "${d[@]}" --task all --json > "$OUT/$name.$design-table1-validate.json" || true
done
