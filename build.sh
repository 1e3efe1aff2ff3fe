#!/usr/bin/env bash
# surfsph: install what is missing (Debian 12, as root), build, then either run the
# default case (`./build.sh run`) or the whole test suite (`./build.sh test`).
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
case "$mode" in run|test) ;; *) echo "usage: $0 [run|test]" >&2; exit 2 ;; esac

packages=(g++ cmake make pkg-config libeigen3-dev libvtk9-dev libhdf5-dev libfftw3-dev libtoml11-dev
          libcli11-dev nlohmann-json3-dev libgtest-dev xvfb xauth libx11-dev libgl1-mesa-dri python3-vtk9 python3-h5py
          hdf5-tools)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ] && [ "$(id -u)" -ne 0 ]; then
  echo "[build.sh] missing packages: ${missing[*]}; run as root, or install them first" >&2
  exit 2
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "[build.sh] installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"

if [ "$mode" = test ]; then
  # tests use both cores themselves: run them one at a time
  ctest --test-dir build --output-on-failure
else
  ./build/app/surfsph check cases/dambreak_lobovsky.toml
  ./build/app/surfsph run cases/dambreak_lobovsky.toml --out runs/dambreak_lobovsky
fi
