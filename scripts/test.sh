#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite through ctest.
# Prints the time of each phase at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
bash scripts/setup.sh
t1=$(date +%s)
bash scripts/build.sh
t2=$(date +%s)
status=0
ctest --test-dir build --output-on-failure -j"${JOBS:-$(nproc)}" || status=$?
t3=$(date +%s)
echo "test.sh: setup $((t1 - t0)) s, build $((t2 - t1)) s, tests $((t3 - t2)) s" >&2
exit "$status"
