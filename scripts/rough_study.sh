#!/usr/bin/env bash
# Where the optimum moves over rough ground (docs/results.md, "Rough ground"): the Dog V2 femur optimized
# for SMAV and PZR on tasks/rough.toml (a trot and a walk over 1.5 cm RMS), beside the same runs on Table
# I's flat tasks (docs/results/runs), every optimum and the flat ones run over the rough ground in both
# engines (MuJoCo: its hfield). Runs resume where they stopped.
#   bash scripts/rough_study.sh [OUT_DIR]      (default docs/results/terrain)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results/terrain}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
mkdir -p "$OUT"
both() {  # NAME ROBOT DESIGN: the design over the rough ground, in our simulator and in MuJoCo
  "$LEGOPT" evaluate --robot "$2" --design "$3" --tasks tasks/rough.toml --json > "$OUT/$1.rough-evaluate.json" || true
  "$LEGOPT" validate --robot "$2" --design "$3" --tasks tasks/rough.toml --task all --json \
    > "$OUT/$1.rough-validate.json" || true  # a fall is a finding, recorded in the JSON
}
for metric in SMAV PZR; do
  name=femur-$metric-rough
  if [ -f "$OUT/$name/result.json" ]; then :
  elif [ -f "$OUT/$name/config.json" ]; then "$LEGOPT" optimize --out "$OUT/$name" --resume
  else "$LEGOPT" optimize --robot dog-v2-femur --metric "${metric,,}" --tasks tasks/rough.toml --out "$OUT/$name"; fi
  "$LEGOPT" table "$OUT/$name" > "$OUT/$name.txt"
  both "$name" dog-v2-femur "$OUT/$name/design.json"
  both "V2-femur-$metric" dog-v2-femur "docs/results/runs/V2-femur-$metric/design.json"
done
