#!/usr/bin/env bash
# Reproduces the paper's Table 1 and Figures 7–8 on TOSCA and writes docs/RESULTS.md.
#   bash bench/table1.sh DATA_DIR [extra pcl_isomatch_retrieval options]
# DATA_DIR is the TOSCA folder (76 meshes, class = name without trailing digits). It is read in
# place; nothing of it enters the repository. Scratch results go to build/results/.
set -euo pipefail
if [ $# -lt 1 ] || [ ! -d "$1" ]; then
  echo "usage: bash bench/table1.sh DATA_DIR [retrieval options]: DATA_DIR must be the TOSCA folder" >&2
  exit 1
fi
data=$(cd "$1" && pwd)
shift
cd "$(dirname "$0")/.."
methods=${PCL_ISOMATCH_METHODS:-spectral_size,spectral,shapedna_size,shapedna,shapedna20,hks,fps_area,fps,us,g2fps,hamza03,memoli05,g2,depth,d2,esf,area}
# The bare clouds: our own sampler's 30,000 x y z points of each mesh, normals estimated.
cloud_methods=${PCL_ISOMATCH_CLOUD_METHODS:-spectral_size,spectral,shapedna_size,shapedna,fps_area,fps}
bash scripts/build.sh -DPCL_ISOMATCH_BUILD_TESTS=OFF > build-table1.log 2>&1 || { cat build-table1.log >&2; exit 1; }
rm -f build-table1.log
results=build/results
# Descriptors are cached per version of the library code, never reused across a change of it.
cache="$results/cache/$(bash bench/library_key.sh)"
mkdir -p "$results" "$cache"

# TOSCA-24: the four lowest-numbered shapes of six classes, linked into a folder of their own.
tosca24="$results/tosca24_collection"
bash bench/tosca24_collection.sh "$data" "$tosca24"

clouds="$results/tosca76_clouds_collection"
bash bench/tosca_clouds.sh "$data" "$clouds"

# The default's check: every mesh rescaled by a factor of its own (0.1 to 10, seeded), as a
# collection in mixed units is; the scale-invariant methods must score as on TOSCA-76.
rescaled_methods=${PCL_ISOMATCH_RESCALED_METHODS:-spectral,spectral_size,shapedna,shapedna20,fps}
rescaled="$results/tosca76_rescaled_collection"
/usr/bin/python3 bench/rescale_meshes.py "$data" "$rescaled"

run () { # run PROTOCOL COLLECTION METHODS
  local protocol=$1 collection=$2 chosen=$3
  shift 3
  echo "== $protocol"
  local command=(build/apps/pcl_isomatch_retrieval "$collection" "$results/$protocol" -methods "$chosen"
                 -cache "$cache" "$@")
  echo "${command[*]}" | sed "s|$data|DATA_DIR|g; s|$PWD/||g" > "$results/$protocol.command"
  "${command[@]}" 2>&1 | grep -v "GeodesicFPS::compute" | tee "$results/$protocol.log"
}
run tosca76 "$data" "$methods" "$@"
run tosca24 "$tosca24" "$methods" "$@"
run tosca76_clouds "$clouds" "$cloud_methods" "$@"
run tosca76_rescaled "$rescaled" "$rescaled_methods" "$@"

/usr/bin/python3 bench/write_results_md.py "$results" docs
echo "wrote docs/RESULTS.md"
