#!/usr/bin/env python3
"""Measured convergence of the shipped point-to-point scenarios, as the
markdown docs/point-to-point.md shows (issue 19).

Runs `hbird run` on scenarios/inspection_points.yaml and
scenarios/inspection_windows.yaml, and on inspection_points.yaml with the
tracking section removed (`--set tracking={}`: full-trajectory learning of
the same reference), each into a fresh temporary directory, and prints per
trial the weighted (tracked) error 2-norm, the full-trajectory 2-norm and
the input energy ||u||^2, read back from each run's summary.json.

  tracking_results.py [HBIRD]     HBIRD defaults to build/hbird
"""
import datetime
import json
import pathlib
import platform
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHANNELS = ("roll", "pitch", "yaw")


def run(hbird, scenario, directory, extra=()):
    subprocess.run([hbird, "run", str(ROOT / "scenarios" / scenario),
                    "--set", f"output.directory={directory}", *extra],
                   check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return json.loads((pathlib.Path(directory) / "summary.json").read_text())


def norms(values):
    return " / ".join(f"{values[c]:.3g}" for c in CHANNELS)


def table(summary, title):
    print(f"\n**{title}** (roll / pitch / yaw, rad; ||u||^2 in (N m)^2)\n")
    print("| trial | tracked error 2-norm | full-trajectory 2-norm | "
          "input energy of the trial |")
    print("|---|---|---|---|")
    for trial in summary["trials"]:
        full = trial.get("full_error_2norm", trial["error_2norm"])
        print(f"| {trial['trial']} | {norms(trial['error_2norm'])} | "
              f"{norms(full)} | {trial['input_2norm'] ** 2:.3g} |")


def main():
    hbird = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build/hbird")
    stamp = datetime.datetime.now(datetime.timezone.utc)
    print(f"Measured {stamp:%Y-%m-%d %H:%M} UTC on {platform.machine()} by "
          f"`python3 scripts/docs/tracking_results.py` "
          f"(hbird: `{pathlib.Path(hbird).name}`).")
    with tempfile.TemporaryDirectory() as scratch:
        points = run(hbird, "inspection_points.yaml", f"{scratch}/points")
        windows = run(hbird, "inspection_windows.yaml", f"{scratch}/windows")
        full = run(hbird, "inspection_points.yaml", f"{scratch}/full",
                   ["--set", "tracking={}"])
    table(points, "inspection_points.yaml")
    table(windows, "inspection_windows.yaml")
    last_points = points["trials"][-1]
    last_full = full["trials"][-1]
    print("\n**The same reference learnt over the whole trajectory** "
          "(inspection_points.yaml with `--set tracking={}`), last trial: "
          f"error 2-norm {norms(last_full['error_2norm'])} rad, input energy "
          f"{last_full['input_2norm'] ** 2:.3g} (N m)^2, against "
          f"{last_points['input_2norm'] ** 2:.3g} (N m)^2 for the four "
          f"instants ({last_points['input_2norm'] ** 2 / last_full['input_2norm'] ** 2:.3g}x).")


if __name__ == "__main__":
    main()
