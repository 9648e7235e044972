#!/usr/bin/env bash
# What a program costs before it does anything, and what `render` of a run file costs
# (issue 29): `skyroute --help`, `skyroute-render --help` and `skyroute-world --help`, then
# `skyroute render RUN.db`, each REPEAT times in turn in one run of this script, so all
# see the same machine; prints the medians of wall clock (s, around GNU time) and peak
# RSS (MB, GNU time's %M) and the ratios to skyroute-world's. Usage:
#   bench/bench_startup.sh [BUILD_DIR] [REPEAT] [RUN.db]
# Without RUN.db the render is left out (`make demo` records out/demo/run.db).
set -euo pipefail
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
build=${1:-build}
repeat=${2:-5}
run_file=${3:-}
work=$(mktemp -d /tmp/skyroute_bench_startup.XXXXXX)
trap 'rm -rf "$work"' EXIT

measure() {  # measure LABEL COMMAND...: appends "seconds kilobytes" to $work/LABEL
  local label=$1; shift
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f "%M" -o "$work/time" "$@" > /dev/null 2>&1
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" -v kb="$(cat "$work/time")" 'BEGIN {print b - a, kb}' >> "$work/$label"
}
median() {  # median LABEL COLUMN
  awk -v c="$2" '{print $c}' "$work/$1" | sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'
}

labels=(skyroute-help render-help world-help)
for ((i = 0; i < repeat; ++i)); do
  measure skyroute-help "$build/bin/skyroute" --help
  measure render-help "$build/bin/skyroute-render" --help
  measure world-help "$build/bin/skyroute-world" --help
  if [[ -n "$run_file" ]]; then
    rm -rf "$work/figures"
    measure render "$build/bin/skyroute" render "$run_file" --out "$work/figures" --quiet
  fi
done
[[ -n "$run_file" ]] && labels+=(render)

world_s=$(median world-help 1)
world_kb=$(median world-help 2)
printf "%-16s %10s %10s %12s %12s\n" what "median s" "peak MB" "s / world" "MB / world"
for label in "${labels[@]}"; do
  s=$(median "$label" 1)
  kb=$(median "$label" 2)
  awk -v l="$label" -v s="$s" -v kb="$kb" -v ws="$world_s" -v wkb="$world_kb" \
    'BEGIN {printf "%-16s %10.3f %10.1f %12.2f %12.2f\n", l, s, kb / 1000, s / ws, kb / wkb}'
done
echo "($repeat runs each, in turn; $(nproc) cores, $(uname -m))"
