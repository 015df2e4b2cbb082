#!/usr/bin/env bash
# Turns every mesh of a collection into a bare cloud, as a scanner without faces or normals gives:
#   bash bench/tosca_clouds.sh DATA_DIR OUT_DIR [POINTS]
# Each OUT_DIR/<name>.pcd holds POINTS (default 30000) x y z positions drawn uniformly per unit area
# by our own sampler (pcl_isomatch_sample -xyz, seed 1, not the surfels' seed 0). Existing clouds
# are kept, so a rerun writes only what is missing. Needs build/apps from scripts/build.sh.
set -euo pipefail
if [ $# -lt 2 ] || [ ! -d "$1" ]; then
  echo "usage: bash bench/tosca_clouds.sh DATA_DIR OUT_DIR [POINTS]: DATA_DIR must be a folder of meshes" >&2
  exit 1
fi
data=$1 out=$2 points=${3:-30000}
sampler="$(dirname "$0")/../build/apps/pcl_isomatch_sample"
mkdir -p "$out"
for mesh in "$data"/*.ply; do
  cloud="$out/$(basename "$mesh" .ply).pcd"
  [ -e "$cloud" ] || "$sampler" "$mesh" "$cloud" -samples "$points" -seed 1 -xyz > /dev/null
done
