#!/usr/bin/env python3
"""Clipped against constrained learning on scenarios/authority_120_constrained.yaml,
as the markdown table docs/constrained.md shows (issue 19, part 2).

Runs the scenario twice with `hbird run`, into fresh temporary directories:
as shipped (constrained-norm-optimal, limits = the rotors' authority about
hover) and with `--set law.name=norm-optimal` (today's law: it plans past
the limit and the rotors clip it), and once more with a rate limit of
RATE_NM_PER_S on the learnt torque (`--set law.settings.rate_limit_nm_per_s`).
Prints per trial the yaw error 2-norm and the clipped (saturated) samples
from each run's summary.json, and the largest change of the learnt yaw torque
per second (from trial_NNN.csv's u_req_yaw_nm, one row per ILC sample, the
torque before the trial being 0) of the two constrained runs.

  constrained_results.py [HBIRD]     HBIRD defaults to build/hbird
"""
import csv
import datetime
import json
import pathlib
import platform
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "authority_120_constrained.yaml"
RATE_NM_PER_S = 1.0


def run(hbird, directory, extra=()):
    done = subprocess.run([hbird, "run", str(SCENARIO), "--set",
                           f"output.directory={directory}", *extra],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    summary = json.loads((pathlib.Path(directory) / "summary.json").read_text())
    rates = []
    for trial in summary["trials"]:
        path = pathlib.Path(directory) / f"trial_{trial['trial']:03d}.csv"
        with path.open() as rows:
            table = list(csv.DictReader(rows))
        torque = [0.0] + [float(row["u_req_yaw_nm"]) for row in table]
        period = float(table[1]["t_s"]) - float(table[0]["t_s"])
        rates.append(max(abs(b - a) for a, b in zip(torque, torque[1:])) /
                     period)
    return summary, done.returncode, rates


def main():
    hbird = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build/hbird")
    stamp = datetime.datetime.now(datetime.timezone.utc)
    with tempfile.TemporaryDirectory() as scratch:
        clipped, clipped_rc, _ = run(hbird, f"{scratch}/clipped",
                                     ["--set", "law.name=norm-optimal"])
        inside, inside_rc, inside_rates = run(hbird, f"{scratch}/constrained")
        rated, rated_rc, rated_rates = run(
            hbird, f"{scratch}/rate",
            ["--set", f"law.settings.rate_limit_nm_per_s={RATE_NM_PER_S}"])
    print(f"Measured {stamp:%Y-%m-%d %H:%M} UTC on {platform.machine()} by "
          "`python3 scripts/docs/constrained_results.py` "
          f"(exit codes: clipped {clipped_rc}, constrained {inside_rc}, "
          f"with the rate limit {rated_rc}).\n")
    print("| trial | yaw error 2-norm, clipped norm-optimal (rad) | clipped "
          "samples | yaw error 2-norm, constrained (rad) | clipped samples | "
          "largest yaw torque rate (N m/s) | yaw error 2-norm, constrained, "
          f"rate <= {RATE_NM_PER_S:g} N m/s (rad) | clipped samples | "
          "largest yaw torque rate (N m/s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for a, b, b_rate, c, c_rate in zip(clipped["trials"], inside["trials"],
                                       inside_rates, rated["trials"],
                                       rated_rates):
        print(f"| {a['trial']} | {a['error_2norm']['yaw']:.4g} | "
              f"{a['saturated_samples']} | {b['error_2norm']['yaw']:.4g} | "
              f"{b['saturated_samples']} | {b_rate:.4g} | "
              f"{c['error_2norm']['yaw']:.4g} | {c['saturated_samples']} | "
              f"{c_rate:.4g} |")


if __name__ == "__main__":
    main()
