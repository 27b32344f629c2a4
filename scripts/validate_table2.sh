#!/usr/bin/env bash
# MuJoCo check of Table II: the Dog V2 baseline and the six optimized Dog V3 designs on all four
# tasks, their weighted metrics beside our simulator's, the Fig. 6 stride plot, and the four
# initial V3 designs on all four tasks (docs/results/mujoco/initial/).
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
# the Table II initial designs (exact parallelograms: exported with their guide links)
mkdir -p "$OUT/initial"
for preset in V3-SMAV+ V3-SMAV V3-PQ V3-PZR+; do
  .venv/bin/python -c "import json, sys; from legopt.designs import get_robot; \
print(json.dumps({'robot': 'dog-v3', 'params': dict(get_robot('dog-v3').presets[sys.argv[1]])}))" "$preset" > "$OUT/initial/$preset.json"
  "$LEGOPT" validate --robot dog-v3 --design "$OUT/initial/$preset.json" --task all --json > "$OUT/initial/$preset.validate.json"
done
"$LEGOPT" validate --stride-plot $DESIGNS --out docs/results/fig6_mujoco.png > docs/results/fig6_mujoco.txt
.venv/bin/python scripts/mujoco_column.py "$OUT" "$RUNS" > docs/results/mujoco_column.md
