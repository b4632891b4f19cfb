#!/usr/bin/env bash
# Every installed header compiles on its own against the installed prefix:
# installs hbird into a temporary prefix, and for each include/hbird/PART/X.h
# compiles a source holding only `#include <hbird/PART/X.h>` (twice: the
# include guard), with exactly the flags a consumer linking that part's
# target gets from find_package(hbird COMPONENTS PART) - nothing from the
# build or source tree. A header that includes one not installed, or relies
# on an include it does not make, fails the build and so the test.
# usage: headers_test.sh BUILD_DIR
set -euo pipefail
build_dir=$(cd "$1" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/hbird_headers_XXXXXX")
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
prefix=$work/prefix
project=$work/project
mkdir -p "$project/src"

# The part's target for each header directory (cli's is hbird::commands).
target_of() { [[ $1 == cli ]] && echo commands || echo "$1"; }

count=0
{
  echo "cmake_minimum_required(VERSION 3.22)"
  echo "project(hbird_headers LANGUAGES CXX)"
  echo "set(CMAKE_CXX_STANDARD 20)"
  echo "set(CMAKE_CXX_STANDARD_REQUIRED ON)"
  echo "set(CMAKE_UNITY_BUILD OFF)"
  echo "find_package(hbird REQUIRED)"
  for dir in "$prefix"/include/hbird/*/; do
    part=$(basename "$dir")
    sources=()
    for header in "$dir"*.h; do
      name=$(basename "$header" .h)
      source=src/${part}__${name}.cc
      printf '#include <hbird/%s/%s.h>\n#include <hbird/%s/%s.h>\n' \
        "$part" "$name" "$part" "$name" >"$project/$source"
      sources+=("$source")
      count=$((count + 1))
    done
    echo "add_library(headers_$part OBJECT ${sources[*]})"
    echo "target_link_libraries(headers_$part PRIVATE hbird::$(target_of "$part"))"
  done
} >"$project/CMakeLists.txt"

# Every part that installs headers has some; fewer than 100 means the
# install lost a directory.
(( count >= 100 )) || { echo "only $count installed headers"; exit 1; }
cmake -S "$project" -B "$project/build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >/dev/null
if ! cmake --build "$project/build" -j2 >"$work/build.log" 2>&1; then
  grep -E "error|Error" "$work/build.log" | head -20
  exit 1
fi
echo "installed headers compiling on their own: $count"
