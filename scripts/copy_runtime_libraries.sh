#!/usr/bin/env bash
# Copies every shared library the given programs load (what ldd resolves, links followed) into
# DIR: the container image's runtime stage keeps those its base lacks, instead of the -dev
# packages' whole dependency trees.
#   scripts/copy_runtime_libraries.sh DIR PROGRAM...
set -euo pipefail
dir=$1
shift
mkdir -p "$dir"
ldd "$@" | awk '$2 == "=>" && $3 ~ /^\// {print $1, $3}' | sort -u |
  while read -r soname path; do cp -L "$path" "$dir/$soname"; done
if ldd "$@" | grep -q "not found"; then
  echo "copy_runtime_libraries: unresolved libraries:" >&2
  ldd "$@" | grep "not found" >&2
  exit 1
fi
echo "copy_runtime_libraries: $(ls "$dir" | wc -l) libraries, $(du -sh "$dir" | cut -f1) in $dir"
