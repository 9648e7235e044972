#!/usr/bin/env bash
# Validates the empirical_fit model against the real suburban drone measurements when
# they are present (shared/data beside the repository, or $SKYROUTE_DATA): fits it with
# five-fold cross-validation and checks the RSRP RMSE bound of issue 6 (<= 4.7 dB).
# Exit 77 (skipped) when the data is not on this machine.
set -euo pipefail
bin=${1:-build/bin}
repo=$(cd "$(dirname "$0")/.." && pwd)
data=${SKYROUTE_DATA:-$repo/../shared/data}/suburban_lte_drone_measurements.csv
if [[ ! -r $data ]]; then
  echo "skipped: no $data on this machine"
  exit 77
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/skyroute" channel fit "$data" --model empirical_fit --folds 5 --out "$out/fit.yaml" | tee "$out/report.txt"
rmse=$(sed -n 's/.*rsrp: {train_rmse_db: [0-9.]*, cv_rmse_db: \([0-9.]*\),.*/\1/p' "$out/fit.yaml")
echo "RSRP cross-validated RMSE: $rmse dB (bound 4.7 dB; the dataset's paper reports 4.37 dB)"
awk -v r="$rmse" 'BEGIN { exit !(r != "" && r <= 4.7) }'
