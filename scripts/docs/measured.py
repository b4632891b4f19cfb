#!/usr/bin/env python3
"""Measured results in the docs, made by running hbird, never typed.

A page holds each result between two marker lines:

    <!-- BEGIN measured NAME -->
    ...what the generator NAME wrote, first a stamp line...
    <!-- END measured NAME -->

and this script rewrites the block from a real run; the stamp says when,
on which machine and with which command. Running the generators takes
minutes (they fly campaigns), so CI does not re-run them: `--check` only
verifies that every block is known here and carries its stamp, so no
block can be typed by hand without saying so.

  measured.py --list                    the generators and their commands
  measured.py --write NAME.. [--all]    re-run and rewrite the blocks
  measured.py --check FILE..            exit 1 on an unknown or unstamped block
"""
import csv
import datetime
import json
import os
import pathlib
import platform
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
HBIRD = ROOT / "build" / "hbird"
BLOCK = re.compile(
    r"<!-- BEGIN measured (?P<name>[a-z0-9-]+) -->\n(?P<body>.*?)"
    r"<!-- END measured (?P=name) -->", re.S)
STAMP = re.compile(r"^\*Measured \d{4}-\d{2}-\d{2} on .+ with `.+`\.\*$")


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo", encoding="utf-8"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {cpu}"


def run(command, cwd=ROOT):
    print("measured: " + " ".join(shlex.quote(c) for c in command),
          file=sys.stderr)
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True)
    if done.returncode not in (0, 3):  # 3: a trial diverged, still a result
        sys.exit(f"measured: {command[0]} exited {done.returncode}:\n"
                 f"{done.stderr}")
    return done.stdout


def stamp(command):
    today = datetime.date.today().isoformat()
    return f"*Measured {today} on {machine()} with `{command}`.*\n\n"


def paper_tables():
    """Tables 3 and 4: `hbird paper` prints them as Markdown."""
    with tempfile.TemporaryDirectory() as out:
        text = run([str(HBIRD), "paper", "--out", out, "-q"])
    return stamp("build/hbird paper") + text.strip() + "\n"


def sensitivity_grid():
    """NO-ILC's final ratio over loop bandwidth and r, from sweep.csv."""
    with tempfile.TemporaryDirectory() as out:
        run([str(HBIRD), "sweep", "scenarios/sensitivity_bandwidth_qr.yaml",
             "-j", "2", "-q", "--out", out])
        rows = list(csv.DictReader(open(pathlib.Path(out) / "sweep.csv",
                                        encoding="utf-8")))
    keys = [k for k in rows[0] if k not in ("case",)][:2]
    # The sweep's two keys, in file order: the loop (labelled) and r.
    loop_key, r_key = keys
    loops = list(dict.fromkeys(row[loop_key] for row in rows))
    rs = list(dict.fromkeys(row[r_key] for row in rows))
    cell = {(row[r_key], row[loop_key]): row["final_ratio"] for row in rows}
    lines = ["| r \\\\ loop | " + " | ".join(loops) + " |",
             "|---" * (len(loops) + 1) + "|"]
    for r in rs:
        values = []
        for loop in loops:
            text = cell.get((r, loop), "")
            values.append(f"{100 * float(text):.2g}%" if text else "")
        lines.append(f"| {r} | " + " | ".join(values) + " |")
    return (stamp("build/hbird sweep scenarios/sensitivity_bandwidth_qr.yaml "
                  "-j 2") + "\n".join(lines) + "\n")

def campaign(scenario, overrides):
    """summary.json of `hbird run` with these --set overrides."""
    with tempfile.TemporaryDirectory() as out:
        command = [str(HBIRD), "run", scenario, "-q", "--no-plots", "--out",
                   out]
        for override in overrides:
            command += ["--set", override]
        run(command)
        return json.load(open(pathlib.Path(out) / "summary.json",
                              encoding="utf-8"))


