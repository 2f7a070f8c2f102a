#!/usr/bin/env bash
# Whole-process timings of the commands on generated structures of growing
# size (docs/performance.md, "Scale"): stacked towers of L layers and one
# structure of about 10,000 free DOFs (a 33 x 34 grid: a tower that tall, 834
# layers, is so slender that its smallest stiffness eigenvalue is below the
# round-off of the largest and check calls it singular). Prints a Markdown
# table (wall time, CPU time = user + sys, and peak resident memory from GNU
# time) and the fitted exponents t ~ DOFs^p of the CPU times (which a shared
# machine's load disturbs far less than wall times) over the towers of 24
# layers and more, and over those on the sparse path (more than 600 free DOFs).
#
#   scripts/bench_scale.sh [BUILD_DIR] [--layers "6 24 48 96"] [--big "grid --rows 33 --cols 34"] [--modes auto]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=build
LAYERS="6 24 48 96"
BIG="grid --rows 33 --cols 34"   # 10,101 free DOFs
MODES=auto
while [ $# -gt 0 ]; do
  case "$1" in
    --layers) LAYERS="$2"; shift 2 ;;
    --big) BIG="$2"; shift 2 ;;
    --modes) MODES="$2"; shift 2 ;;
    *) BUILD="$1"; shift ;;
  esac
done
CLI="$BUILD/bin/tensegrity"
[ -x "$CLI" ] || { echo "bench_scale: $CLI not built" >&2; exit 2; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# "wall_s cpu_s peak_MiB" of one command (its output discarded).
measure() {
  /usr/bin/time -f "%e %U %S %M" -o "$WORK/time" "$@" >"$WORK/out" 2>&1 || { echo "FAILED: $*" >&2; tail -n 3 "$WORK/out" >&2; echo "nan nan nan"; return; }
  awk '{printf "%s %.2f %.0f\n", $1, $2 + $3, $4 / 1024}' "$WORK/time"
}

echo "| structure | free DOFs | modes kept | check, wall (CPU) | simulate none | simulate fmpc | peak RSS (fmpc) |"
echo "|---|---|---|---|---|---|---|"
: >"$WORK/fit"
CASES=()
for L in $LAYERS; do CASES+=("tower --layers $L"); done
[ -n "$BIG" ] && CASES+=("$BIG")
i=0
for C in "${CASES[@]}"; do
  i=$((i + 1))
  L=$i
  M="$WORK/s$i.json"
  # shellcheck disable=SC2086
  "$CLI" generate $C --out "$M" >/dev/null
  dofs=$(python3 - "$M" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
fixed = 0
for s in d.get("supports", []):
    f = s["fixed"]
    fixed += 3 if f == "all" else len(f)
print(3 * len(d["nodes"]) - fixed)
PY
)
  read -r tc cc _ < <(measure "$CLI" check "$M" --json); check="$tc s ($cc s)"
  [ "$tc" = "nan" ] && check="failed"
  read -r tn cn _ < <(measure "$CLI" simulate "$M" --controller none --modes "$MODES" --out "$WORK/none$L")
  read -r tf cf mf < <(measure "$CLI" simulate "$M" --controller fmpc --modes "$MODES" --out "$WORK/fmpc$L")
  cp "$WORK/out" "$WORK/out.fmpc"
  kept=$(sed -n 's/^linear model: \([0-9]*\) of.*/\1/p' "$WORK/out.fmpc" | head -1)
  [ -n "$kept" ] || kept="all"
  echo "| $C | $dofs | $kept | $check | $tn s ($cn s) | $tf s ($cf s) | $mf MiB |"
  case "$C" in tower*) [ "$dofs" -ge 288 ] && echo "$dofs $cc $cn $cf" >>"$WORK/fit" || true ;; esac
done
python3 - "$WORK/fit" <<'EOF'
import math, sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
def fit(col, name, least, which):
    pts = [(math.log(float(r[0])), math.log(float(r[col]))) for r in rows
           if r[col] not in ("nan", "-") and int(r[0]) >= least and float(r[col]) > 0]
    if len(pts) < 2: return
    mx = sum(x for x, _ in pts) / len(pts); my = sum(y for _, y in pts) / len(pts)
    p = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
    print(f"fitted exponent of the CPU time ({name}, {which}, {len(pts)} sizes): t ~ DOFs^{p:.2f}")
for least, which in ((288, "towers of 24 layers and more"), (601, "towers on the sparse path")):
    fit(1, "check", least, which); fit(2, "simulate none", least, which); fit(3, "simulate fmpc", least, which)
EOF
