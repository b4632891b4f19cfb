#!/usr/bin/env bash
# `pip install .` from the source tree into a fresh venv of Debian's python3
# (with its site-packages, so numpy is there): `import hbird` then works from
# another directory without PYTHONPATH, and the module imported is the
# installed one. A venv without numpy is refused in one line that names
# Debian's interpreter, before anything is built.
# Usage: pip_install_test.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
source_dir=$1 build_dir=$2 python=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset PYTHONPATH
export HBIRD_PIP_BUILD_DIR=$build_dir  # reuse the suite's tree: only packs

"$python" -m venv --system-site-packages "$work/with-numpy"
"$work/with-numpy/bin/pip" install --no-index --quiet "$source_dir"
cd "$work"
"$work/with-numpy/bin/python" - "$work/with-numpy" <<'PY'
import sys
import hbird
assert hbird.__file__.startswith(sys.argv[1]), hbird.__file__
assert hbird.__version__, "no version"
print("installed:", hbird.__file__)
PY

"$python" -m venv "$work/without-numpy"
if "$work/without-numpy/bin/pip" install --no-index "$source_dir" >"$work/out.txt" 2>&1; then
  echo "FAIL: an interpreter without numpy was accepted" >&2
  exit 1
fi
if ! grep -q "needs numpy, which $work/without-numpy/bin/python3 does not have; Debian's /usr/bin/python3 has it" "$work/out.txt"; then
  echo "FAIL: the refusal does not name the interpreters:" >&2
  cat "$work/out.txt" >&2
  exit 1
fi
echo "pip install: ok"
