"""A walkthrough of the Python module, cell by cell (a notebook as a script):
fly a paper scenario, plot its convergence and one trial, then a small
model-mismatch sweep done in Python. CI runs it (ctest: python_walkthrough).

    /usr/bin/python3 examples/python/walkthrough.py [--out DIR] [--trials K]

with the module installed (`pip install .`, see docs/how-to/plugin-law.md)
or found through PYTHONPATH=build/python.
"""
# %% Setup
import argparse
import os
import pathlib

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt
import numpy as np

import hbird

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="walkthrough", help="directory for the PNGs")
parser.add_argument("--trials", type=int, default=16, help="trials per campaign")
arguments = parser.parse_args()
out = pathlib.Path(arguments.out)
out.mkdir(parents=True, exist_ok=True)
source = pathlib.Path(os.environ.get("HBIRD_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
scenario_file = str(source / "scenarios" / "paper_gilc.yaml")
channels = ("roll", "pitch", "yaw")

# %% 1. Fly a paper scenario: gradient ILC with the optimal gain (eq. 35)
scenario = hbird.load_scenario(scenario_file, overrides=[f"trials={arguments.trials}"])
result = hbird.run_campaign(scenario)
errors = np.asarray(result["error_2norm"])  # trials x 3, rad
print(f"{scenario.name}: pitch error 2-norm {errors[0, 1]:.3g} -> {errors[-1, 1]:.3g} rad "
      f"in {len(errors)} trials")
if not errors[-1, 1] < errors[0, 1]:
    raise SystemExit("walkthrough: the campaign did not learn (pitch error did not fall)")

# %% 2. Its convergence: error 2-norm per trial, log scale
trials = np.arange(1, len(errors) + 1)
figure, axes = plt.subplots(figsize=(6, 4))
for c, name in enumerate(channels[:2]):  # yaw's reference is zero
    axes.semilogy(trials, errors[:, c], marker="o", label=name)
axes.set_xlabel("trial")
axes.set_ylabel("error 2-norm (rad)")
axes.set_title(f"{scenario.name}: convergence")
axes.legend()
figure.tight_layout()
figure.savefig(out / "convergence.png")

# %% 3. One trial: pitch reference against the response, first and last trial
first, last = result["time_series"][0], result["time_series"][-1]
figure, axes = plt.subplots(figsize=(6, 4))
time_s = np.asarray(first["time_s"])
axes.plot(time_s, np.asarray(first["output_rad"])[:, 1], label="trial 1")
axes.plot(time_s, np.asarray(last["output_rad"])[:, 1], label=f"trial {last['trial']}")
axes.plot(time_s, np.asarray(first["reference_rad"])[:, 1], "k--", lw=1, label="reference")
axes.set_xlabel("t (s)")
axes.set_ylabel("pitch (rad)")
axes.legend()
figure.tight_layout()
figure.savefig(out / "tracking_pitch.png")

# %% 4. A small mismatch sweep: the true plant's inertia scaled, the model nominal
scales = [0.5, 1.0, 2.0]
final_ratio = []
for scale in scales:
    perturbed = hbird.load_scenario(
        scenario_file,
        overrides=[f"trials={arguments.trials}", f"perturbation.inertia_scale={scale}"])
    e = np.asarray(hbird.run_campaign(perturbed, time_series=False)["error_2norm"])
    final_ratio.append(e[-1, 1] / e[0, 1])
    print(f"inertia x{scale}: pitch e_K/e_1 = {final_ratio[-1]:.3g}")
figure, axes = plt.subplots(figsize=(6, 4))
axes.semilogy(scales, final_ratio, marker="s")
axes.set_xscale("log", base=2)
axes.set_xlabel("true inertia / model inertia")
axes.set_ylabel(f"pitch e_{arguments.trials} / e_1")
figure.tight_layout()
figure.savefig(out / "mismatch_inertia.png")
print(f"walkthrough: plots in {out}")
