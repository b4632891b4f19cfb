#!/usr/bin/env bash
# Writes the generated reference pages (scenario keys, laws, command line)
# from a built hbird into OUT_DIR: scripts/docs/reference_pages.sh BUILD OUT.
# scripts/docs.sh compares them with docs/reference/ so the committed pages
# are what the current binary prints.
set -euo pipefail
build=${1:?usage: reference_pages.sh BUILD_DIR OUT_DIR}
out=${2:?usage: reference_pages.sh BUILD_DIR OUT_DIR}
hbird="$build/hbird"
mkdir -p "$out"
export COLUMNS=100  # help and schema text wrap to the terminal: fix its width

{
  echo "# Scenario keys"
  echo
  echo "Every key a scenario file accepts, generated from \`hbird schema --markdown\`"
  echo "(the schema tables in \`hbird/scenario/scenario_schema.h\`). A resolved"
  echo "\`scenario.yaml\` in a run directory shows every key with its value."
  echo
  "$hbird" schema --markdown
} >"$out/scenario-keys.md"

{
  echo "# Laws"
  echo
  echo "Every built-in learning law and its settings, generated from \`hbird laws\`."
  echo "A plugin's laws are listed the same way with \`hbird laws --plugin LIB\`."
  echo
  echo '```text'
  "$hbird" laws
  echo '```'
} >"$out/laws.md"

{
  echo "# Command line"
  echo
  echo "Generated from \`hbird --help\` and each command's \`--help\`."
  echo
  echo '```text'
  "$hbird" --help
  echo '```'
  # The subcommands in the order --help lists them (the lines after
  # "Subcommands:", first word each).
  "$hbird" --help | awk '/^Subcommands:/{on=1; next} on && NF {print $1}' |
    while read -r command; do
      echo
      echo "## hbird $command"
      echo
      echo '```text'
      "$hbird" "$command" --help
      echo '```'
    done
} >"$out/cli.md"
