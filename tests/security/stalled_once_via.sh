#!/usr/bin/env bash
# A --via prefix for the tests: `stalled_once_via.sh MARKER PROGRAM ARGS...` starts PROGRAM
# the first time (MARKER absent: it is made) with another run id, so that it is up on the
# domain but no process of the run, the launcher among them, ever hears it: as when its
# DDS Security handshakes stall. Every later time it starts PROGRAM as it is.
set -euo pipefail
if [[ $# -lt 2 || $1 == --help || $1 == -h ]]; then
  echo "usage: stalled_once_via.sh MARKER PROGRAM [ARGS...]"
  echo "Runs PROGRAM under another --run-id the first time (creating MARKER), as it is after"
  echo "(a --via prefix for the tests: a process whose start stalls once)."
  [[ $# -ge 1 && ($1 == --help || $1 == -h) ]] && exit 0
  exit 2
fi
marker=$1
shift
args=("$@")
if [[ ! -e $marker ]]; then
  : > "$marker"
  for i in "${!args[@]}"; do
    if [[ ${args[$i]} == --run-id ]]; then args[$((i + 1))]+=-unheard; fi
  done
fi
exec "${args[@]}"
