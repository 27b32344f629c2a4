#!/usr/bin/env bash
# The dynamic design study (issue 31, deliverable 4; docs/results.md, "Bounds, pronks and jumps"): Dog V3's
# legs optimized for PZR on a bound and on a vertical jump under the centroidal MPC (tasks/bound.toml,
# tasks/jump.toml; run files docs/results/dynamic/*.toml), with the exact adjoint gradient through the
# MPC's plans, from Dog V3's defaults and (the bound) from the paper's V3-PZR start; each start and optimum
# then runs its task in both engines, and Table I's flat tasks.
# Runs resume where they stopped.
#   bash scripts/bound_study.sh [OUT_DIR]      (default docs/results/dynamic)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results/dynamic}
LEGOPT=${LEGOPT:-.venv/bin/legopt}
mkdir -p "$OUT"
# run (its run file docs/results/dynamic/NAME.toml), task file, start (a preset; "-": Dog V3's defaults)
for run in "V3-PZR-bound bound -" "V3-PZR-jump jump -" "V3-PZR-bound-paper bound paper:V3-PZR"; do
  read -r name study start <<< "$run"
  tasks=tasks/$study.toml
  if [ -f "$OUT/$name/result.json" ]; then :
  elif [ -f "$OUT/$name/config.json" ]; then "$LEGOPT" optimize --out "$OUT/$name" --resume
  else "$LEGOPT" optimize --config docs/results/dynamic/$name.toml --out "$OUT/$name"; fi  # (its stance limit)
  "$LEGOPT" table "$OUT/$name" > "$OUT/$name.txt"
  for design in start optimum; do  # a fall is a finding, recorded in the JSON
    d=(); [ "$start" != - ] && d=(--design "$start")
    [ $design = optimum ] && d=(--design "$OUT/$name/design.json")
    "$LEGOPT" evaluate --robot dog-v3 "${d[@]}" --tasks "$tasks" --json > "$OUT/$name.$design-evaluate.json" || true
    "$LEGOPT" validate --robot dog-v3 "${d[@]}" --tasks "$tasks" --task all --json \
      > "$OUT/$name.$design-validate.json" || true
    "$LEGOPT" evaluate --robot dog-v3 "${d[@]}" --json > "$OUT/$name.$design-table1-evaluate.json" || true
    "$LEGOPT" validate --robot dog-v3 "${d[@]}" --task all --json > "$OUT/$name.$design-table1-validate.json" || true
  done
done
