#!/usr/bin/env bash
# The README's worked example, timed: from a URDF to a report in four commands (issue 27, item 6).
#   bash scripts/worked_example.sh [folder]   (default out/worked-example; needs `make setup`)
# Each command's wall time goes to stderr; set JAX_COMPILATION_CACHE_DIR to a new folder for a cold run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
legopt="$root/.venv/bin/legopt"
dir="${1:-out/worked-example}"
mkdir -p "$dir" && cd "$dir"
rm -rf robots runs report
step() { local t0=$SECONDS; "$@"; echo "[worked example] $(( SECONDS - t0 )) s: ${*:1:3}" >&2; }
step "$legopt" robot init example-robot-data:robots/a1_description/urdf/a1.urdf --out robots/a1.toml
step "$legopt" evaluate --robot robots/a1.toml
step "$legopt" optimize --robot robots/a1.toml --metric smav --out runs/a1-smav
step "$legopt" report runs/a1-smav --out report
echo "open $(pwd)/report/index.html" >&2
