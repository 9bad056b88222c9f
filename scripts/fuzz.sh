#!/usr/bin/env bash
# Builds the libFuzzer target with clang and fuzzes the BVH reader for N seconds (default 600).
# New inputs go to fuzz/corpus-work/ (ignored); crashes to fuzz/crashes/, to be kept as
# regression tests under tests/data/bvh_fuzz_regressions/. To keep what a run found, minimise
# it into the committed seed corpus, which the test suite replays:
#   build-fuzz/fuzz/bvh_reader_fuzzer -merge=1 fuzz/corpus/bvh_reader fuzz/corpus-work
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOTIONSTYLE_BUILD_FUZZ=ON -DMOTIONSTYLE_BUILD_TESTS=OFF -DMOTIONSTYLE_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j2 --target bvh_reader_fuzzer
mkdir -p fuzz/corpus-work fuzz/crashes
./build-fuzz/fuzz/bvh_reader_fuzzer -max_total_time="$seconds" -max_len=65536 -timeout=10 \
  -rss_limit_mb=2048 -artifact_prefix=fuzz/crashes/ -print_final_stats=1 \
  fuzz/corpus-work fuzz/corpus/bvh_reader
