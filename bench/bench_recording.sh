#!/usr/bin/env bash
# What recording costs a whole distributed run (issue 16): the same `skyroute launch`
# unrecorded and recorded, alternately, REPEAT times each in one run of this script, so
# both see the same machine; prints each wall clock, the medians, their ratio and the run
# file's size. Usage:
#   bench/bench_recording.sh [BUILD_DIR] [REPEAT] [LAUNCH ARGUMENTS...]
# Without launch arguments it runs `make demo`'s launch (paper map, 2 x 30 seeds, 16
# envs). Example, the single-seed run of the issue:
#   bench/bench_recording.sh build 1 scenarios/paper.yaml --algo qlearning --seeds 2
# RECORD_ARGS adds options to the recorded runs only, e.g. RECORD_ARGS='--record-all'.
set -euo pipefail
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
build=${1:-build}
repeat=${2:-3}
shift $(( $# > 2 ? 2 : $# ))
if (( $# == 0 )); then
  set -- scenarios/paper.yaml --algo qlearning,sarsa,optimal --seeds 1-30 --parallel-envs 16
fi
work=$(mktemp -d /tmp/skyroute_bench_recording.XXXXXX)
trap 'rm -rf "$work"' EXIT

run() {  # run LABEL [EXTRA...]: prints the wall clock in seconds
  local label=$1; shift
  rm -rf "$work/out" "$work/run.db"
  local start end
  start=$(date +%s.%N)
  "$build/bin/skyroute" launch "$@" --out "$work/out" > "$work/$label.log" 2>&1 ||
    { echo "launch failed, see:" >&2; tail -20 "$work/$label.log" >&2; exit 1; }
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

plain=() recorded=()
for (( i = 1; i <= repeat; ++i )); do
  plain+=("$(run plain "$@")")
  echo "run $i/$repeat unrecorded: ${plain[-1]} s" >&2
  # shellcheck disable=SC2086  # RECORD_ARGS is a list of words
  recorded+=("$(run recorded "$@" --record "$work/run.db" ${RECORD_ARGS:-})")
  size=$(stat -c %s "$work/run.db")
  echo "run $i/$repeat recorded:   ${recorded[-1]} s, run file $size bytes" >&2
done
p=$(printf '%s\n' "${plain[@]}" | median)
r=$(printf '%s\n' "${recorded[@]}" | median)
echo "median unrecorded ${p} s, recorded ${r} s, ratio $(echo "scale=3; $r / $p" | bc)," \
     "run file $(echo "scale=1; $size / 1000000" | bc) MB"
"$build/bin/skyroute" info "$work/run.db" | head -30
