#!/usr/bin/env bash
# Configures and builds everything into build/ (Release). The CLI lands at
# build/bin/tensegrity. Uses every core unless JOBS is set.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-$(nproc)}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$JOBS"
