#!/usr/bin/env bash
# The main job: installs what is missing, builds, and checks every bundled
# model (validation, prestress equilibrium, signs, stability, frequencies,
# closest self-equilibrated prestress, form-finding).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
status=0
for model in models/*.json; do
  [ "$(basename "$model")" = "model.schema.json" ] && continue
  build/bin/tensegrity check "$model" || { rc=$?; [ "$rc" -eq 1 ] || status=$rc; }
  echo
done
exit "$status"
