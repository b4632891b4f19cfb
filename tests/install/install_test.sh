#!/usr/bin/env bash
# The installed package on its own: installs hbird into a temporary prefix,
# moves the prefix elsewhere (so nothing can point back at the build tree),
# builds examples/custom_law out of tree against that prefix only, as on a
# machine without the MuJoCo, NLopt, yaml-cpp, nlohmann-json, CLI11, OSMesa,
# FFmpeg and matio development packages (their CMake packages disabled,
# pkg-config pointed at an empty directory; the same setting must fail for
# the components that need them, so the hiding is real), runs its scenario
# with the installed hbird, and checks that the inverse-model law contracts
# the error by |1 - gain| per trial, as theory says on the nominal model.
# usage: install_test.sh BUILD_DIR
set -euo pipefail
build_dir=$(cd "$1" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/hbird_install_XXXXXX")
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/staging" >/dev/null
mv "$work/staging" "$work/prefix"   # the installed tree, relocated
prefix=$work/prefix
example=$prefix/share/hbird/examples/custom_law

# What hbird::laws does not need, hidden: find_package of these fails, and
# pkg-config finds no module at all.
mkdir "$work/no_pkgconfig"
hidden=(-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
for package in mujoco NLopt yaml-cpp nlohmann_json CLI11; do
  hidden+=("-DCMAKE_DISABLE_FIND_PACKAGE_$package=TRUE")
done
export PKG_CONFIG_LIBDIR=$work/no_pkgconfig PKG_CONFIG_PATH=

# Control: with that hiding, each component needing one of them fails.
mkdir "$work/control"
for component in render fit matfile plant scenario; do
  cat >"$work/control/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.22)
project(control LANGUAGES CXX)
find_package(hbird REQUIRED COMPONENTS $component)
EOF
  if cmake -S "$work/control" -B "$work/control/build_$component" \
      -DCMAKE_PREFIX_PATH="$prefix" "${hidden[@]}" \
      >"$work/control/$component.log" 2>&1; then
    echo "COMPONENTS $component was found with its packages hidden"
    exit 1
  fi
done
# (CMake wraps the message: joined into one line first.)
tr -s '\n ' '  ' <"$work/control/render.log" |
  grep -q "need the pkg-config modules osmesa, which were not found" || {
  cat "$work/control/render.log"
  exit 1
}

cmake -S "$example" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  "${hidden[@]}" >/dev/null
unset PKG_CONFIG_LIBDIR PKG_CONFIG_PATH
# Found through the prefix, not the build tree or the sources.
hbird_dir=$(sed -n 's/^hbird_DIR:PATH=//p' "$work/example/CMakeCache.txt")
[[ $hbird_dir == "$prefix/"* ]] || { echo "hbird_DIR is $hbird_dir"; exit 1; }
cmake --build "$work/example" -j2 >/dev/null
plugin=$work/example/inverse_model_law.so
[[ -f $plugin ]]

"$prefix/bin/hbird" laws --plugin "$plugin" | grep -q '^inverse-model: '
gain=0.5
# The law declares itself u + L e (ABI 2's form), so validate predicts it:
# on the nominal model e_k = (1 - gain)^(k-1) e_1, over 6 trials 0.5^5.
"$prefix/bin/hbird" validate "$example/inverse_model.yaml" --plugin "$plugin" \
  --set law.settings.gain=$gain >"$work/validate.txt"
grep -Eq "predicted on the nominal model: \|\|e_K\|\| / \|\|e_1\|\| = 0\.031[23] \(monotone\)" \
  "$work/validate.txt" || { cat "$work/validate.txt"; exit 1; }
"$prefix/bin/hbird" run "$example/inverse_model.yaml" --plugin "$plugin" \
  --set law.settings.gain=$gain --out "$work/run" -q --no-plots >/dev/null

# ||e_{k+1}|| / ||e_k|| over roll and pitch must be |1 - gain| within 5% for
# every trial (no rotor saturates in this scenario, so the plant stays
# close to its linearised model).
/usr/bin/python3 - "$work/run/summary.json" "$gain" "$plugin" <<'PY'
import hashlib, json, math, sys
summary = json.load(open(sys.argv[1]))
gain = float(sys.argv[2])
norms = [math.hypot(t["error_2norm"]["roll"], t["error_2norm"]["pitch"])
         for t in summary["trials"]]
ratios = [b / a for a, b in zip(norms, norms[1:])]
expected = abs(1 - gain)
print("error 2-norms", ["%.3g" % n for n in norms])
print("ratios", ["%.3f" % r for r in ratios], "theory", expected)
assert len(ratios) == 5
for r in ratios:
    assert abs(r - expected) < 0.05 * expected, (r, expected)
assert all(t["saturated_samples"] == 0 for t in summary["trials"])
plugins = summary["provenance"]["plugins"]
digest = hashlib.sha256(open(sys.argv[3], "rb").read()).hexdigest()
assert plugins[0]["sha256"] == digest, plugins
PY
echo "install test: ok"