def paper_loops():
    """Table 3's setting on each loop and controller model: pitch norms."""
    cases = [
        ("gradient-optimal, PD loop, analytic (`paper_gilc`)",
         "scenarios/paper_gilc.yaml", ["controller_model.source=analytic"]),
        ("gradient-optimal, PD loop, linearised MJCF",
         "scenarios/paper_gilc.yaml", ["controller_model.source=linearised"]),
        ("gradient-optimal, open loop, analytic", "scenarios/paper_gilc.yaml",
         ["feedback.enabled=false", "controller_model.source=analytic"]),
        ("gradient-optimal, open loop, linearised MJCF",
         "scenarios/paper_gilc.yaml",
         ["feedback.enabled=false", "controller_model.source=linearised"]),
        ("norm-optimal, PD loop, analytic (`paper_noilc`)",
         "scenarios/paper_noilc.yaml", ["controller_model.source=analytic"]),
        ("norm-optimal, PD loop, linearised MJCF",
         "scenarios/paper_noilc.yaml", ["controller_model.source=linearised"]),
        ("norm-optimal, open loop, r = 1e-4", "scenarios/paper_noilc.yaml",
         ["feedback.enabled=false", "controller_model.source=analytic"]),
        ("norm-optimal, open loop, r = 300 (`open_loop_noilc`)",
         "scenarios/open_loop_noilc.yaml", []),
    ]
    lines = ["| law, loop, controller model | trial 1 | 3 | 6 | 16 | 16 / 1 | "
             "every trial lower? |", "|---|---|---|---|---|---|---|",
             # The paper's own values (Table 3, pitch), typed from the paper
             # as in hbird/output/paper_tables.cc.
             "| paper, G-ILC (Table 3) | 1.92 | 1.38 | 0.532 | 0.309 | 16% | "
             "yes |",
             "| paper, NO-ILC (Table 3) | 1.92 | 1.24 | 0.476 | 0.121 | 6.3% | "
             "yes |"]
    for label, scenario, overrides in cases:
        summary = campaign(scenario, overrides)
        pitch = [t["error_2norm"]["pitch"] for t in summary["trials"]]
        if len(pitch) < 16:
            lines.append(f"| {label} | stopped after trial {len(pitch)}: "
                         f"{summary['stopped']['message']} |||||| |")
            continue
        rises = [k + 1 for k in range(1, len(pitch))
                 if pitch[k] >= pitch[k - 1]]
        lower = "yes" if not rises else f"no (trial {rises[0]} is not)"
        cells = " | ".join(f"{pitch[k - 1]:.3g}" for k in (1, 3, 6, 16))
        lines.append(f"| {label} | {cells} | {100 * pitch[15] / pitch[0]:.2g}%"
                     f" | {lower} |")
    return (stamp("build/hbird run SCENARIO -q --no-plots --set KEY=VALUE "
                  "(each row's keys: scripts/docs/measured.py)") +
            "\n".join(lines) + "\n")


GENERATORS = {
    "paper-loops": paper_loops,
    "paper-tables": paper_tables,
    "sensitivity-grid": sensitivity_grid,
}


def blocks(path):
    return list(BLOCK.finditer(path.read_text(encoding="utf-8")))


def pages():
    return sorted((ROOT / "docs").rglob("*.md")) + [ROOT / "README.md"]


def write(names):
    made = {}
    for path in pages():
        text = path.read_text(encoding="utf-8")
        changed = False
        for match in reversed(blocks(path)):
            name = match["name"]
            if name not in names:
                continue
            if name not in made:
                made[name] = GENERATORS[name]()
            start, end = match.span("body")
            text = text[:start] + made[name] + text[end:]
            changed = True
        if changed:
            path.write_text(text, encoding="utf-8")
            print(f"measured: rewrote {path.relative_to(ROOT)}",
                  file=sys.stderr)
    missing = set(names) - set(made)
    if missing:
        sys.exit("measured: no block for " + ", ".join(sorted(missing)))


def check(files):
    bad = 0
    for path in files:
        for match in blocks(path):
            name, body = match["name"], match["body"]
            first = body.splitlines()[0] if body.strip() else ""
            if name not in GENERATORS:
                print(f"{path}: measured block '{name}': no such generator in "
                      "scripts/docs/measured.py", file=sys.stderr)
                bad = 1
            elif not STAMP.match(first):
                print(f"{path}: measured block '{name}': its first line must "
                      "be the stamp (re-run scripts/docs/measured.py --write "
                      f"{name})", file=sys.stderr)
                bad = 1
    return bad


def main(argv):
    if argv[:1] == ["--list"]:
        for name, generator in GENERATORS.items():
            print(f"{name}: {generator.__doc__}")
        return 0
    if argv[:1] == ["--write"]:
        names = list(GENERATORS) if argv[1:] == ["--all"] else argv[1:]
        unknown = [n for n in names if n not in GENERATORS]
        if unknown or not names:
            sys.exit("measured: --write NAME.. or --all; known: " +
                     ", ".join(GENERATORS))
        write(names)
        return 0
    if argv[:1] == ["--check"]:
        files = [pathlib.Path(f) for f in argv[1:]] or pages()
        return check(files)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
