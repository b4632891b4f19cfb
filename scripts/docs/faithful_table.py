#!/usr/bin/env python3
"""Runs every paper-faithful scenario and prints, as Markdown, the paper's
error ratios e_k/e_1 beside hbird's and the residual, for both columns of
Tables 3 and 4 (the numbers of docs/explanation/faithful.md).

    python3 scripts/docs/faithful_table.py [--hbird build/hbird] [--out DIR]

The paper's values are typed from the paper (Foudeh, Luk & Whidborne 2020,
Tables 3 and 4), as in hbird/output/paper_tables.cc. Table 4's second
column, printed e_psi, is read as roll (docs/explanation/faithful.md says
why); the yaw reading is printed beside it.
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile

# scenario, table, trials, {channel: paper values}, the targets' tolerance
ROWS = [
    ("paper_table3_gilc", 3, [1, 3, 6, 16],
     {"pitch": [1.92, 1.38, 0.532, 0.309], "roll": [1.92, 1.38, 0.532, 0.303]},
     0.20),
    ("paper_table3_noilc", 3, [1, 3, 6, 16],
     {"pitch": [1.92, 1.24, 0.476, 0.121], "roll": [1.92, 1.24, 0.476, 0.119]},
     0.20),
    ("paper_table4_gilc", 4, [1, 3, 7, 10],
     {"pitch": [1.277, 0.920, 0.612, 0.574],
      "roll": [2.834, 1.281, 0.705, 0.534]}, 0.25),
    ("paper_table4_noilc", 4, [1, 3, 7, 10],
     {"pitch": [1.283, 0.926, 0.562, 0.434],
      "roll": [3.214, 1.212, 0.633, 0.446]}, 0.25),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser()
    parser.add_argument("--hbird", default=os.path.join(root, "build", "hbird"))
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="hbird_faithful_")
    print(f"Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC "
          f"on {platform.node()} by `python3 scripts/docs/faithful_table.py` "
          f"(each scenario: `build/hbird run scenarios/NAME.yaml`).\n")
    print("| scenario | column | trial | paper e_k/e_1 | hbird e_k/e_1 | "
          "residual | within target |")
    print("|---|---|---|---|---|---|---|")
    failures = 0
    trial_one = []
    for name, _table, trials, paper, tolerance in ROWS:
        scenario = os.path.join(root, "scenarios", name + ".yaml")
        run_dir = os.path.join(out, name)
        subprocess.run([args.hbird, "run", scenario, "-q", "--out", run_dir],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
        norms = {c: [t["error_2norm"][c] for t in summary["trials"]]
                 for c in ("roll", "pitch", "yaw")}
        trial_one.append((name, {c: norms[c][0] for c in norms}, paper))
        columns = [("pitch", "pitch"), ("roll", "second (as roll)"),
                   ("yaw", "second (as yaw)")] if _table == 4 else \
            [("pitch", "pitch"), ("roll", "roll")]
        for channel, label in columns:
            values = paper["roll" if channel == "yaw" else channel]
            for i, trial in enumerate(trials[1:], start=1):
                want = values[i] / values[0]
                got = norms[channel][trial - 1] / norms[channel][0]
                residual = got / want - 1.0
                ok = abs(residual) <= tolerance
                failures += 0 if ok or channel == "yaw" else 1
                print(f"| {name} | {label} | {trial} | {want:.3f} | {got:.3f} | "
                      f"{residual:+.0%} | {'yes' if ok else 'no'} |")
    print(f"\n{failures} of the pitch/roll cells outside the targets "
          "(Table 3: 20%, Table 4: 25%).\n")
    print("Trial 1, error 2-norm (rad): paper (pitch, second column) and "
          "hbird (pitch, roll, yaw)\n")
    print("| scenario | paper pitch | paper second | hbird pitch | hbird roll "
          "| hbird yaw |")
    print("|---|---|---|---|---|---|")
    for name, hbird, paper in trial_one:
        print(f"| {name} | {paper['pitch'][0]} | {paper['roll'][0]} | "
              f"{hbird['pitch']:.3f} | {hbird['roll']:.3f} | {hbird['yaw']:.4f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
