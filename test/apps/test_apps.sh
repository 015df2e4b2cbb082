#!/usr/bin/env bash
# Runs the apps on a small synthetic collection; every check that fails is named, and the exit
# code is the number of failures.
set -u
apps=$1
scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
failures=0
passed=0
check () { # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}
files_differ () { [ -s "$1" ] && [ -s "$2" ] && ! cmp -s "$1" "$2"; }
# A bad invocation: exit code 1, exactly one line on stderr, no output file.
check_refused () { # check_refused NAME OUTPUT_FILE COMMAND...
  local name=$1 output=$2; shift 2
  "$@" > "$scratch/out.txt" 2> "$scratch/err.txt"
  local status=$?
  check "$name: exit 1 (got $status)" test "$status" -eq 1
  check "$name: one error line (got $(wc -l < "$scratch/err.txt"))" test "$(wc -l < "$scratch/err.txt")" -eq 1
  check "$name: no output file" test ! -e "$output"
}

"$apps/pcl_isomatch_synthetic" "$scratch/collection" -members 2 > /dev/null
check "synthetic collection written" test "$(ls "$scratch/collection"/*.ply | wc -l)" -eq 12

small=(-samples 3000 -n 32)
"$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/retrieval" -methods fps,d2 "${small[@]}" \
  > "$scratch/first.txt" 2>&1
check "retrieval runs" test $? -eq 0
check "metrics.csv header" test "$(head -1 "$scratch/retrieval/metrics.csv")" = "method,NN,FT,ST,P50,P100"
check "metrics.csv rows" test "$(wc -l < "$scratch/retrieval/metrics.csv")" -eq 3
for f in per_class.csv precision_recall.svg dissimilarity_fps.csv dissimilarity_fps.png dissimilarity_d2.png; do
  check "retrieval wrote $f" test -s "$scratch/retrieval/$f"
done
cp "$scratch/retrieval/dissimilarity_fps.csv" "$scratch/first_matrix.csv"
"$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/retrieval" -methods fps,d2 "${small[@]}" \
  > "$scratch/second.txt" 2>&1
check "re-run recomputes nothing" grep -q "Descriptors: 0 computed, 24 from the cache" "$scratch/second.txt"
check "re-run gives the same matrix" cmp -s "$scratch/first_matrix.csv" "$scratch/retrieval/dissimilarity_fps.csv"
check "no temporary file left" test -z "$(find "$scratch/retrieval" -name '*.tmp.*')"

shape="$scratch/collection/tube0.ply"
"$apps/pcl_isomatch_signature" "$shape" "$scratch/tube0.pcd" "${small[@]}" -references "$scratch/refs.pcd" > /dev/null 2>&1
check "signature written" test -s "$scratch/tube0.pcd"
check "reference points written" grep -q "^POINTS 32" "$scratch/refs.pcd"
"$apps/pcl_isomatch_match" "$scratch/tube0.pcd" "$scratch/tube0.pcd" > "$scratch/match.txt" 2>&1
check "self-match is 0" grep -qx "dissimilarity: 0" "$scratch/match.txt"
"$apps/pcl_isomatch_match" "$scratch/tube0.pcd" "$scratch/collection/figure0.ply" "${small[@]}" > "$scratch/match2.txt" 2>&1
check "match of a signature and a mesh" grep -q "^dissimilarity: [0-9]" "$scratch/match2.txt"
for method in gdm paper spectral_size; do
  "$apps/pcl_isomatch_match" "$shape" "$scratch/collection/figure0.ply" "${small[@]}" -method "$method" \
    > "$scratch/match_$method.txt" 2>&1
  check "match -method $method" grep -q "^dissimilarity: [0-9]" "$scratch/match_$method.txt"
done
"$apps/pcl_isomatch_signature" "$shape" "$scratch/tube0_gdm.pcd" "${small[@]}" -method gdm > /dev/null 2>&1
check "GDM signature written" test -s "$scratch/tube0_gdm.pcd"
"$apps/pcl_isomatch_match" "$scratch/tube0_gdm.pcd" "$shape" "${small[@]}" -method gdm > "$scratch/match3.txt" 2>&1
check "GDM signature matches its mesh with -method gdm" grep -q "^dissimilarity: 0$" "$scratch/match3.txt"
# The default is the spectral method in the retrieval app too.
"$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/retrieval_default" "${small[@]}" > /dev/null 2>&1
check "retrieval's default method is spectral" grep -q "^spectral," "$scratch/retrieval_default/metrics.csv"
"$apps/pcl_isomatch_sample" "$shape" "$scratch/tube0_cloud.pcd" -samples 2000 > /dev/null 2>&1
check "sample writes 2000 points" grep -aq "^POINTS 2000" "$scratch/tube0_cloud.pcd"
"$apps/pcl_isomatch_sample" "$shape" "$scratch/tube0_exact.pcd" -samples 2000 -xyz > /dev/null 2>&1
"$apps/pcl_isomatch_sample" "$shape" "$scratch/tube0_noisy.pcd" -samples 2000 -xyz -noise 0.003 > /dev/null 2>&1
"$apps/pcl_isomatch_sample" "$shape" "$scratch/tube0_noisy2.pcd" -samples 2000 -xyz -noise 0.003 > /dev/null 2>&1
check "sample -noise moves the points" files_differ "$scratch/tube0_exact.pcd" "$scratch/tube0_noisy.pcd"
check "sample -noise is seeded" cmp -s "$scratch/tube0_noisy.pcd" "$scratch/tube0_noisy2.pcd"
"$apps/pcl_isomatch_signature" "$scratch/tube0_noisy.pcd" "$scratch/noisy_signature.pcd" -n 32 > /dev/null 2>&1
"$apps/pcl_isomatch_signature" "$scratch/tube0_noisy.pcd" "$scratch/smoothed_signature.pcd" -n 32 -smoothing 2 \
  > "$scratch/smoothed.txt" 2>&1
check "signature of a smoothed noisy cloud" test -s "$scratch/smoothed_signature.pcd"
check "smoothing changes the signature" files_differ "$scratch/noisy_signature.pcd" "$scratch/smoothed_signature.pcd"
"$apps/pcl_isomatch_scan" "$shape" "$scratch/tube0_scan.pcd" -seed 3 -views 2 > /dev/null 2>&1
check "scan writes an x y z cloud" grep -aq "^FIELDS x y z$" "$scratch/tube0_scan.pcd"
"$apps/pcl_isomatch_signature" "$scratch/tube0_scan.pcd" "$scratch/tube0_scan_signature.pcd" -n 32 > /dev/null 2>&1
check "a scan has a signature" test -s "$scratch/tube0_scan_signature.pcd"
# Scans as queries against the collection: queries × collection matrices, the gallery from the cache.
mkdir -p "$scratch/scans"
"$apps/pcl_isomatch_scan" "$shape" "$scratch/scans/tube0.pcd" -seed 5 > /dev/null 2>&1
"$apps/pcl_isomatch_scan" "$scratch/collection/figure1.ply" "$scratch/scans/figure1.pcd" -seed 6 > /dev/null 2>&1
"$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/retrieval_scans" -queries "$scratch/scans" \
  -methods fps,d2 -cache "$scratch/retrieval/cache" "${small[@]}" > "$scratch/scans.txt" 2>&1
check "retrieval -queries runs" test $? -eq 0
check "retrieval -queries describes only the queries" grep -q "Descriptors: 4 computed, 24 from the cache" "$scratch/scans.txt"
check "retrieval -queries: a row per query" test "$(wc -l < "$scratch/retrieval_scans/dissimilarity_fps.csv")" -eq 3
check "retrieval -queries: a column per collection shape" \
  test "$(head -1 "$scratch/retrieval_scans/dissimilarity_fps.csv" | tr ',' '\n' | wc -l)" -eq 13
check "retrieval -queries: metrics" test "$(wc -l < "$scratch/retrieval_scans/metrics.csv")" -eq 3

check_refused "signature of a missing file" "$scratch/x.pcd" "$apps/pcl_isomatch_signature" "$scratch/none.ply" "$scratch/x.pcd"
check_refused "signature into a missing folder" "$scratch/no/x.pcd" "$apps/pcl_isomatch_signature" "$shape" "$scratch/no/x.pcd" "${small[@]}"
check_refused "malformed -n" "$scratch/x.pcd" "$apps/pcl_isomatch_signature" "$shape" "$scratch/x.pcd" -n abc
check_refused "unknown option" "$scratch/x.pcd" "$apps/pcl_isomatch_signature" "$shape" "$scratch/x.pcd" -bogus 3
check_refused "match of a text file" "$scratch/none" "$apps/pcl_isomatch_match" "$scratch/match.txt" "$shape"
check_refused "match of different N" "$scratch/none" "$apps/pcl_isomatch_match" "$scratch/tube0.pcd" "$shape" -samples 3000 -n 16
check_refused "retrieval of a missing folder" "$scratch/r2" "$apps/pcl_isomatch_retrieval" "$scratch/none" "$scratch/r2"
mkdir -p "$scratch/foreign_scans" && cp "$scratch/scans/tube0.pcd" "$scratch/foreign_scans/vase0.pcd"
check_refused "retrieval of queries of no class of the collection" "$scratch/r8" "$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/r8" -queries "$scratch/foreign_scans"
check_refused "retrieval with a missing query folder" "$scratch/r7" "$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/r7" -queries "$scratch/none"
check_refused "retrieval with an unknown method" "$scratch/r3" "$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/r3" -methods blossom
check_refused "sample of a missing file" "$scratch/c.pcd" "$apps/pcl_isomatch_sample" "$scratch/none.off" "$scratch/c.pcd"
check_refused "negative -smoothing" "$scratch/x.pcd" "$apps/pcl_isomatch_signature" "$scratch/tube0_noisy.pcd" "$scratch/x.pcd" -smoothing -1
check_refused "sample -noise without -xyz" "$scratch/c.pcd" "$apps/pcl_isomatch_sample" "$shape" "$scratch/c.pcd" -noise 0.01
check_refused "sample of negative noise" "$scratch/c.pcd" "$apps/pcl_isomatch_sample" "$shape" "$scratch/c.pcd" -xyz -noise -1
check_refused "scan of a missing file" "$scratch/c.pcd" "$apps/pcl_isomatch_scan" "$scratch/none.off" "$scratch/c.pcd"
check_refused "scan of 0 views" "$scratch/c.pcd" "$apps/pcl_isomatch_scan" "$shape" "$scratch/c.pcd" -views 0
check_refused "scan of a malformed resolution" "$scratch/c.pcd" "$apps/pcl_isomatch_scan" "$shape" "$scratch/c.pcd" -resolution 640
check_refused "scan from inside the mesh" "$scratch/c.pcd" "$apps/pcl_isomatch_scan" "$shape" "$scratch/c.pcd" -distance 0.5
check_refused "scan into a missing folder" "$scratch/no/c.pcd" "$apps/pcl_isomatch_scan" "$shape" "$scratch/no/c.pcd"

check_refused "match of different B" "$scratch/none" "$apps/pcl_isomatch_match" "$scratch/tube0_gdm.pcd" "$shape" "${small[@]}" -method gdm -bins 8
check_refused "GDM option with the spectral method" "$scratch/x.pcd" "$apps/pcl_isomatch_signature" "$shape" "$scratch/x.pcd" -bins 8
check_refused "spectral signature matched as a GDM one" "$scratch/none" "$apps/pcl_isomatch_match" "$scratch/tube0.pcd" "$scratch/tube0_gdm.pcd" -method gdm
check_refused "GDM signature matched as a spectral one" "$scratch/none" "$apps/pcl_isomatch_match" "$scratch/tube0_gdm.pcd" "$scratch/tube0.pcd"
check_refused "unknown -method" "$scratch/x.pcd" "$apps/pcl_isomatch_signature" "$shape" "$scratch/x.pcd" -method dna
check_refused "retrieval takes -methods, not -method" "$scratch/r6" "$apps/pcl_isomatch_retrieval" "$scratch/collection" "$scratch/r6" -method gdm
check_refused "signature into a place nobody may write" "/proc/self/x.pcd" "$apps/pcl_isomatch_signature" "$shape" /proc/self/x.pcd "${small[@]}"
head -c 400 "$scratch/tube0.pcd" > "$scratch/cut_signature.pcd"
check_refused "match of a truncated signature" "$scratch/none" "$apps/pcl_isomatch_match" "$scratch/cut_signature.pcd" "$scratch/tube0.pcd"
check_refused "retrieval into a place nobody may write" "/proc/self/out" "$apps/pcl_isomatch_retrieval" "$scratch/collection" /proc/self/out
# Bad input files of every kind, for the app that reads surfaces and the one that reads signatures.
mkdir -p "$scratch/folder.ply"
: > "$scratch/empty.ply"
cp "$shape" "$scratch/mesh_behind.pcd"
head -c 2000 "$shape" > "$scratch/cut_mesh.ply"
for input in folder.ply empty.ply mesh_behind.pcd cut_mesh.ply; do
  check_refused "signature of $input" "$scratch/x.pcd" "$apps/pcl_isomatch_signature" "$scratch/$input" "$scratch/x.pcd" "${small[@]}"
  check_refused "sample of $input" "$scratch/c.pcd" "$apps/pcl_isomatch_sample" "$scratch/$input" "$scratch/c.pcd"
  check_refused "scan of $input" "$scratch/c.pcd" "$apps/pcl_isomatch_scan" "$scratch/$input" "$scratch/c.pcd"
  check_refused "match of $input" "$scratch/none" "$apps/pcl_isomatch_match" "$scratch/$input" "$scratch/tube0.pcd"
done
check_refused "sample into a missing folder" "$scratch/no/c.pcd" "$apps/pcl_isomatch_sample" "$shape" "$scratch/no/c.pcd"
check_refused "sample of 0 points" "$scratch/c.pcd" "$apps/pcl_isomatch_sample" "$shape" "$scratch/c.pcd" -samples 0
check_refused "signature with fewer samples than reference points" "$scratch/x.pcd" \
  "$apps/pcl_isomatch_signature" "$shape" "$scratch/x.pcd" -samples 20 -n 32
check_refused "synthetic into a place nobody may write" "/proc/self/collection" "$apps/pcl_isomatch_synthetic" /proc/self/collection -members 1
check_refused "synthetic with 0 members" "$scratch/s2" "$apps/pcl_isomatch_synthetic" "$scratch/s2" -members 0
check_refused "synthetic with an unknown option" "$scratch/s3" "$apps/pcl_isomatch_synthetic" "$scratch/s3" -bogus 1
check_refused "demo into a place nobody may write" "/proc/self/demo" "$apps/pcl_isomatch_demo" /proc/self/demo
check_refused "demo with 1 member per class" "$scratch/d2" "$apps/pcl_isomatch_demo" "$scratch/d2" -members 1
check_refused "demo with a malformed -n" "$scratch/d3" "$apps/pcl_isomatch_demo" "$scratch/d3" -n 1.5
mkdir -p "$scratch/broken_collection" && cp "$scratch/collection/tube0.ply" "$scratch/collection/figure0.ply" "$scratch/broken_collection/"
head -c 300 "$scratch/collection/sheet0.ply" > "$scratch/broken_collection/sheet0.ply"
"$apps/pcl_isomatch_retrieval" "$scratch/broken_collection" "$scratch/r4" "${small[@]}" > /dev/null 2> "$scratch/err.txt"
check "retrieval of a collection with a truncated mesh: exit 1" test $? -eq 1
check "retrieval of a collection with a truncated mesh: last line names it" \
  grep -q "sheet0.ply.*truncated or corrupt" <(tail -1 "$scratch/err.txt")

# Determinism: the same input and seed give the same signature file, byte for byte, on any
# number of threads and in every run, for the spectral signature and both ways of choosing the
# GDM signature's reference points.
for sampling in fps us spectral; do
  for run in threads1 threads2 again; do
    threads=$([ "$run" = threads1 ] && echo 1 || echo 2)
    method=(-method gdm -sampling "$sampling")
    [ "$sampling" = spectral ] && method=()
    "$apps/pcl_isomatch_signature" "$shape" "$scratch/$sampling-$run.pcd" "${small[@]}" "${method[@]}" \
      -threads "$threads" > /dev/null 2>&1
  done
  check "$sampling signature written" test -s "$scratch/$sampling-threads1.pcd"
  check "$sampling signature: same bytes on 1 and 2 threads" cmp -s "$scratch/$sampling-threads1.pcd" "$scratch/$sampling-threads2.pcd"
  check "$sampling signature: same bytes in a second run" cmp -s "$scratch/$sampling-threads2.pcd" "$scratch/$sampling-again.pcd"
done
differ () { ! cmp -s "$1" "$2"; }
check "fps and us signatures differ" differ "$scratch/fps-threads1.pcd" "$scratch/us-threads1.pcd"

# A surface in two separate parts: the largest is used, and the user is told so (stdout and a
# warning), never silently. Two spheres (2000 and 1000 points, evenly spread) 5 radii apart.
awk 'BEGIN {
  n1 = 2000; n2 = 1000; golden = 3.14159265358979 * (3 - sqrt (5))
  printf "VERSION 0.7\nFIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
  printf "COUNT 1 1 1 1 1 1\nWIDTH %d\nHEIGHT 1\nPOINTS %d\nDATA ascii\n", n1 + n2, n1 + n2
  for (s = 0; s < 2; s++) {
    n = s == 0 ? n1 : n2
    for (i = 0; i < n; i++) {
      z = 1 - 2 * (i + 0.5) / n; r = sqrt (1 - z * z); a = golden * i
      x = r * cos (a); y = r * sin (a)
      printf "%.6f %.6f %.6f %.6f %.6f %.6f\n", x + 5 * s, y, z, x, y, z
    }
  }
}' > "$scratch/two_spheres.pcd"
"$apps/pcl_isomatch_signature" "$scratch/two_spheres.pcd" "$scratch/two_spheres_signature.pcd" -n 32 -method gdm \
  > "$scratch/out.txt" 2> "$scratch/err.txt"
check "two spheres: signature written" test -s "$scratch/two_spheres_signature.pcd"
check "two spheres: the output says 1000 points were left out" \
  grep -q "1000 points outside the largest connected component left out" "$scratch/out.txt"
check "two spheres: a warning says so" grep -q "connected components; sampling the largest (2000 vertices)" "$scratch/err.txt"
"$apps/pcl_isomatch_signature" "$scratch/two_spheres.pcd" "$scratch/two_spheres_spectral.pcd" -n 32 \
  > "$scratch/out.txt" 2> "$scratch/err.txt"
check "two spheres: spectral signature written" test -s "$scratch/two_spheres_spectral.pcd"
check "two spheres: spectral, a warning says the largest part is used" grep -q "sampling the largest (2000 vertices)" "$scratch/err.txt"
for app in signature match retrieval demo; do
  "$apps/pcl_isomatch_$app" -h > "$scratch/help.txt" 2>&1
  check "pcl_isomatch_$app -h documents the largest-part fallback" grep -q "described by its largest part" "$scratch/help.txt"
done

echo "apps: $passed passed, $failures failed"
exit "$failures"
