#!/usr/bin/env bash
# Where the Go2's length optimum moves once its legs must climb stairs (docs/results.md, "Stairs";
# issue 32's study 4a): its four lengths optimized for SMAV and PZR on tasks/go2-stairs.toml (Table I at
# its scale plus three 10 cm steps up and three down), beside the same runs on Table I alone
# (docs/results/robots/go2-SMAV, docs/results/terrain/go2-PZR-flat), every optimum run on the stairs
# set in both engines. Runs resume where they stopped.
#   bash scripts/go2_stairs_study.sh [OUT_DIR]      (default docs/results/terrain)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results/terrain}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
TASKS=tasks/go2-stairs.toml
mkdir -p "$OUT"
both() {  # NAME [DESIGN]: the design (none: the stock Go2) on the stairs set, in our simulator and in MuJoCo
  local design=(${2:+--design "$2"})
  "$LEGOPT" evaluate --robot robots/go2.toml "${design[@]}" --tasks $TASKS --json > "$OUT/$1.go2-stairs-evaluate.json" || true
  "$LEGOPT" validate --robot robots/go2.toml "${design[@]}" --tasks $TASKS --task all --json \
    > "$OUT/$1.go2-stairs-validate.json" || true  # a fall is a finding, recorded in the JSON
}
for metric in SMAV PZR; do
  name=go2-$metric-stairs
  if [ -f "$OUT/$name/result.json" ]; then :
  elif [ -f "$OUT/$name/config.json" ]; then "$LEGOPT" optimize --out "$OUT/$name" --resume
  else "$LEGOPT" optimize --robot robots/go2.toml --metric "${metric,,}" --tasks $TASKS --out "$OUT/$name"; fi
  "$LEGOPT" table "$OUT/$name" > "$OUT/$name.txt"
  both "$name" "$OUT/$name/design.json"
done
both go2-SMAV-flat docs/results/robots/go2-SMAV/design.json
both go2-PZR-flat "$OUT/go2-PZR-flat/design.json"
both go2-stock
