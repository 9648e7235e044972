#!/usr/bin/env bash
# What the handover reward costs the paper's experiment as a user runs it (issue 31):
# `skyroute train scenarios/paper.yaml --inproc` (30 seeds x Q-learning and SARSA and the
# optimum, its report and files written) with `rewards.handover` off and at -1 (the
# legs of the (cell, serving cell) MDP built with the radio map), REPEAT times each,
# alternately in one run of this script, so both see the same machine; prints the
# medians of wall clock (s) and their ratio. Usage:
#   bench/bench_handover_reward.sh [BUILD_DIR] [REPEAT]
# bench_training's BM_PaperExperiment measures the same run without its report.
set -euo pipefail
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
build=${1:-build}
repeat=${2:-5}
source_dir=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/skyroute_bench_handover.XXXXXX)
trap 'rm -rf "$work"' EXIT

cp "$source_dir/scenarios/paper.yaml" "$work/off.yaml"
sed 's/^  reliable_move: -0.3$/&\n  handover: -1/' "$work/off.yaml" > "$work/on.yaml"
if ! grep -q '^  handover: -1$' "$work/on.yaml"; then
  echo "bench_handover_reward: scenarios/paper.yaml no longer has 'reliable_move: -0.3'" >&2
  exit 1
fi

for ((i = 1; i <= repeat; ++i)); do
  for variant in off on; do
    rm -rf "$work/out"
    start=$(date +%s.%N)
    "$build/bin/skyroute" train "$work/$variant.yaml" --inproc --quiet --out "$work/out" > /dev/null
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN {print b - a}' >> "$work/$variant.s"
  done
  printf "\r%d of %d" "$i" "$repeat" >&2
done
echo >&2
median() { sort -g "$work/$1.s" | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
off=$(median off)
on=$(median on)
awk -v off="$off" -v on="$on" -v n="$repeat" 'BEGIN {
  printf "skyroute train paper --inproc, median of %d: handover reward off %.3f s, on %.3f s, ratio %.2f\n",
         n, off, on, on / off
}'
