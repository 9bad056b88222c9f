#!/usr/bin/env bash
# Builds and runs the benchmarks; the figures go into bench/RESULTS.md with the date.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
./build/bench/motion_bench --benchmark_repetitions="${REPETITIONS:-3}" \
  --benchmark_report_aggregates_only=true "$@"
./build/bench/nn_bench --benchmark_repetitions="${REPETITIONS:-3}" \
  --benchmark_report_aggregates_only=true "$@"
./build/bench/stylize_bench --benchmark_repetitions="${REPETITIONS:-3}" \
  --benchmark_report_aggregates_only=true "$@"
