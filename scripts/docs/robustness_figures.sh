#!/usr/bin/env bash
# The certified vs flown intervals of docs/robustness.md: `hbird robust` on
# each shipped mismatch sweep (its own law, and fixed-beta gradient), as a
# Markdown table with the date, machine and commands. Usage:
#   bash scripts/docs/robustness_figures.sh [build/hbird [PNG]] > table.md
# With PNG, also a MuJoCo sweep of the inertia range (9 values, norm-optimal
# and fixed-beta gradient, the shipped file's trials) and its robustness.png
# (certified squares over the measured outcome) copied to PNG.
set -euo pipefail
hbird=${1:-build/hbird}
png=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases=(
  "mismatch_inertia|"
  "mismatch_inertia|--set law.name=gradient"
  "mismatch_motor_lag|"
  "mismatch_motor_lag|--set law.name=gradient"
  "mismatch_com_offset|"
  "mismatch_com_offset|--set feedback.enabled=false"
)
echo "Measured $(date -u +%Y-%m-%d) on $(uname -m) with $(nproc) cores, by"
echo "\`bash scripts/docs/robustness_figures.sh\`, which runs:"
echo
echo '```sh'
for c in "${cases[@]}"; do
  echo "$hbird robust scenarios/${c%%|*}.yaml ${c#*|} --json FILE"
done
echo '```'
echo
echo "| scenario | law | key | grid | certified (\|\|I - G_true L\|\| < 1) | flown monotone (linearised, e_1 = r) | gradient frequency margin (min) |"
echo "|---|---|---|---|---|---|---|"
i=0
for c in "${cases[@]}"; do
  name=${c%%|*}
  # shellcheck disable=SC2086
  "$hbird" robust "scenarios/$name.yaml" ${c#*|} --json "$work/$i.json" > /dev/null
  python3 - "$work/$i.json" "$name" "${c#*|}" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
extra = sys.argv[3].replace("--set ", "")
law = r["law"] + (f" ({extra})" if extra and "law.name" not in extra else "")
axis = r["axes"][0]
def runs(v):
    return ", ".join(f"[{a:.4g}, {b:.4g}]" for a, b in v) or "none"
margins = [p["frequency"]["margin"] for p in r["points"]
           if "frequency" in p and p["frequency"]["evaluated"]]
fm = f"{min(margins):.3g}" if margins else "-"
cert = runs(r["certified_intervals"]) if r["certifiable"] else "not certifiable"
print(f"| {sys.argv[2]} | {law} | {axis['key'].split('.')[1]} | "
      f"{len(axis['values'])} values in [{axis['low']:.4g}, {axis['high']:.4g}] | "
      f"{cert} ({r['certified_points']} of {len(r['points'])}) | "
      f"{runs(r['flown_monotone_intervals'])} | {fm} |")
PY
  i=$((i + 1))
done

if [ -n "$png" ]; then
  # The shipped inertia sweep with another grid: the file up to its sweep
  # section, the model by its absolute path.
  model=$(cd models && pwd)/hummingbird_stand.xml
  sed -n '/^sweep:/q;p' scenarios/mismatch_inertia.yaml |
    sed "s#model_file: .*#model_file: $model#" >"$work/inertia.yaml"
  cat >>"$work/inertia.yaml" <<YAML
sweep:
  grid:
    perturbation.inertia_scale: {logspace: [0.25, 4, 9], format: "[{}, {}, 1]"}
    law:
      - {name: norm-optimal, settings: {r: 1.0e-4}}
      - {name: gradient}
YAML
  "$hbird" sweep "$work/inertia.yaml" -q --out "$work/sweep" >/dev/null
  cp "$work/sweep/robustness.png" "$png"
  echo
  echo "The MuJoCo sweep behind the picture (\`$hbird sweep\` of the shipped"
  echo "inertia file with the grid \`perturbation.inertia_scale: {logspace: [0.25, 4,"
  echo "9]}\` x \`law: [norm-optimal r = 1e-4, gradient]\`):"
  grep -o '<p id="certified">[^<]*' "$work/sweep/report.html" | sed 's/<p id="certified">//; s/&lt;/</g'
fi
