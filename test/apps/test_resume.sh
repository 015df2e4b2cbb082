#!/usr/bin/env bash
# usage: test_resume.sh APPS_DIR SCRATCH_DIR [MEMBERS] [MEMORY_LIMIT_MB]
# pcl_isomatch_retrieval on a synthetic collection (6 × MEMBERS shapes), stopped by SIGINT, then
# killed by SIGKILL, then run to the end: the last run resumes from the cache, recomputes only
# what is missing (and a cached file damaged on disk), writes the same matrix as an
# uninterrupted run and leaves no temporary file; its peak memory stays below MEMORY_LIMIT_MB.
# Every check that fails is named, and the exit code is the number of failures.
set -u
apps=$1
scratch=$2
members=${3:-84}
memory_limit_mb=${4:-300}
rm -rf "$scratch" && mkdir -p "$scratch"
failures=0
passed=0
check () { # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}

"$apps/pcl_isomatch_synthetic" "$scratch/collection" -members "$members" > /dev/null
shapes=$((6 * members))
check "synthetic collection of $shapes shapes" test "$(ls "$scratch/collection" | wc -l)" -eq "$shapes"
# The paper-style method keeps 504 shapes quick; the resume logic is the same for every method.
settings=(-methods fps -samples 2000 -n 32)
retrieval () { # retrieval OUT_DIR: runs in the background, its pid in $pid, its output in OUT_DIR.log/.err
  "$apps/pcl_isomatch_retrieval" "$scratch/collection" "$1" "${settings[@]}" > "$1.log" 2> "$1.err" &
  pid=$!
}
cached () { # the complete descriptors in the cache of OUT_DIR
  find "$1/cache/fps" -name '*.pcd' 2> /dev/null | wc -l
}
wait_for_cache () { # wait_for_cache OUT_DIR COUNT: until COUNT descriptors are cached or the run ends
  local waited=0
  while [ "$(cached "$1")" -lt "$2" ] && kill -0 "$pid" 2> /dev/null && [ "$waited" -lt 1200 ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
}

# The reference: one run from start to end.
retrieval "$scratch/whole"
wait "$pid"
check "uninterrupted run succeeds" test $? -eq 0
peak=$(sed -n 's/.*peak memory \([0-9]*\) MB.*/\1/p' "$scratch/whole.log")
check "peak memory reported and below $memory_limit_mb MB (got ${peak:-none})" test "${peak:-100000}" -lt "$memory_limit_mb"

# SIGINT: a prompt stop with a clear last line and status 130.
out=$scratch/resumed
retrieval "$out"
wait_for_cache "$out" $((shapes / 5))
kill -INT "$pid"
start=$(date +%s%N)
wait "$pid"
status=$?
stop_ms=$(( ($(date +%s%N) - start) / 1000000 ))
check "SIGINT: status 130 (got $status)" test "$status" -eq 130
check "SIGINT: stopped within 10 s (took $stop_ms ms)" test "$stop_ms" -lt 10000
check "SIGINT: last line says it was interrupted and how to resume" \
  grep -q "^interrupted after .* run again to resume$" <(tail -1 "$out.err")
after_interrupt=$(cached "$out")
check "SIGINT: some but not all shapes cached ($after_interrupt)" test "$after_interrupt" -gt 0 -a "$after_interrupt" -lt "$shapes"

# SIGKILL: no chance to clean up.
retrieval "$out"
wait_for_cache "$out" $((after_interrupt + shapes / 5))
kill -KILL "$pid"
wait "$pid" 2> /dev/null
after_kill=$(cached "$out")
check "SIGKILL: the second run added to the cache ($after_interrupt → $after_kill)" test "$after_kill" -gt "$after_interrupt"
check "SIGKILL: still not all shapes cached" test "$after_kill" -lt "$shapes"

# What a power cut or a killed writer can leave: a temporary file of a dead process, and a
# cached descriptor damaged on disk (it must be computed again).
true &
dead=$!
wait "$dead"
some_descriptor=$(find "$out/cache/fps" -name '*.pcd' | sort | head -1)
cp "$some_descriptor" "$some_descriptor.tmp.$dead.123"
head -c 40 "$some_descriptor" > "$scratch/damaged" && mv "$scratch/damaged" "$some_descriptor"
echo "partial" > "$out/metrics.csv.tmp.$dead.7"
valid=$((after_kill - 1))

# The last run resumes and must give the reference's matrix.
retrieval "$out"
wait "$pid"
check "resumed run succeeds" test $? -eq 0
check "resumed run computes only the $((shapes - valid)) missing descriptors" \
  grep -q "Descriptors: $((shapes - valid)) computed, $valid from the cache" "$out.log"
check "resumed run gives the uninterrupted run's matrix" cmp -s "$scratch/whole/dissimilarity_fps.csv" "$out/dissimilarity_fps.csv"
check "resumed run gives the uninterrupted run's metrics" cmp -s "$scratch/whole/metrics.csv" "$out/metrics.csv"
check "no temporary file left" test -z "$(find "$out" -name '*.tmp.*')"

echo "resume: $passed passed, $failures failed"
exit "$failures"
