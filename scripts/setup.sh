#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs. Idempotent: packages
# already present are skipped; runs as root (or through sudo).
#
#   scripts/setup.sh           everything: the build, the tests, benchmarks, fuzzing, reports
#   scripts/setup.sh --main    only what scripts/main.sh needs (the CLI and the report)
set -euo pipefail

MAIN_ONLY=0
case "${1:-}" in
  --main) MAIN_ONLY=1 ;;
  "") ;;
  *) echo "setup.sh: unknown option $1 (only --main)" >&2; exit 2 ;;
esac

# The CLI, its libraries and the report (fonts for the frames, node for the report's assets).
MAIN_PACKAGES=(
  build-essential cmake pkg-config git ccache python3
  libeigen3-dev libceres-dev libspectra-dev
  libcli11-dev nlohmann-json3-dev libboost-dev
  libosmesa6-dev libgl-dev libegl-dev mesa-common-dev libisal-dev fonts-dejavu-core
  libimgui-dev libstb-dev libwebp-dev libssl-dev libsqlite3-dev
  libopenmpi-dev openmpi-bin
  nodejs
)
# The test suites and benchmarks (GoogleTest, Google Benchmark, Boost's graph
# isomorphism, VTK's reader, the model schema, the browser test, libFuzzer).
TEST_PACKAGES=(
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-graph-dev python3-vtk9 python3-jsonschema
  chromium
  clang libclang-rt-14-dev
)
PACKAGES=("${MAIN_PACKAGES[@]}")
if [ "$MAIN_ONLY" -eq 0 ]; then PACKAGES+=("${TEST_PACKAGES[@]}"); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The machine's nodejs package may bundle npm (and conflict with Debian's npm).
if ! command -v npm >/dev/null 2>&1; then missing+=(npm); fi

if [ "${#missing[@]}" -gt 0 ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: all Debian packages present" >&2
fi

# Report assets (uPlot and three.js, inlined into reports) and the browser test driver
# (playwright-core, which drives Debian's chromium) from the npm registry,
# exactly as package-lock.json pins them.
cd "$(dirname "$0")/.."
if [ -f package-lock.json ]; then
  # (npm ci also bundles three.js for the report: package.json "postinstall")
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ] ||
     [ ! -f node_modules/.tensegrity/three-report.js ] ||
     [ assets/report/three-entry.mjs -nt node_modules/.tensegrity/three-report.js ]; then
    echo "setup: npm ci" >&2
    npm ci --no-audit --no-fund --loglevel=error >/dev/null
  fi
fi
