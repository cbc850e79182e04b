#!/usr/bin/env bash
# Runs issue 11's load cases (examples/loadcases/*.k, listed in cases.json) and writes their table.
# Usage: examples/loadcases/run_cases.sh [REGEX] [--out DIR] [--jobs N] [--end-time T]
#   REGEX  cases to run (default: all), e.g. 'child_brake1g|child_steer08'
#   DIR    run folders (default build/loadcases/<case>); the table goes to DIR/table.md
#   N      runs side by side, one thread each (default: the number of cores)
#   T      end every run at T ms (a shortened smoke run; default: each deck's own end)
set -euo pipefail
cd "$(dirname "$0")/../.."
re="." out="build/loadcases" jobs="$(nproc)" end=()
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --end-time) end=(--end-time "$2"); shift 2 ;;
    *) re="$1"; shift ;;
  esac
done
hbm="${HBM:-build/hbm}"
[[ -x "$hbm" ]] || { echo "run_cases.sh: $hbm not built (scripts/build.sh)" >&2; exit 1; }
mkdir -p "$out"
cases=$(/usr/bin/python3 -c "import json; print('\n'.join(sorted(json.load(open('examples/loadcases/cases.json'))['cases'])))" | grep -E "$re" || true)
[[ -n "$cases" ]] || { echo "run_cases.sh: no case matches '$re'" >&2; exit 1; }
status=0
printf '%s\n' $cases | xargs -P "$jobs" -I{} bash -c \
  'rm -rf "$1/$2"; "$0" solve "examples/loadcases/$2.k" --out "$1/$2" -q -t 1 "${@:3}" > "$1/$2.log" 2>&1 && echo "$2: $(tail -n 3 "$1/$2.log" | head -n 1)" || { echo "$2: FAILED (see $1/$2.log)"; exit 1; }' \
  "$hbm" "$out" {} "${end[@]}" || status=1
/usr/bin/python3 examples/loadcases/generator/report.py "$out" --markdown "$out/table.md" || status=1
exit $status
