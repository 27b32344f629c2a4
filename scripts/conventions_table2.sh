#!/usr/bin/env bash
# Table II re-made under the two readings of Dog V3 that fit the paper's table best (issue 34;
# docs/results.md, "Which Dog V3 conventions fit Table II"): the two sweeps, their tables and
# drawings, and every optimum in MuJoCo (validate.json beside its run). Resumable like a sweep.
#   bash scripts/conventions_table2.sh
set -uo pipefail
cd "$(dirname "$0")/.."
LEGOPT=${LEGOPT:-.venv/bin/legopt}
DIR=docs/results/conventions
for name in backward-up-back backward-down-back-hip; do
  "$LEGOPT" sweep "$DIR/table2-$name.toml"   # a run whose initial design is refused fails; the others stand
  runs=$(ls -d "$DIR/table2-$name"/V3-*/ | sort)
  "$LEGOPT" table $runs > "$DIR/table2-$name.txt"
  "$LEGOPT" draw $runs --out "$DIR/fig5_table2-$name.png"
  for run in $runs; do
    [ -s "$run/validate.json" ] || "$LEGOPT" validate --robot "$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['robot'])" "$run/design.json")" \
      --design "$run/design.json" --task all --json > "$run/validate.json"
  done
done
