#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and fuzzes each for N seconds
# (default 600): scripts/fuzz.sh [seconds] [target...]; targets: bvh_reader gltf_reader
# http_request request_body query_and_headers (default: all, one after the other).
# New inputs go to fuzz/corpus-work/TARGET (ignored); crashes to fuzz/crashes/, to be kept as
# regression tests. To keep what a run found, minimise it into the committed seed corpus,
# which the test suite replays:
#   build-fuzz/fuzz/TARGET_fuzzer -merge=1 fuzz/corpus/TARGET fuzz/corpus-work/TARGET
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(bvh_reader gltf_reader http_request request_body query_and_headers)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOTIONSTYLE_BUILD_FUZZ=ON -DMOTIONSTYLE_BUILD_TESTS=OFF -DMOTIONSTYLE_BUILD_BENCH=OFF >/dev/null
for t in "${targets[@]}"; do cmake --build build-fuzz -j2 --target "${t}_fuzzer"; done
mkdir -p fuzz/crashes
for t in "${targets[@]}"; do
  mkdir -p "fuzz/corpus-work/$t" "fuzz/corpus/$t"
  echo "fuzz: $t for $seconds s"
  "./build-fuzz/fuzz/${t}_fuzzer" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix=fuzz/crashes/ -print_final_stats=1 \
    "fuzz/corpus-work/$t" "fuzz/corpus/$t"
done
