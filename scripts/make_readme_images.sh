#!/usr/bin/env bash
# Makes the README's images from a real run of scenarios/paper_gilc.yaml:
#   docs/images/still.png        a frame of trials 1 and 16 side by side
#   docs/images/convergence.png  the run's convergence plot
# and the video they come from, renders/paper_gilc/trials_001_vs_016.mp4
# (videos stay out of git). No display is needed.
# Usage: scripts/make_readme_images.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
if [[ ! -x "$build/hbird" ]]; then
  scripts/setup.sh
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j"$(nproc)" --target hbird_cli
fi
unset DISPLAY
run=renders/paper_gilc
"$build/hbird" run scenarios/paper_gilc.yaml --out "$run" --quiet --render
"$build/hbird" render "$run" --still 3.0 --out docs/images/still.png \
  --set render.width_px=800 --set render.height_px=480
cp "$run/convergence.png" docs/images/convergence.png
ls -l docs/images/still.png docs/images/convergence.png
