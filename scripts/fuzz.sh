#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (built in BUILD by `make fuzz-build`).
#   fuzz.sh run BUILD SECONDS JOBS [TARGET...]
#                                   each target (or those named) for SECONDS, JOBS at a
#                                   time; what the fuzzer
#                                   learns stays in BUILD/corpus/<target>, findings go to
#                                   BUILD/crashes/<target>/ and fail the run
#   fuzz.sh corpus BUILD            every checked-in input (seeds and the regressions of
#                                   findings) through its target once: what CI runs
# A finding becomes a regression test by copying it into fuzz/corpus/<target>/.
set -euo pipefail
mode=$1 build=$2
root=$(cd "$(dirname "$0")/.." && pwd)
targets=(fuzz_scenario fuzz_fit_csv fuzz_drive_test_log fuzz_run_file fuzz_messages fuzz_tower_list
         fuzz_flight_plan)

# The inputs a target starts from: its corpus, and the project's own files of its
# kind (scenarios, the tower list, the missions).
seeds() {
  echo "$root/fuzz/corpus/$1"
  if [ "$1" = fuzz_scenario ]; then echo "$root/scenarios"; fi
  if [ "$1" = fuzz_tower_list ]; then echo "$root/scenarios/towers"; fi
  if [ "$1" = fuzz_flight_plan ]; then echo "$root/scenarios/missions"; fi
}

run_one() {
  local target=$1 seconds=$2
  mkdir -p "$build/corpus/$target" "$build/crashes/$target"
  local log="$build/fuzz-$target.log"
  if "$build/bin/$target" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 \
       -rss_limit_mb=4096 -artifact_prefix="$build/crashes/$target/" \
       "$build/corpus/$target" $(seeds "$target") > "$log" 2>&1; then
    echo "$target: $(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}') executions in ${seconds} s, nothing found"
  else
    echo "$target: FOUND a failure; see $log and $build/crashes/$target/"
    return 1
  fi
}

case $mode in
  run)
    seconds=$3 jobs=$4
    shift 4
    if [ $# -gt 0 ]; then targets=("$@"); fi
    export -f run_one seeds
    export build root
    printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c "run_one {} $seconds"
    ;;
  corpus)
    status=0
    for target in "${targets[@]}"; do
      mapfile -t inputs < <(seeds "$target" | xargs -I{} find {} -type f | sort)
      if "$build/bin/$target" "${inputs[@]}" > "$build/corpus-$target.log" 2>&1; then
        echo "$target: ${#inputs[@]} inputs, all handled"
      else
        echo "$target: an input fails; see $build/corpus-$target.log"
        tail -n 30 "$build/corpus-$target.log"
        status=1
      fi
    done
    exit $status
    ;;
  *) echo "usage: fuzz.sh run BUILD SECONDS JOBS | corpus BUILD" >&2; exit 2 ;;
esac
