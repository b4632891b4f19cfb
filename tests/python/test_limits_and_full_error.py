"""What a Python campaign hands a law and returns beyond the plain error:
the torque authority for a law that declares `uses_input_limits` (checked
against what `hbird validate` prints), and the whole-trial error
`full_error_2norm` (recomputed from the time series)."""
import os
import re
import subprocess

import numpy as np
import pytest

import hbird

SOURCE = os.environ["HBIRD_SOURCE_DIR"]
BINARY = os.environ["HBIRD_BINARY"]
AUTHORITY = os.path.join(SOURCE, "scenarios",
                         "authority_120_constrained.yaml")
PAPER_GILC = os.path.join(SOURCE, "scenarios", "paper_gilc.yaml")
SHORT = ["trials=2", "timing.trial_length_s=1"]


class LimitsSeen:
    """Records the limits its model carries; learns nothing."""

    def __init__(self, declares):
        if declares:
            self.uses_input_limits = True
        self.lower = self.upper = None

    def reset(self, model):
        self.lower, self.upper = model.input_lower, model.input_upper

    def update(self, u, e):
        return u


def test_a_python_law_that_declares_limits_gets_the_torque_authority():
    scenario = hbird.load_scenario(AUTHORITY, SHORT)
    declares, plain = LimitsSeen(True), LimitsSeen(False)
    hbird.run_campaign(scenario, law=declares, time_series=False)
    hbird.run_campaign(scenario, law=plain, time_series=False)
    assert np.all(np.isinf(plain.upper)) and np.all(plain.lower == -plain.upper)
    np.testing.assert_array_equal(declares.lower, -declares.upper)
    printed = subprocess.run([BINARY, "validate", AUTHORITY], text=True,
                             capture_output=True).stdout
    line = re.search(r"authority about the collective ([0-9.]+), ([0-9.]+), "
                     r"([0-9.]+) N m", printed)
    assert line, printed
    expected = np.array([float(v) for v in line.groups()])
    np.testing.assert_allclose(declares.upper, expected, rtol=5e-3)


def test_full_error_is_the_whole_trial_norm_and_the_plain_error_without_tracking():
    plain = hbird.run_campaign(hbird.load_scenario(PAPER_GILC, SHORT))
    np.testing.assert_array_equal(plain["full_error_2norm"],
                                  plain["error_2norm"])
    points = SHORT + ["tracking.roll.points=[{t_s: 0.4}, {t_s: 0.8}]"]
    weighted = hbird.run_campaign(hbird.load_scenario(PAPER_GILC, points))
    degrees = weighted["relative_degrees"]
    samples = weighted["time_series"][0]["reference_rad"].shape[0] - max(degrees)
    for k, trial in enumerate(weighted["time_series"]):
        reference, output = trial["reference_rad"], trial["output_rad"]
        for c in range(3):
            rows = slice(degrees[c], degrees[c] + samples)
            norm = np.linalg.norm(reference[rows, c] - output[rows, c])
            assert norm == pytest.approx(weighted["full_error_2norm"][k, c],
                                         rel=1e-12, abs=1e-15)
        # Roll counts two instants in the weighted norm, not the trial.
        assert weighted["full_error_2norm"][k, 0] > weighted["error_2norm"][k, 0]
