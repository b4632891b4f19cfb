#!/usr/bin/env bash
# Builds the documentation site (mkdocs, strict: a broken link or a page
# missing from the nav fails) into build/site, after checking that the
# generated pages are current: the reference pages equal what build/hbird
# prints, and the scenario tables in README.md and docs/ equal what the
# scenario files say, and the measured-result blocks are stamped by the
# script that made them. Needs a built build/hbird (scripts/test.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
[[ -x build/hbird ]] || { echo "docs: build/hbird missing; run scripts/test.sh first" >&2; exit 1; }

generated=$(mktemp -d)
trap 'rm -rf "$generated"' EXIT
scripts/docs/reference_pages.sh build "$generated"
stale=0
for page in scenario-keys laws cli; do
  if ! cmp -s "$generated/$page.md" "docs/reference/$page.md"; then
    echo "docs: docs/reference/$page.md differs from what build/hbird prints; regenerate with: scripts/docs/reference_pages.sh build docs/reference" >&2
    stale=1
  fi
done
python3 scripts/docs/scenario_table.py --check README.md docs/reference/scenarios.md || stale=1
# Measured results are made by scripts/docs/measured.py from real runs (too
# slow for CI to repeat): every block must be one it knows, with its stamp.
python3 scripts/docs/measured.py --check || stale=1
((stale == 0)) || exit 1

start=$SECONDS
mkdocs build --strict --quiet --config-file mkdocs.yml --site-dir build/site
echo "docs: site built in build/site ($(find build/site -name '*.html' | wc -l) pages, $((SECONDS - start)) s)" >&2
