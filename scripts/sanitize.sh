#!/usr/bin/env bash
# Builds the server, engine and client suites with AddressSanitizer + UndefinedBehaviorSanitizer
# (gcc, in build-asan/) and runs them: any report fails the run. libtorch itself is not
# instrumented; our code, and everything it hands libtorch, is.
#   scripts/sanitize.sh [ctest args, e.g. -R Hardening]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOTIONSTYLE_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j"${MOTIONSTYLE_JOBS:-2}" --target motionstyle-server motionstyle motionstyle_server_tests \
  motionstyle_stylize_tests motionstyle_client_tests motionstyle_tests
# The one-definition-rule and container-overflow checks trip on libtorch's own uninstrumented
# code, not ours; leaks are checked (a test process's exit frees nothing by hand).
export ASAN_OPTIONS="detect_odr_violation=0:detect_container_overflow=0:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd build-asan
ctest --output-on-failure -j2 -R "Server|Hardening|Cors|Batcher|HttpRequestParser|QueryString|RequestParsing|FuzzCorpus|Transfer|EditContacts|Project|ClassifyStyle|Batch|Load|Remote|Local|Bvh|Contract|Contacts|RoundTrip|Gltf|UpAxis|RigPresets|ChannelLayout|PathCorrection|FootLock|PostureClassifier|TrajectoryError|FootSkating|Proportions|PostureRefinement|StyleMix|StyleCodeFile" "$@"
