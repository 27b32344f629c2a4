#!/usr/bin/env bash
# Where the optimum moves on sloping ground (docs/results.md, "Sloping ground"): the Dog V2 femur and
# the Go2's four lengths optimized for SMAV and PZR on tasks/slopes.toml (10° up, down and across, a
# stand on a compound slope), beside the same runs on Table I's flat tasks, every optimum validated
# on the slopes in MuJoCo (the plane turned). Runs resume where they stopped.
#   bash scripts/slopes_study.sh [OUT_DIR]      (default docs/results/terrain)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results/terrain}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
mkdir -p "$OUT"
run() {  # NAME ROBOT METRIC [TASKS]
  local name=$1 robot=$2 metric=$3 tasks=${4:-}
  if [ -f "$OUT/$name/result.json" ]; then :
  elif [ -f "$OUT/$name/config.json" ]; then "$LEGOPT" optimize --out "$OUT/$name" --resume
  else "$LEGOPT" optimize --robot "$robot" --metric "$metric" ${tasks:+--tasks "$tasks"} --out "$OUT/$name"; fi
  "$LEGOPT" table "$OUT/$name" > "$OUT/$name.txt"
  "$LEGOPT" validate --robot "$robot" --design "$OUT/$name/design.json" --tasks tasks/slopes.toml --task all \
    --json > "$OUT/$name.slopes-validate.json" || true  # a fall is a finding, recorded in the JSON
}
run femur-SMAV-slopes dog-v2-femur smav tasks/slopes.toml
run femur-PZR-slopes dog-v2-femur pzr tasks/slopes.toml
run go2-SMAV-slopes robots/go2.toml smav tasks/slopes.toml
run go2-PZR-slopes robots/go2.toml pzr tasks/slopes.toml
run go2-PZR-flat robots/go2.toml pzr
# the flat optima (the committed runs, and go2-PZR-flat) on the slopes, in our simulator and in MuJoCo
flat() {  # NAME ROBOT DESIGN
  "$LEGOPT" evaluate --robot "$2" --design "$3" --tasks tasks/slopes.toml --json > "$OUT/$1.slopes-evaluate.json" || true
  "$LEGOPT" validate --robot "$2" --design "$3" --tasks tasks/slopes.toml --task all --json \
    > "$OUT/$1.slopes-validate.json" || true
}
flat V2-femur-SMAV dog-v2-femur docs/results/runs/V2-femur-SMAV/design.json
flat V2-femur-PZR dog-v2-femur docs/results/runs/V2-femur-PZR/design.json
flat go2-SMAV-flat robots/go2.toml docs/results/robots/go2-SMAV/design.json
flat go2-PZR-flat robots/go2.toml "$OUT/go2-PZR-flat/design.json"
# every run's optimum and its start on the slopes in our simulator (the runs' own figures are in NAME.txt)
for name in femur-SMAV-slopes femur-PZR-slopes go2-SMAV-slopes go2-PZR-slopes; do
  robot=dog-v2-femur; [[ $name == go2-* ]] && robot=robots/go2.toml
  "$LEGOPT" evaluate --robot "$robot" --design "$OUT/$name/design.json" --tasks tasks/slopes.toml --json \
    > "$OUT/$name.slopes-evaluate.json" || true
done
