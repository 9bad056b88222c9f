#!/usr/bin/env bash
# Sets up whatever is missing (packages, build), then runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

# Some tests also run over the whole training set when it is at hand: unpack it once, beside
# the build, from ../shared/data (see data/samples/NOTICE.md for its licence).
archive=../shared/data/bandai-namco-2.tar.xz
if [ -z "${MOTIONSTYLE_DATA_DIR:-}" ] && [ -f "$archive" ]; then
  if [ ! -d build/data/bandai-namco-2/data ]; then
    echo "test: unpacking $archive into build/data"
    mkdir -p build/data
    tar -xJf "$archive" -C build/data
  fi
  export MOTIONSTYLE_DATA_DIR=$PWD/build/data/bandai-namco-2
fi

cd build
ctest --output-on-failure -j2 "$@"
