#!/usr/bin/env bash
# Sets up what is missing (Debian packages, the build), then serves the bundled model:
#   scripts/serve.sh [motionstyle-server flags...]     e.g. --port 9000 --workers 2
# Defaults: 127.0.0.1:8080, models/default, one worker per core with one thread each.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >&2
exec build/server/motionstyle-server --models models/default "$@"
