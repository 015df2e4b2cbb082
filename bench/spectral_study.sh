#!/usr/bin/env bash
# The spectral signature's parameter study on TOSCA-76; writes docs/SPECTRAL_STUDY.md.
#   bash bench/spectral_study.sh DATA_DIR
# DATA_DIR is the TOSCA folder (76 meshes), read in place; nothing of it enters the repository.
set -euo pipefail
if [ $# -lt 1 ] || [ ! -d "$1" ]; then
  echo "usage: bash bench/spectral_study.sh DATA_DIR: DATA_DIR must be the TOSCA folder" >&2
  exit 1
fi
data=$(cd "$1" && pwd)
cd "$(dirname "$0")/.."
bash scripts/build.sh -DPCL_ISOMATCH_BUILD_BENCHMARKS=ON > build-spectral-study.log 2>&1 ||
  { cat build-spectral-study.log >&2; exit 1; }
rm -f build-spectral-study.log
build/bench/pcl_isomatch_spectral_study "$data" docs/SPECTRAL_STUDY.md
echo "wrote docs/SPECTRAL_STUDY.md"
