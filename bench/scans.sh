#!/usr/bin/env bash
# Real-scan protocols of issue 15 on TOSCA-76; writes docs/SCANS.md.
#   bash bench/scans.sh DATA_DIR
# DATA_DIR is the TOSCA folder (76 meshes), read in place; the scans are made from it by our own
# tools into build/results/ and nothing of them enters the repository:
#  - depth scans: pcl_isomatch_scan with its default camera and noise, 1, 2 and 3 merged views
#    (three coverage levels), two viewpoint seeds each; every scan is a query ranked against the
#    76 full meshes (pcl_isomatch_retrieval DATA_DIR OUT -queries SCANS);
#  - noisy whole-surface bare clouds: pcl_isomatch_sample -xyz -noise 0.003 (30,000 points, σ = 0.3 %
#    of the bounding-box diagonal), all against all, beside the clean meshes all against all;
#  - the noisy clouds and the single views again with -smoothing 2 (moving least squares).
set -euo pipefail
if [ $# -lt 1 ] || [ ! -d "$1" ]; then
  echo "usage: bash bench/scans.sh DATA_DIR: DATA_DIR must be the TOSCA folder" >&2
  exit 1
fi
data=$(cd "$1" && pwd)
cd "$(dirname "$0")/.."
methods=${PCL_ISOMATCH_METHODS:-spectral,spectral_size,shapedna,shapedna_size,hks,fps_area,fps,us,g2fps,hamza03,memoli05,g2,depth,d2,esf,area}
bash scripts/build.sh > build-scans.log 2>&1 || { cat build-scans.log >&2; exit 1; }
rm -f build-scans.log
results=build/results
cache="$results/cache/$(bash bench/library_key.sh)"
mkdir -p "$results/scans" "$cache"
# Scans and clouds are kept for a rerun of the same tools, made again after a change of them.
tools=$(git log -1 --format=%h -- src include apps 2>/dev/null || echo unversioned)

fresh_folder () { # fresh_folder FOLDER: empty it unless the same tools filled it
  if [ "$(cat "$1/.tools" 2>/dev/null)" != "$tools" ]; then
    rm -rf "$1"
    mkdir -p "$1"
    echo "$tools" > "$1/.tools"
  fi
}
make_scans () { # make_scans FOLDER VIEWS SEED: one scan per mesh
  fresh_folder "$1"
  for mesh in "$data"/*.ply; do
    local scan
    scan="$1/$(basename "$mesh" .ply).pcd"
    [ -e "$scan" ] || build/apps/pcl_isomatch_scan "$mesh" "$scan" -views "$2" -seed "$3" > /dev/null
  done
}
make_noisy_clouds () { # make_noisy_clouds FOLDER
  fresh_folder "$1"
  for mesh in "$data"/*.ply; do
    local cloud
    cloud="$1/$(basename "$mesh" .ply).pcd"
    [ -e "$cloud" ] || build/apps/pcl_isomatch_sample "$mesh" "$cloud" -samples 30000 -seed 1 -xyz -noise 0.003 \
      > /dev/null
  done
}
run () { # run PROTOCOL COLLECTION [options]
  local protocol=$1 collection=$2
  shift 2
  echo "== $protocol"
  local command=(build/apps/pcl_isomatch_retrieval "$collection" "$results/scans/$protocol" -methods "$methods"
                 -cache "$cache" "$@")
  echo "${command[*]}" | sed "s|$data|DATA_DIR|g; s|$PWD/||g" > "$results/scans/$protocol.command"
  "${command[@]}" 2>&1 | grep -v "GeodesicFPS::compute" | tee "$results/scans/$protocol.log"
}

run meshes "$data"
make_noisy_clouds "$results/scans/noisy_clouds_collection"
run noisy_clouds "$results/scans/noisy_clouds_collection"
run noisy_clouds_smoothed "$results/scans/noisy_clouds_collection" -smoothing 2
for views in 1 2 3; do
  for seed in 1 2; do
    folder="$results/scans/views${views}_seed${seed}_queries"
    make_scans "$folder" "$views" "$seed"
    run "views${views}_seed${seed}" "$data" -queries "$folder"
    # Smoothing only reaches the scans: the meshes are sampled, not smoothed.
    [ "$views" != 1 ] || run "views${views}_seed${seed}_smoothed" "$data" -queries "$folder" -smoothing 2
  done
done

/usr/bin/python3 bench/write_scans_md.py "$results/scans" docs/SCANS.md
echo "wrote docs/SCANS.md"
