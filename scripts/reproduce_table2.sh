#!/usr/bin/env bash
# Reproduce the paper's Table II and Fig. 5 with legopt: the Dog V2 femur study (SMAV, PZR),
# the six Dog V3 runs from DESIGN.md's initial designs, and the Dog V2 baseline.
# Each run is resumable: rerunning this script continues unfinished runs and skips finished ones.
#   bash scripts/reproduce_table2.sh [RUNS_DIR]      (default docs/results/runs)
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-docs/results/runs}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
mkdir -p "$RUNS"

run() {  # NAME, then the optimize arguments
  local name=$1; shift
  if [ -f "$RUNS/$name/config.json" ]; then
    "$LEGOPT" optimize --out "$RUNS/$name" --resume
  else
    "$LEGOPT" optimize --out "$RUNS/$name" "$@"
  fi
}

run V3-SMAV+ --robot dog-v3 --metric smav --init V3-SMAV+ --fix a2,xi
run V3-SMAV  --robot dog-v3 --metric smav --init V3-SMAV
run V3-PQ+   --robot dog-v3 --metric pq   --init V3-PQ+   --fix a2,xi
run V3-PQ    --robot dog-v3 --metric pq   --init V3-PQ
run V3-PZR+  --robot dog-v3 --metric pzr  --init V3-PZR+  --fix a2,xi
run V3-PZR   --robot dog-v3 --metric pzr  --init V3-PZR
run V2-femur-SMAV --robot dog-v2-femur --metric smav
run V2-femur-PZR  --robot dog-v2-femur --metric pzr

V3_RUNS="$RUNS/V3-SMAV+ $RUNS/V3-SMAV $RUNS/V3-PQ+ $RUNS/V3-PQ $RUNS/V3-PZR+ $RUNS/V3-PZR"
"$LEGOPT" table --baseline $V3_RUNS > docs/results/table2.txt
"$LEGOPT" table --baseline $V3_RUNS --csv > docs/results/table2.csv
"$LEGOPT" table "$RUNS/V2-femur-SMAV" "$RUNS/V2-femur-PZR" > docs/results/femur.txt
"$LEGOPT" draw $V3_RUNS --out docs/results/fig5_v3.png
"$LEGOPT" draw "$RUNS/V2-femur-SMAV" "$RUNS/V2-femur-PZR" --out docs/results/fig5_femur.png
