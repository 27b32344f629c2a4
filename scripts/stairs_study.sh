#!/usr/bin/env bash
# Where the optimum moves over stairs (docs/results.md, "Stairs"): the Dog V2 femur optimized for SMAV
# and PZR on tasks/stairs.toml (three 5 cm steps up, three down), beside the same runs on Table I's flat
# tasks (docs/results/runs), every optimum and the flat ones run over the stairs in both engines (MuJoCo:
# one box a step). Runs resume where they stopped.
#   bash scripts/stairs_study.sh [OUT_DIR]      (default docs/results/terrain)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results/terrain}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
mkdir -p "$OUT"
both() {  # NAME ROBOT DESIGN: the design over the stairs, in our simulator and in MuJoCo
  "$LEGOPT" evaluate --robot "$2" --design "$3" --tasks tasks/stairs.toml --json > "$OUT/$1.stairs-evaluate.json" || true
  "$LEGOPT" validate --robot "$2" --design "$3" --tasks tasks/stairs.toml --task all --json \
    > "$OUT/$1.stairs-validate.json" || true  # a fall is a finding, recorded in the JSON
}
for metric in SMAV PZR; do
  name=femur-$metric-stairs
  if [ -f "$OUT/$name/result.json" ]; then :
  elif [ -f "$OUT/$name/config.json" ]; then "$LEGOPT" optimize --out "$OUT/$name" --resume
  else "$LEGOPT" optimize --robot dog-v2-femur --metric "${metric,,}" --tasks tasks/stairs.toml --out "$OUT/$name"; fi
  "$LEGOPT" table "$OUT/$name" > "$OUT/$name.txt"
  both "$name" dog-v2-femur "$OUT/$name/design.json"
  both "V2-femur-$metric" dog-v2-femur "docs/results/runs/V2-femur-$metric/design.json"
done
