#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh test
bash scripts/build.sh -DPCL_ISOMATCH_BUILD_TESTS=ON
cd build
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
