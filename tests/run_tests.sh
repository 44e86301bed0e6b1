#!/usr/bin/env bash
# tests/run_tests.sh -- runs the test binary as two shards side by side (one per core of
# the 2-core machine) and adds up their summaries.
#
# Usage: bash tests/run_tests.sh BIN FILTER [FILTER_1]
#   BIN       the directory of the problem binaries and of `tests` (build or build-debug)
#   FILTER    a GoogleTest filter: with FILTER_1, the filter of the first shard (and
#             FILTER_1 that of the second); alone, split in two by GoogleTest's sharding
# Each shard is logged to BIN/test-shard-N.log; the logs are shown in full, then the one
# summary line "tests: N passed, M failed" that CI reads. Exits 1 if either shard failed.
set -uo pipefail
bin=$1; filter0=$2; filter1=${3:-}
run_shard() {  # run_shard N FILTER [environment ...]
    local n=$1 filter=$2; shift 2
    env "$@" "$bin/tests" --bin="$bin" --gtest_filter="$filter" > "$bin/test-shard-$n.log" 2>&1
}
if [ -n "$filter1" ]; then
    run_shard 0 "$filter0" & shard0=$!
    run_shard 1 "$filter1"; status1=$?
else
    run_shard 0 "$filter0" GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=0 & shard0=$!
    run_shard 1 "$filter0" GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=1; status1=$?
fi
wait $shard0
status0=$?
grep -hv '^tests: ' "$bin/test-shard-0.log" "$bin/test-shard-1.log"
cat "$bin/test-shard-0.log" "$bin/test-shard-1.log" |
    awk '/^tests: [0-9]+ passed, [0-9]+ failed$/ {p += $2; f += $4} END {printf "tests: %d passed, %d failed\n", p, f}'
[ $status0 -eq 0 ] && [ $status1 -eq 0 ]
