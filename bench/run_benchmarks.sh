#!/usr/bin/env bash
# Runs the issue-3 benchmarks on this machine and writes docs/BENCHMARKS.md with its SVG plots:
# pcl_isomatch_bench (Google Benchmark, with Boost's Dijkstra as a peer), SciPy's
# linear_sum_assignment on the same cost matrices, and the peak memory of a 200k-point signature
# (/usr/bin/time -v), all in one run.
#
# Usage: bench/run_benchmarks.sh DATA_DIR
#   DATA_DIR            the TOSCA folder (*.ply); read in place, never copied
# Environment:
#   BUILD_DIR           build folder (default: build), configured Release
#   REPETITIONS         repetitions of every case (default 5); medians are reported
#   LARGE_REPETITIONS   repetitions of the signatures of 100k+ points and N ≥ 512 (default auto:
#                       REPETITIONS when a 30k-point signature takes under 1 s, else 1)
#   JOBS                build jobs (default: nproc)
# Signatures the benchmarks need are cached in $BUILD_DIR/bench/signature_cache/<key>, where the
# key names the last commit of src/ and include/ (plus a hash of uncommitted changes there), so a
# change of the library computes them anew.
set -euo pipefail

if [ $# -ne 1 ] || [ ! -d "$1" ]; then
  echo "Usage: $0 DATA_DIR   (DATA_DIR: the TOSCA folder of *.ply meshes)" >&2
  exit 1
fi
root=$(cd "$(dirname "$0")/.." && pwd)
data_dir=$(cd "$1" && pwd)
build_dir=$(mkdir -p "${BUILD_DIR:-$root/build}" && cd "${BUILD_DIR:-$root/build}" && pwd)
repetitions=${REPETITIONS:-5}
large_repetitions=${LARGE_REPETITIONS:-auto}
jobs=${JOBS:-$(nproc)}
results=$build_dir/bench/results
bench=$build_dir/bench/pcl_isomatch_bench
started=$SECONDS

if [ ! -f "$data_dir/cat0.ply" ] || [ ! -f "$data_dir/cat1.ply" ]; then
  echo "$0: '$1' has no cat0.ply / cat1.ply; pass the TOSCA folder" >&2
  exit 1
fi
rm -rf "$results"
mkdir -p "$results"

# Runs a command after appending it to commands.txt, with this machine's paths replaced by the
# names the report explains ($DATA_DIR, $BUILD_DIR, $RESULTS, paths relative to the repository).
run () {
  local shown="" argument
  for argument in "$@"; do
    argument=${argument//$results/\$RESULTS}
    argument=${argument//$build_dir/\$BUILD_DIR}
    argument=${argument//$data_dir/\$DATA_DIR}
    argument=${argument//$root\//}
    [ "$argument" = "$root" ] && argument=.
    if [[ $argument =~ [^][A-Za-z0-9_./=:,+\$-] ]]; then
      shown+="'$argument' "
    elif [[ $argument == *\$* ]]; then
      shown+="\"$argument\" "
    else
      shown+="$argument "
    fi
  done
  echo "${shown% }" >> "$results/commands.txt"
  "$@"
}

library_key=$(bash "$root/bench/library_key.sh" "$root")
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unversioned)
[ -n "$(git -C "$root" status --porcelain -- src include apps bench 2>/dev/null)" ] && commit="$commit + uncommitted changes"
cache=$build_dir/bench/signature_cache/$library_key

{
  echo "date=$(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit=$commit"
  echo "library=$library_key"
  echo "nproc=$(nproc)"
  echo "cpu_model=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
  echo "memory=$(awk '/MemTotal/ {printf "%.1f GB", $2 * 1024 / 1e9}' /proc/meminfo)"
  echo "os=$(. /etc/os-release && echo "$PRETTY_NAME")"
  echo "kernel=$(uname -r)"
  echo "benchmark_library=$(dpkg-query -W -f='${Version}' libbenchmark-dev 2>/dev/null || echo unknown)"
  echo "cached_signatures_at_start=$(find "$cache" -name '*.pcd' 2>/dev/null | wc -l)"
  echo "load_start=$(cut -d' ' -f1-3 /proc/loadavg)"
  echo "repetitions=$repetitions"
} > "$results/machine.txt"

run bash "$root/bench/install_bench_dependencies.sh"
run cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPCL_ISOMATCH_BUILD_BENCHMARKS=ON
run cmake --build "$build_dir" -j "$jobs" --target pcl_isomatch_bench pcl_isomatch_signature

common=(--data="$data_dir" --cache="$cache")
gbench=(--benchmark_display_aggregates_only=true --benchmark_out_format=json)

# Matching, then SciPy on the very matrices it solved, so both see the same machine state.
run "$bench" "${common[@]}" --dump_costs="$results/costs"
run "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$repetitions" \
  --benchmark_filter='^BM_(Match|MatchPaper|Assignment)/' --benchmark_out="$results/match.json"
scipy_status=0
run /usr/bin/python3 "$root/bench/scipy_assignment.py" "$results/costs" "$results/scipy.json" \
  --repetitions "$repetitions" || scipy_status=$?

run "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$repetitions" \
  --benchmark_filter='^BM_Retrieval' --benchmark_out="$results/retrieval.json"

# One shortest-path run, ours against Boost's Dijkstra (as the tests' oracle uses it, and the efficient
# way) on the same eSIG, and 16 at once; the GDM on it
# alone and with the surface distances. The pairs are compared as ratios, so their repetitions
# are interleaved: a slow spell of the machine then falls on both sides alike.
run "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$repetitions" --benchmark_enable_random_interleaving=true \
  --benchmark_filter='^BM_(ShortestPaths|BatchedShortestPaths|BoostDijkstra|BoostCSRDijkstra|GDM|GDMWithSurfaceDistances)(/|$)' --benchmark_out="$results/shortest_paths.json"

# The hand-tuned pieces against the plain library way on the same inputs, interleaved as above.
run "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$repetitions" --benchmark_enable_random_interleaving=true \
  --benchmark_filter='^BM_(FenceQuantiles|NthElementQuantiles|ChiSquareCostMatrix/[0-9]+|ChiSquareCostMatrixPlain)$' --benchmark_out="$results/quantiles.json"

run "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$repetitions" \
  --benchmark_filter='^BM_Signature/(10000|30000)/|^BM_SignatureReferencePoints/(64|128|256)/' \
  --benchmark_out="$results/signature_small.json"

# What the huge-page advice buys: the 30k-point signature and the GDM again in processes without it,
# and without it but with glibc's own tunable, whose malloc advises huge pages for its large blocks.
mkdir -p "$results/huge_pages_off" "$results/glibc_hugetlb"
run env PCL_ISOMATCH_HUGE_PAGES=0 "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$repetitions" \
  --benchmark_filter='^BM_(Signature/30000/|GDM$)' --benchmark_out="$results/huge_pages_off/signature.json"
run env PCL_ISOMATCH_HUGE_PAGES=0 GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$bench" "${common[@]}" "${gbench[@]}" \
  --benchmark_repetitions="$repetitions" --benchmark_filter='^BM_(Signature/30000/|GDM$)' \
  --benchmark_out="$results/glibc_hugetlb/signature.json"

if [ "$large_repetitions" = auto ]; then
  large_repetitions=$(/usr/bin/python3 - "$results/signature_small.json" "$repetitions" <<'PYTHON'
import json, sys
runs = [r for r in json.load(open(sys.argv[1]))["benchmarks"] if r["run_name"].startswith("BM_Signature/30000/")]
medians = [r for r in runs if r.get("aggregate_name") == "median"] or [r for r in runs if r["run_type"] == "iteration"]
scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
print(sys.argv[2] if medians and medians[0]["real_time"] * scale[medians[0]["time_unit"]] < 1.0 else 1)
PYTHON
)
fi
echo "large_repetitions=$large_repetitions" >> "$results/machine.txt"
run "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$large_repetitions" \
  --benchmark_filter='^BM_Signature/(100000|200000|400000)/|^BM_SignatureUnthinned/|^BM_SignatureReferencePoints/(512|1024)/' \
  --benchmark_out="$results/signature_large.json"

# The Laplace–Beltrami stage, then SciPy's eigsh on the very Laplacians it solved.
run "$bench" "${common[@]}" --dump_laplacians="$results/laplacians"
run "$bench" "${common[@]}" "${gbench[@]}" --benchmark_repetitions="$repetitions" \
  --benchmark_filter='^BM_(PointCloudLaplacian|LaplacianEigenpairs|SpectralSignature)/' --benchmark_out="$results/spectral.json"
run /usr/bin/python3 "$root/bench/scipy_eigsh.py" "$results/laplacians" "$results/scipy_eigsh.json" \
  --repetitions "$repetitions"

# Peak memory of the whole app (read, sample, sign, write) at 200k points, as a user runs it.
run /usr/bin/time -v -o "$results/memory_200k.txt" "$build_dir/apps/pcl_isomatch_signature" \
  "$data_dir/cat0.ply" "$results/cat0_200k.pcd" -samples 200000 -method gdm > "$results/memory_200k_app.log"

{
  echo "load_end=$(cut -d' ' -f1-3 /proc/loadavg)"
  echo "total_seconds=$((SECONDS - started))"
} >> "$results/machine.txt"
run /usr/bin/python3 "$root/bench/write_benchmarks_md.py" "$results" "$root/docs"

if [ "$scipy_status" -ne 0 ]; then
  echo "$0: SciPy's optimal totals differ from ours (see docs/BENCHMARKS.md)" >&2
  exit 1
fi
