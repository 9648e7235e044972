#!/usr/bin/env bash
# Digests of everything a run leaves, for every scenario, so that a change that must not
# change behaviour (a refactoring) can be checked bit for bit:
#
#   scripts/result-digests.sh build > before.txt     # on the old code
#   scripts/result-digests.sh build > after.txt      # on the new code
#   diff before.txt after.txt                        # must print nothing
#
# Every file of scenarios/ and tests/data/small.yaml is trained in process with fixed
# seeds (every algorithm; once with one environment per learner, once with four side by
# side), writing summary.json, curves.csv, paths.csv, the figures and Table II; the
# terminal table is kept with its wall-clock figure cut off. small.yaml is also run
# distributed with a recording, and drawn again from the run file. Output: one
# "sha256  name" line per file.
set -euo pipefail
build=${1:-build}
bin=$(cd "$build/bin" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

algos=qlearning,sarsa,expected_sarsa,optimal
run() {  # name, scenario, extra args...
  local name=$1 scenario=$2
  shift 2
  mkdir -p "$work/$name"
  "$bin/skyroute" train "$scenario" --algo "$algos" --seeds 1-2 --quiet \
    --out "$work/$name" --figures "$work/$name/figures" "$@" |
    sed -E 's/ in [0-9.]+ s$/ in (time) s/; /^(distributed run|wrote|recorded|\/)/d' \
      >"$work/$name/terminal.txt"
}

for scenario in "$root"/scenarios/*.yaml "$root"/tests/data/small.yaml; do
  name=$(basename "$scenario" .yaml)
  run "$name" "$scenario" --inproc --parallel-envs 1
  run "$name-envs4" "$scenario" --inproc --parallel-envs 4 --jobs 1
done
run small-launch "$root/tests/data/small.yaml" --parallel-envs 2 --record "$work/small.db"
"$bin/skyroute" render "$work/small.db" --out "$work/small-render" --quiet

cd "$work"
find . -type f ! -name '*.db' ! -name '*.log' | LC_ALL=C sort | xargs sha256sum
