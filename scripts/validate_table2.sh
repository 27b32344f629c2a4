#!/usr/bin/env bash
# MuJoCo check of Table II: the Dog V2 baseline and the six optimized Dog V3 designs on all four
# tasks, their weighted metrics beside our simulator's, and the Fig. 6 stride plot.
#   bash scripts/validate_table2.sh [RUNS_DIR]      (default docs/results/runs; run reproduce_table2.sh first)
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-docs/results/runs}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
OUT=docs/results/mujoco
mkdir -p "$OUT"
echo '{"robot": "dog-v2", "params": {}}' > "$OUT/Dog-V2.json"
"$LEGOPT" validate --robot dog-v2 --task all --json > "$OUT/Dog-V2.validate.json"
DESIGNS="$OUT/Dog-V2.json"
for run in V3-SMAV+ V3-SMAV V3-PQ+ V3-PQ V3-PZR+ V3-PZR; do
  "$LEGOPT" validate --robot dog-v3 --design "$RUNS/$run/design.json" --task all --json > "$OUT/$run.validate.json"
  DESIGNS="$DESIGNS $RUNS/$run/design.json"
done
"$LEGOPT" validate --stride-plot $DESIGNS --out docs/results/fig6_mujoco.png > docs/results/fig6_mujoco.txt
.venv/bin/python scripts/mujoco_column.py "$OUT" "$RUNS" > docs/results/mujoco_column.md
