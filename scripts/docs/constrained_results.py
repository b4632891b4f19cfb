#!/usr/bin/env python3
"""Clipped against constrained learning on scenarios/authority_120_constrained.yaml,
as the markdown table docs/constrained.md shows (issue 19, part 2).

Runs the scenario twice with `hbird run`, into fresh temporary directories:
as shipped (constrained-norm-optimal, limits = the rotors' authority about
hover) and with `--set law.name=norm-optimal` (today's law: it plans past
the limit and the rotors clip it). Prints per trial the yaw error 2-norm and
the clipped (saturated) samples from each run's summary.json.

  constrained_results.py [HBIRD]     HBIRD defaults to build/hbird
"""
import datetime
import json
import pathlib
import platform
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "authority_120_constrained.yaml"


def run(hbird, directory, extra=()):
    done = subprocess.run([hbird, "run", str(SCENARIO), "--set",
                           f"output.directory={directory}", *extra],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    summary = json.loads((pathlib.Path(directory) / "summary.json").read_text())
    return summary, done.returncode


def main():
    hbird = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build/hbird")
    stamp = datetime.datetime.now(datetime.timezone.utc)
    with tempfile.TemporaryDirectory() as scratch:
        clipped, clipped_rc = run(hbird, f"{scratch}/clipped",
                                  ["--set", "law.name=norm-optimal"])
        inside, inside_rc = run(hbird, f"{scratch}/constrained")
    print(f"Measured {stamp:%Y-%m-%d %H:%M} UTC on {platform.machine()} by "
          "`python3 scripts/docs/constrained_results.py` "
          f"(exit codes: clipped {clipped_rc}, constrained {inside_rc}).\n")
    print("| trial | yaw error 2-norm, clipped norm-optimal (rad) | clipped "
          "samples | yaw error 2-norm, constrained (rad) | clipped samples |")
    print("|---|---|---|---|---|")
    for a, b in zip(clipped["trials"], inside["trials"]):
        print(f"| {a['trial']} | {a['error_2norm']['yaw']:.4g} | "
              f"{a['saturated_samples']} | {b['error_2norm']['yaw']:.4g} | "
              f"{b['saturated_samples']} |")


if __name__ == "__main__":
    main()
