#!/usr/bin/env bash
# How far each mesh's bare cloud lies from the mesh itself under the spectral baselines, per class;
# writes docs/CLOUD_AGREEMENT.md.
#   bash bench/cloud_agreement.sh DATA_DIR
# DATA_DIR is a folder of meshes (TOSCA), read in place. Every mesh and its cloud (bench/tosca_clouds.sh:
# 30,000 x y z points, normals estimated) go into one collection, the cloud renamed cloud<name>, and
# pcl_isomatch_retrieval matches all against all. The embedded synthetic collection
# (pcl_isomatch_synthetic: bent shapes with no parts in contact) is measured the same way, as a control.
set -euo pipefail
if [ $# -lt 1 ] || [ ! -d "$1" ]; then
  echo "usage: bash bench/cloud_agreement.sh DATA_DIR: DATA_DIR must be a folder of meshes" >&2
  exit 1
fi
data=$(cd "$1" && pwd)
cd "$(dirname "$0")/.."
bash scripts/build.sh > build-cloud-agreement.log 2>&1 || { cat build-cloud-agreement.log >&2; exit 1; }
rm -f build-cloud-agreement.log
results=build/results
cache="$results/cache/$(bash bench/library_key.sh)"
methods=shapedna,shapedna_size
mkdir -p "$results" "$cache"

synthetic="$results/synthetic_collection"
[ -d "$synthetic" ] || build/apps/pcl_isomatch_synthetic "$synthetic" > /dev/null

measure () { # measure NAME MESH_DIR
  local name=$1 meshes
  meshes=$(cd "$2" && pwd)
  local clouds="$PWD/$results/${name}_clouds_collection" both="$results/${name}_with_clouds_collection"
  bash bench/tosca_clouds.sh "$meshes" "$clouds"
  rm -rf "$both"
  mkdir -p "$both"
  for mesh in "$meshes"/*.ply; do
    local shape
    shape=$(basename "$mesh" .ply)
    ln -s "$mesh" "$both/$shape.ply"
    ln -s "$clouds/$shape.pcd" "$both/cloud$shape.pcd"
  done
  echo "build/apps/pcl_isomatch_retrieval $both $results/${name}_with_clouds -methods $methods" \
    > "$results/${name}_with_clouds.command"
  build/apps/pcl_isomatch_retrieval "$both" "$results/${name}_with_clouds" -methods "$methods" -cache "$cache" |
    grep "^>"
}
measure tosca76 "$data"
measure synthetic "$synthetic"
/usr/bin/python3 bench/write_cloud_agreement_md.py "$results" docs/CLOUD_AGREEMENT.md tosca76 synthetic
echo "wrote docs/CLOUD_AGREEMENT.md"
