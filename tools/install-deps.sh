#!/usr/bin/env bash
# Installs exactly the Debian 12 packages that varplan's build and tests need.
# Idempotent: packages already present are skipped by apt-get. Run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  clang-format universal-ctags python3
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsundials-dev
  libfcl-dev libccd-dev libbullet-dev liburdfdom-dev liburdfdom-headers-dev libassimp-dev
  libqhull-dev  # the fcl backend's mesh hulls
  libompl-dev libboost-dev
  clang-16 libclang-rt-16-dev  # the fuzz build: libFuzzer's runtime is only a recommendation of clang-16
  pybind11-dev python3-dev python3-numpy  # the Python package (docs/python.md)
  python3-distributed  # python3 -m varplan.bench on a Dask cluster (docs/scale-out.md)
  chromium  # the viewer's browser test (docs/viewer.md)
)
# The viewer's bundle needs node and npm: Debian's, unless the machine has its own already
# (NodeSource's nodejs ships npm and conflicts with Debian's npm package).
if ! command -v npm > /dev/null; then packages+=(nodejs npm); fi

# --figures: also what tools/reproduce-paper needs to draw (not needed to build or test).
if [ "${1:-}" = "--figures" ]; then
  packages+=(python3-matplotlib python3-yaml)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run as root" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
