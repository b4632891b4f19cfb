#!/usr/bin/env bash
# Set up (missing Debian packages only), build, and run the default scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target hbird_cli
build/hbird run scenarios/paper_noilc.yaml "$@"
