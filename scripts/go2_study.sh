#!/usr/bin/env bash
# The Unitree Go2 (robots/go2.toml) optimized for SMAV, validated in MuJoCo beside the stock robot,
# with drawings of its front and hind legs (docs/results.md, "Your own robot: the Go2").
#   bash scripts/go2_study.sh [OUT_DIR]      (default docs/results/robots)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results/robots}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
mkdir -p "$OUT"
if [ -f "$OUT/go2-SMAV/config.json" ]; then
  "$LEGOPT" optimize --out "$OUT/go2-SMAV" --resume
else
  "$LEGOPT" optimize --robot robots/go2.toml --metric smav --out "$OUT/go2-SMAV"
fi
"$LEGOPT" table "$OUT/go2-SMAV" > "$OUT/go2-SMAV.txt"
"$LEGOPT" evaluate --robot robots/go2.toml --json > "$OUT/go2-stock.evaluate.json"
"$LEGOPT" validate --robot robots/go2.toml --task all --json > "$OUT/go2-stock.validate.json"
"$LEGOPT" validate --robot robots/go2.toml --design "$OUT/go2-SMAV/design.json" --task all --json > "$OUT/go2-SMAV.validate.json"
"$LEGOPT" draw "$OUT/go2-SMAV" --leg FL --out "$OUT/go2_front_leg.png"
"$LEGOPT" draw "$OUT/go2-SMAV" --leg HL --out "$OUT/go2_hind_leg.png"
