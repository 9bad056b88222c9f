#!/usr/bin/env bash
# Installs whatever Debian packages are missing, then configures and builds everything.
# Safe to run again: it installs nothing that is there and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

# The stack (docs/design.md §1). OpenBLAS is what makes libtorch's CPU maths fast: without
# it libtorch falls back to reference BLAS and runs about ten times slower.
packages=(
  cmake g++ make pkg-config xz-utils
  libtorch-dev libopenblas0-pthread
  libcpp-httplib-dev nlohmann-json3-dev libspdlog-dev libtinygltf-dev
)
# The test and benchmark libraries; MOTIONSTYLE_TEST_TOOLS=0 (the container build, configured
# without tests and benchmarks) leaves them out.
[ "${MOTIONSTYLE_TEST_TOOLS:-1}" = 0 ] || packages+=(googletest libgtest-dev libgmock-dev libbenchmark-dev)
# Node.js and npm for the page (web/): Debian's, unless the machine has them already (some come
# with a Node.js of their own, which carries npm and conflicts with Debian's npm package).
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)
# The browser of the page's tests; MOTIONSTYLE_WEB_TESTS=0 (the container build) leaves it out.
web_tests=${MOTIONSTYLE_WEB_TESTS:-1}
[ "$web_tests" = 0 ] || packages+=(chromium)
# Blender for the round-trip tests (and its glTF add-on's numpy); MOTIONSTYLE_BLENDER_TESTS=0
# leaves them out.
[ "${MOTIONSTYLE_BLENDER_TESTS:-1}" = 0 ] || packages+=(blender python3-numpy)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_type=${MOTIONSTYLE_BUILD_TYPE:-Release}
# MOTIONSTYLE_CMAKE_ARGS: extra configure options (the container image builds without tests).
# shellcheck disable=SC2086
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" ${MOTIONSTYLE_CMAKE_ARGS:-} >/dev/null
# MOTIONSTYLE_TARGETS: what to build (default all; the container image builds the server and the client).
# shellcheck disable=SC2086
cmake --build build -j"${MOTIONSTYLE_JOBS:-2}" ${MOTIONSTYLE_TARGETS:+--target $MOTIONSTYLE_TARGETS}

# The page served at GET / (web/, three.js pinned in web/package-lock.json), and the tools of
# the browser and contract tests (playwright-core, @redocly/cli). Installed again only when the
# lock file changes; without it the server serves the API alone.
if [ ! -f web/node_modules/.package-lock.json ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  omit=""
  [ "$web_tests" = 0 ] && omit="--omit=dev"
  (cd web && npm ci --no-audit --no-fund --loglevel=error $omit)
fi
node web/build.mjs >/dev/null
