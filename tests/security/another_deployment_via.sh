#!/usr/bin/env bash
# A --via prefix for the tests: `another_deployment_via.sh OTHER PROGRAM ARGS...` starts
# PROGRAM with OTHER in place of its --security folder, as on a host whose copy of the
# deployment's folder is another deployment's.
set -euo pipefail
if [[ $# -lt 2 || $1 == --help || $1 == -h ]]; then
  echo "usage: another_deployment_via.sh OTHER_DEPLOYMENT PROGRAM [ARGS...]"
  echo "Runs PROGRAM with OTHER_DEPLOYMENT in place of its --security folder (a --via prefix"
  echo "for the tests: a host whose copy of the deployment is another deployment's)."
  [[ $# -ge 1 && ($1 == --help || $1 == -h) ]] && exit 0
  exit 2
fi
other=$1
shift
args=("$@")
for i in "${!args[@]}"; do
  if [[ ${args[$i]} == --security ]]; then args[$((i + 1))]=$other; fi
done
exec "${args[@]}"
