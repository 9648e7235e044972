#!/usr/bin/env bash
# The package as `cmake --install` puts it: installed into a fresh prefix, imported from
# there (not from the build tree), an environment made from a bare scenario name (the
# scenario files installed beside the package) and stepped; its learner process's help.
# Usage: installed_package.sh BUILD_DIR PYTHON
set -euo pipefail
build=$1 python=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
cd "$prefix"
PYTHONPATH="$prefix/lib/python3/dist-packages" "$python" -c '
import os, sys, skyroute
assert skyroute.__file__.startswith(sys.argv[1]), skyroute.__file__
env = skyroute.make("paper.yaml")
observation, _ = env.reset(seed=0)
assert observation.shape == env.observation_space.shape
reward = env.step(0)[1]
assert reward in (-1.0, -0.3, -10.0), reward  # a move, a reliable move or a refused one
# A learner process started from the installed package finds the QoS profiles beside it.
assert os.path.exists(os.path.join(os.path.dirname(skyroute.__file__), "skyroute_qos.xml"))
sys.argv = ["learner", "--help"]
assert skyroute.LearnerNode({}).run() == 0
print("installed package OK:", os.path.dirname(skyroute.__file__))
' "$prefix"
