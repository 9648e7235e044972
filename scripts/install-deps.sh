#!/usr/bin/env bash
# Installs every Debian package skyroute needs to build, test and run its demo.
# Quick when everything is present: apt-get update runs only if a package is missing.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build make pkg-config git
  # network namespaces for the multi-host test, pgrep/pkill for the process tests
  iproute2 procps
  # DDS runtime and code generator (issue 3 onwards)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # maths, images, config, storage, JSON
  libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libpng-dev
  # imgcodecs only for the tests, which read the figures back with a reader not ours
  libopencv-imgcodecs-dev
  libyaml-cpp-dev libsqlite3-dev sqlite3 zlib1g-dev nlohmann-json3-dev
  # zstd for the run files' and the MCAP export's chunks (issue 16)
  libzstd-dev
  # DDS Security (issue 17): libcrypto makes the deployment's keys, certificates and
  # signed documents; the openssl tool checks them in the tests, and tcpdump captures
  # the secured run between namespaces to show nothing crosses in clear
  libssl-dev openssl tcpdump
  # geography: PROJ for every WGS84 <-> map conversion (issue 12); GDAL's ogrinfo and
  # PROJ's cs2cs read the exports and check the coordinates in the tests
  libproj-dev proj-bin gdal-bin
  # the fuzz targets (make fuzz): clang with its libFuzzer and sanitizer runtimes
  clang libclang-rt-14-dev
  # the deep learners (issue 14): PyTorch's C++ API, CPU only; Python's torch reads the
  # saved weights back in the tests, as a Python user would. libtorch calls the BLAS
  # libblas.so.3 points to: OpenBLAS takes that alternative over the reference BLAS
  # (DQN's steps about 4.6x faster here). The pthread build, set to one thread by the
  # learners, and not the serial one: the serial build gave other bits when two
  # learners multiplied on two threads at once
  libtorch-dev python3-torch libopenblas0-pthread
  # ns-3 3.37 (issue 31): its LTE model's handovers and radio link failures, and its
  # TR 38.901 path loss, checked against ours in tests/ns3
  libns3-dev
  # the Python module (issue 33): pybind11 binds the environments, numpy holds their
  # batches
  pybind11-dev python3-dev python3-numpy
  # command line, tests, benchmarks
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
)

# Node.js with npm, for the readers the export tests use (tests/node/package.json):
# Debian's, unless a node with its npm is already installed (NodeSource's bundles npm,
# and Debian's npm would conflict with it).
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

# Foxglove's MCAP and OMG IDL readers from the npm registry, at the versions
# tests/node/package-lock.json pins, into tests/node/node_modules (not in git).
install_test_readers() {
  local dir
  dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/node"
  if [ -f "$dir/node_modules/.package-lock.json" ] &&
     [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ]; then
    return 0
  fi
  echo "install-deps: npm ci in tests/node"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
}

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  install_test_readers
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
install_test_readers
