#!/usr/bin/env bash
# A --via prefix for the tests: `another_deployment_via.sh OTHER PROGRAM ARGS...` starts
# PROGRAM with OTHER in place of its --security folder, as on a host whose copy of the
# deployment's folder is another deployment's.
set -euo pipefail
other=$1
shift
args=("$@")
for i in "${!args[@]}"; do
  if [[ ${args[$i]} == --security ]]; then args[$((i + 1))]=$other; fi
done
exec "${args[@]}"
