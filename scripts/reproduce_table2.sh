#!/usr/bin/env bash
# Reproduce the paper's Table II and Fig. 5 with legopt: the Dog V2 femur study (SMAV, PZR),
# the six Dog V3 runs from DESIGN.md's initial designs, and the Dog V2 baseline.
# The runs are one sweep (examples/table2.toml), resumable: rerunning this script continues
# unfinished runs and keeps finished ones.
#   bash scripts/reproduce_table2.sh
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=docs/results/runs   # examples/table2.toml's out
LEGOPT=${LEGOPT:-.venv/bin/legopt}

# the eight runs, on worker processes (one per core); resumable
"$LEGOPT" sweep examples/table2.toml

V3_RUNS="$RUNS/V3-SMAV+ $RUNS/V3-SMAV $RUNS/V3-PQ+ $RUNS/V3-PQ $RUNS/V3-PZR+ $RUNS/V3-PZR"
"$LEGOPT" table --baseline $V3_RUNS > docs/results/table2.txt
"$LEGOPT" table --baseline $V3_RUNS --csv > docs/results/table2.csv
"$LEGOPT" table "$RUNS/V2-femur-SMAV" "$RUNS/V2-femur-PZR" > docs/results/femur.txt
"$LEGOPT" draw $V3_RUNS --out docs/results/fig5_v3.png
"$LEGOPT" draw "$RUNS/V2-femur-SMAV" "$RUNS/V2-femur-PZR" --out docs/results/fig5_femur.png
