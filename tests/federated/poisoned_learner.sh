#!/usr/bin/env bash
# A federation's learner that lies (the robustness tests): started through
# `--via learner-N=bash poisoned_learner.sh KIND`, it runs the learner it is handed with
# --poison KIND (federated/poisoning.h).
#   usage: poisoned_learner.sh KIND PROGRAM ARGS...
kind=$1
shift
exec "$@" --poison "$kind"
