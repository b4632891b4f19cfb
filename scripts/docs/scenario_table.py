#!/usr/bin/env python3
"""The table of shipped scenarios, made from the files themselves.

Each scenario's `name:` and `description:` (and whether it is a sweep or a
fit file, which decides the command that runs it) become one row. The table
lives between two marker lines in README.md and in the docs; `--check` fails
when a file's copy differs from what the scenarios say, so the table cannot
go stale (scripts/docs.sh runs the check, CI runs scripts/docs.sh).

  scenario_table.py                 print the table
  scenario_table.py --write FILE..  replace the table between the markers
  scenario_table.py --check FILE..  exit 1 if a file's table is out of date
"""
import pathlib
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
BEGIN = "<!-- BEGIN scenario-table"
END = "<!-- END scenario-table -->"


def command_for(document, file_name):
    if "sweep" in document:
        return f"`build/hbird sweep scenarios/{file_name}`"
    if "fit" in document:
        return f"`build/hbird fit scenarios/{file_name}`"
    return f"`build/hbird run scenarios/{file_name}`"


def table():
    rows = ["| scenario | run it with | what it flies |", "|---|---|---|"]
    for path in sorted((ROOT / "scenarios").glob("*.yaml")):
        document = yaml.safe_load(path.read_text(encoding="utf-8"))
        description = " ".join(str(document.get("description", "")).split())
        if not description:
            sys.exit(f"{path}: description: expected a one-line description")
        description = description.replace("|", "\\|")
        rows.append(f"| `{document.get('name', path.stem)}` | "
                    f"{command_for(document, path.name)} | {description} |")
    return "\n".join(rows) + "\n"


def with_table(text, file_name):
    begin = text.find(BEGIN)
    end = text.find(END)
    if begin < 0 or end < begin:
        sys.exit(f"{file_name}: expected the markers '{BEGIN} ...' and '{END}'")
    begin_line_end = text.index("\n", begin) + 1
    return text[:begin_line_end] + table() + text[end:]


def main(argv):
    if len(argv) < 2:
        sys.stdout.write(table())
        return 0
    mode, files = argv[1], argv[2:]
    if mode not in ("--write", "--check") or not files:
        sys.exit(__doc__)
    stale = []
    for name in files:
        path = pathlib.Path(name)
        text = path.read_text(encoding="utf-8")
        updated = with_table(text, name)
        if mode == "--write" and updated != text:
            path.write_text(updated, encoding="utf-8")
        elif mode == "--check" and updated != text:
            stale.append(name)
    if stale:
        print("scenario table out of date in " + ", ".join(stale) +
              "; run scripts/docs/scenario_table.py --write " + " ".join(stale),
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
