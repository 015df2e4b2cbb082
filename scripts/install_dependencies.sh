#!/usr/bin/env bash
# Installs the Debian 12 packages pcl_isomatch needs, only those that are missing.
# With the argument "test", also clang-format 14 for the layout check of the test suite.
# With the argument "fuzz", also clang 14 with its sanitizer and libFuzzer runtimes and OpenMP,
# for the sanitized build and the fuzz targets that .ci/run builds. With "bench", also what the
# benchmarks need: Google Benchmark, SciPy and NumPy for the peer comparison, GNU time.
set -euo pipefail

packages=(
  cmake g++ make
  libpcl-dev libflann-dev libeigen3-dev libboost-graph-dev libspectra-dev
  libgtest-dev liblemon-dev
)
case "${1:-}" in
  test) packages+=(clang-format-14) ;;
  fuzz) packages+=(clang-14 libclang-rt-14-dev libomp-14-dev) ;;
  bench) packages+=(libbenchmark-dev python3 python3-numpy python3-scipy time) ;;
esac

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "Installing missing Debian packages: ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
