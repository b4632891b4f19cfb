#!/usr/bin/env bash
# Installs the Debian 12 packages hbird needs that are missing, and nothing else.
# Safe to run again: it only calls apt when something is absent.
set -euo pipefail

# libqhull-dev: Debian's mujoco CMake package lists its headers as an include dir.
packages=(
  build-essential cmake pkg-config
  libmujoco-dev libqhull-dev libeigen3-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfmt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libssl-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev gnuplot-nox
  parallel  # GNU parallel: the sharded-sweep test and docs
  # The Python module, its tests and example (Debian's python3 has numpy).
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  python3-venv python3-pip  # pip install . (tests/python/pip_install_test.sh)
  python3-scipy  # examples/python: Cholesky factor and triangular solves
  libopenblas0-pthread  # numpy's BLAS: the reference one makes Python laws slow
  libmatio-dev  # run.mat / sweep.mat (hbird/matfile)
  zlib1g-dev  # checking a written .mat whole (hbird/matfile)
  libpng-dev    # the browser test reads its screenshot
  libnlopt-cxx-dev  # hbird fit: derivative-free optimisers (BOBYQA, Nelder-Mead)
  mkdocs  # scripts/docs.sh: the documentation site (strict build in CI)
  chromium      # the browser test of report.html (headless, no network)
  # scripts/fuzz.sh: clang 14 and its runtime libraries (libFuzzer, ASan, UBSan)
  clang libclang-rt-14-dev
  # tests/slurm: a one-node Slurm cluster (slurmctld, slurmd, clients) and munge
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: all packages present" >&2
fi

# The report's 3D replay inlines three.js, from npm at the version pinned in
# third_party/replay/package-lock.json, into third_party/replay/node_modules
# (ignored by git; the build embeds it). npm is Debian's unless one is on PATH.
if ! command -v npm >/dev/null 2>&1; then
  echo "setup: installing npm" >&2
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get install -y -qq --no-install-recommends npm >/dev/null
fi
replay_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/third_party/replay"
if [[ ! -f "$replay_dir/node_modules/three/build/three.module.min.js" ]]; then
  echo "setup: npm ci in $replay_dir (three.js for the report's replay)" >&2
  (cd "$replay_dir" && npm ci --no-audit --no-fund --ignore-scripts >/dev/null)
fi
