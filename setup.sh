#!/usr/bin/env bash
# Lampyris set-up: installs the Debian 12 packages it needs (as root, apt-get), configures and
# builds in ./build (Release), the Python module too (build/python). Idempotent: quick when
# everything is there.
#   ./setup.sh          install + build
#   ./setup.sh test     install + build + run the test suite (what CI runs)
#   ./setup.sh sample   install + build + the main job (evaluate) on the sample rear lamp in data/
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev
  libocct-foundation-dev libocct-ocaf-dev libocct-visualization-dev
  libembree-dev libopenmesh-dev libopenexr-dev libceres-dev libeigen3-dev libtbb-dev
  libyaml-cpp-dev libnlopt-dev zlib1g-dev libgtest-dev libgmock-dev libbenchmark-dev libopenmpi-dev openmpi-bin
  clang libclang-rt-14-dev chromium
  python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

JOBS=$(nproc)
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build build -j "$JOBS"

case "${1:-}" in
  test)
    ctest --test-dir build --output-on-failure -j "$JOBS"
    ;;
  sample)
    # The main job: STEP import, trace, UN R148 S1 check, report. Exit 1 would mean "fails".
    ./build/apps/lampyris evaluate data/lamps/rear-lamp/lamp.yaml --out out/rear-lamp
    echo "results in out/rear-lamp: report.html, report.json, intensity.csv, intensity.ies, run.json"
    ;;
  "") ;;
  *) echo "setup: unknown action '$1' (expected test or sample)" >&2; exit 2 ;;
esac
