"""The hbird Python module against independent computations: the adjoint
identity and the dense matrix for the lifted model, Python laws against the
same laws built in, metrics recomputed from the time series, and errors with
the command line's messages."""
import os
import subprocess
import sys

import numpy as np
import pytest

import hbird

SOURCE = os.environ["HBIRD_SOURCE_DIR"]
BINARY = os.environ["HBIRD_BINARY"]
PAPER_GILC = os.path.join(SOURCE, "scenarios", "paper_gilc.yaml")
SHORT = ["trials=4", "timing.trial_length_s=2"]


class PythonGradientLaw:
    """u += beta G^T e, the built-in `gradient` law with a fixed beta."""

    def __init__(self, beta):
        self.beta = beta

    def reset(self, model):
        self.model = model

    def update(self, u, e):
        return u + self.beta * self.model.adjoint(e)

    def last_gain(self):
        return self.beta


class PythonNormOptimalLaw:
    """u += (R + G^T Q G)^-1 G^T Q e with a numpy Cholesky factor cached in
    reset (q, r per channel, as the built-in norm-optimal law)."""

    def __init__(self, q, r):
        self.q, self.r = q, r

    def reset(self, model):
        g = model.dense()
        n = model.num_samples
        self.g = g
        self.q_lifted = np.tile(self.q, n)
        h = g.T @ (self.q_lifted[:, None] * g)
        h[np.diag_indices_from(h)] += np.tile(self.r, n)
        lower = np.linalg.cholesky(h)
        self.lower_inverse = np.linalg.inv(lower)  # once: O(n^3)

    def update(self, u, e):
        rhs = self.g.T @ (self.q_lifted * e)
        return u + self.lower_inverse.T @ (self.lower_inverse @ rhs)


def test_overrides_apply_and_bad_keys_match_the_command_line(tmp_path):
    scenario = hbird.load_scenario(PAPER_GILC, SHORT)
    assert scenario.trials == 4
    assert scenario.num_samples == 200
    bad = ["timing.trial_lenght_s=2"]
    with pytest.raises(hbird.InputError) as raised:
        hbird.load_scenario(PAPER_GILC, bad)
    cli = subprocess.run([BINARY, "validate", PAPER_GILC, "--set", bad[0]],
                         capture_output=True, text=True)
    assert cli.returncode == 1
    assert cli.stderr == "hbird: error: " + str(raised.value) + "\n"


def test_lifted_model_adjoint_and_dense_agree_with_apply():
    scenario = hbird.load_scenario(PAPER_GILC, ["timing.trial_length_s=0.5"])
    g = hbird.controller_model(scenario)
    assert (g.num_samples, g.num_inputs, g.num_outputs) == (50, 3, 3)
    rng = np.random.default_rng(0)
    u = rng.normal(size=g.input_size)
    e = rng.normal(size=g.output_size)
    gu, gte = g.apply(u), g.adjoint(e)
    # <G u, e> = <u, G^T e>
    assert abs(gu @ e - u @ gte) < 1e-12 * np.linalg.norm(gu) * np.linalg.norm(e)
    dense = g.dense()
    assert dense.shape == (150, 150)
    assert np.allclose(dense @ u, gu, rtol=0, atol=1e-14 * np.abs(gu).max())
    with pytest.raises(hbird.Error, match="above max_bytes"):
        g.dense(max_bytes=1000)
    with pytest.raises(ValueError, match=r"expected shape \(150,\) or \(50, 3\)"):
        g.apply(u[:10])


def test_lifted_model_takes_arrays_by_sample_as_the_flat_ones():
    scenario = hbird.load_scenario(PAPER_GILC, ["timing.trial_length_s=0.5"])
    g = hbird.controller_model(scenario)
    rng = np.random.default_rng(1)
    u = rng.normal(size=(50, 3))  # row n: roll, pitch, yaw torque at sample n
    e = rng.normal(size=(50, 3))
    gu = g.apply(u)
    assert gu.shape == (50, 3)
    np.testing.assert_array_equal(gu.ravel(), g.apply(u.ravel()))
    np.testing.assert_array_equal(g.adjoint(e).ravel(), g.adjoint(e.ravel()))
    # element n*m + i of the flat vector is channel i at sample n
    np.testing.assert_allclose(gu, (g.dense() @ u.ravel()).reshape(50, 3),
                               rtol=0, atol=1e-14 * np.abs(gu).max())


class BySampleGradientLaw(PythonGradientLaw):
    """The same law, written on (N, 3) arrays: one row per sample."""
    by_sample = True

    def update(self, u, e):
        assert u.shape == (self.model.num_samples, 3), u.shape
        assert e.shape == (self.model.num_samples, 3), e.shape
        return u + self.beta * self.model.adjoint(e)


def test_a_law_by_sample_flies_as_the_flat_one():
    scenario = hbird.load_scenario(PAPER_GILC, SHORT)
    flat = hbird.run_campaign(scenario, law=PythonGradientLaw(0.04))
    by_sample = hbird.run_campaign(scenario, law=BySampleGradientLaw(0.04))
    np.testing.assert_array_equal(by_sample["error_2norm"],
                                  flat["error_2norm"])


def test_python_gradient_law_equals_the_built_in_one():
    beta = 0.04  # below 2 / sigma_max(G)^2 = 0.083 on this loop (eq. 10)
    built_in = hbird.run_campaign(hbird.load_scenario(
        PAPER_GILC, SHORT + ["law={name: gradient, settings: {beta: %r}}"
                             % beta]))
    python = hbird.run_campaign(hbird.load_scenario(PAPER_GILC, SHORT),
                                law=PythonGradientLaw(beta))
    assert python["law"] == "python:PythonGradientLaw"
    assert python["error_2norm"].shape == (4, 3)
    np.testing.assert_allclose(python["error_2norm"], built_in["error_2norm"],
                               rtol=1e-9, atol=1e-15)
    assert python["law_gain"][0] == beta
    # and it learns: the error falls trial by trial
    pitch = python["error_2norm"][:, 1]
    assert np.all(np.diff(pitch) < 0)


def test_python_norm_optimal_law_equals_the_built_in_one():
    short = ["trials=3", "timing.trial_length_s=1"]
    scenario = hbird.load_scenario(os.path.join(SOURCE, "scenarios",
                                                "paper_noilc.yaml"), short)
    q = np.asarray(scenario.law_settings["q"] * 3)[:3]
    r = np.asarray(scenario.law_settings["r"] * 3)[:3]
    built_in = hbird.run_campaign(scenario)
    python = hbird.run_campaign(scenario, law=PythonNormOptimalLaw(q, r))
    np.testing.assert_allclose(python["error_2norm"], built_in["error_2norm"],
                               rtol=1e-6)


def test_metrics_match_the_time_series():
    result = hbird.run_campaign(hbird.load_scenario(PAPER_GILC, SHORT))
    degrees = result["relative_degrees"]
    for k, trial in enumerate(result["time_series"]):
        assert trial["trial"] == k + 1
        reference, output = trial["reference_rad"], trial["output_rad"]
        for c in range(3):
            rows = slice(degrees[c], degrees[c] + 200)
            norm = np.linalg.norm(reference[rows, c] - output[rows, c])
            assert norm == pytest.approx(result["error_2norm"][k, c],
                                         rel=1e-12, abs=1e-15)


def test_a_wrong_result_from_a_python_law_is_an_hbird_error():
    class WrongSize:
        def reset(self, model):
            pass

        def update(self, u, e):
            return u[:-1]

    scenario = hbird.load_scenario(PAPER_GILC, SHORT)
    with pytest.raises(hbird.Error,
                       match=r"^python law 'WrongSize': update after trial 1 "
                             r"returned 599 numbers, expected 600 \(N m\)$"):
        hbird.run_campaign(scenario, law=WrongSize())


class Raising:
    """A law whose callback `method` raises LookupError on `trial` (the
    update after that trial; last_gain is asked after each update)."""

    def __init__(self, method, trial=2):
        self.method, self.trial, self.updates = method, trial, 0

    def _maybe_raise(self, method):
        if method == self.method:
            raise LookupError(f"deliberate in {method}")

    def reset(self, model):
        self.model = model
        if self.trial == 0:
            self._maybe_raise("reset")

    def update(self, u, e):
        self.updates += 1
        if self.updates == self.trial:
            self._maybe_raise("update")
        return u + 0.05 * self.model.adjoint(e)

    def last_gain(self):
        if self.updates == self.trial:
            self._maybe_raise("last_gain")
        return 0.05


@pytest.mark.parametrize("method,trial", [("reset", 0), ("update", 2),
                                          ("last_gain", 2)])
def test_an_exception_in_any_python_callback_keeps_its_type_and_the_trials(
        method, trial):
    scenario = hbird.load_scenario(PAPER_GILC, SHORT)
    with pytest.raises(LookupError) as caught:
        hbird.run_campaign(scenario, law=Raising(method, trial))
    error = caught.value
    # The law's own exception object, not a copy whose message pastes it.
    assert str(error) == f"deliberate in {method}"
    assert type(error) is LookupError
    # Its traceback still reaches the law's own frame.
    frames = []
    tb = error.__traceback__
    while tb is not None:
        frames.append(tb.tb_frame.f_code.co_name)
        tb = tb.tb_next
    assert "_maybe_raise" in frames
    # The trials flown before it: none if reset failed; trials 1 and 2 when
    # the update after trial 2 (or its last_gain) failed, equal to a clean
    # two-trial run of the same law.
    partial = error.result
    assert partial["complete"] is False
    flown = 0 if method == "reset" else 2
    assert partial["error_2norm"].shape == (flown, 3)
    assert len(partial["time_series"]) == flown
    if flown:
        clean = hbird.run_campaign(
            hbird.load_scenario(PAPER_GILC, ["trials=2", SHORT[1]]),
            law=Raising("nothing"))
        assert clean["complete"] is True
        np.testing.assert_array_equal(partial["error_2norm"],
                                      clean["error_2norm"])


def test_a_python_law_without_update_is_refused_before_trial_1():
    class NoUpdate:
        resets = 0

        def reset(self, model):
            NoUpdate.resets += 1

    scenario = hbird.load_scenario(PAPER_GILC, SHORT)
    with pytest.raises(TypeError, match=r"python law 'NoUpdate' has no update "
                                        r"method"):
        hbird.run_campaign(scenario, law=NoUpdate())
    assert NoUpdate.resets == 0  # refused before anything was flown

    class NotCallable:
        update = 3

        def reset(self, model):
            pass

    with pytest.raises(TypeError, match=r"'NotCallable' has no update"):
        hbird.run_campaign(scenario, law=NotCallable())


def test_a_failing_hbird_law_carries_the_trials_flown():
    class Diverging:
        def reset(self, model):
            pass

        def update(self, u, e):
            u = u.copy()
            u[0] = float("nan")
            return u

    scenario = hbird.load_scenario(PAPER_GILC, SHORT)
    with pytest.raises(hbird.Error, match="non-finite value") as caught:
        hbird.run_campaign(scenario, law=Diverging())
    assert caught.value.result["error_2norm"].shape == (1, 3)


def test_laws_lists_every_built_in_law_every_time():
    # It raised MemoryError: the registry died before its list was read.
    for _ in range(3):
        laws = hbird.laws()
        names = [law["name"] for law in laws]
        assert {"gradient", "gradient-optimal", "norm-optimal"} <= set(names)
        gradient = next(law for law in laws if law["name"] == "gradient")
        assert any(s["key"] == "beta_relative" for s in gradient["settings"])


# Ctrl-C: a child process runs a long campaign and reports each trial by
# a line on stdout; SIGINT after the second trial must stop it within one
# trial, as KeyboardInterrupt carrying the trials flown.
INTERRUPTED_CHILD = r"""
import sys, hbird
scenario = hbird.load_scenario(sys.argv[1], ["trials=300",
                                             "timing.trial_length_s=2"])

class Reporting:
    def __init__(self, built_in):
        self.built_in, self.k = built_in, 0
    def reset(self, model):
        self.model = model
    def update(self, u, e):
        self.k += 1
        print("trial", self.k, flush=True)
        return u + 0.05 * self.model.adjoint(e)

try:
    hbird.run_campaign(scenario, law=Reporting(False),
                       time_series=False)
    print("finished", flush=True)
except KeyboardInterrupt as stop:
    print("interrupted", stop.result["error_2norm"].shape[0],
          stop.result["complete"], max(stop.result["elapsed_s"]),
          flush=True)
"""

BUILT_IN_CHILD = r"""
import sys, time, hbird
scenario = hbird.load_scenario(sys.argv[1], ["trials=300",
                                             "timing.trial_length_s=2"])
print("trial 0", flush=True)
try:
    hbird.run_campaign(scenario, time_series=False)
    print("finished", flush=True)
except KeyboardInterrupt as stop:
    print("interrupted", stop.result["error_2norm"].shape[0],
          stop.result["complete"], max(stop.result["elapsed_s"]),
          flush=True)
"""


@pytest.mark.parametrize("child", [INTERRUPTED_CHILD, BUILT_IN_CHILD],
                         ids=["python_law", "built_in_law"])
def test_ctrl_c_stops_a_campaign_within_a_trial_with_the_trials_flown(child):
    import signal
    import time
    process = subprocess.Popen([sys.executable, "-c", child, PAPER_GILC],
                               stdout=subprocess.PIPE, text=True,
                               env=os.environ)
    try:
        first = process.stdout.readline()
        assert first.startswith("trial"), first
        if child is BUILT_IN_CHILD:
            time.sleep(1.0)  # inside the campaign, a few trials in
        else:
            process.stdout.readline()  # the update after trial 2
        process.send_signal(signal.SIGINT)
        sent = time.monotonic()
        rest = process.stdout.read()
        process.wait(timeout=60)
        stopped_after_s = time.monotonic() - sent
    finally:
        process.kill()
    last = rest.strip().splitlines()[-1]
    assert last.startswith("interrupted"), rest
    _, flown, complete, longest_trial_s = last.split()
    flown, longest_trial_s = int(flown), float(longest_trial_s)
    assert complete == "False"
    if child is BUILT_IN_CHILD:
        assert 1 <= flown < 300
    else:
        # Sent during the update after trial 2: trial 3 at most is flown.
        assert flown in (2, 3), flown
    # Stopped within the trial running when the signal came (plus the
    # child's exit); unseen, the campaign runs on for minutes.
    assert stopped_after_s < 2 * longest_trial_s + 2.0, (stopped_after_s,
                                                         longest_trial_s)


def test_a_meaningless_gain_is_refused_naming_its_key_before_trial_1():
    # Was "RelativeDegrees: output channel 0 does not respond to any input
    # within 8 samples" from controller_model and run_campaign alike.
    stiff = "feedback.kp_nm_per_rad=[1e300, 0.2, 0.2]"
    scenario = hbird.load_scenario(PAPER_GILC, SHORT + [stiff])
    expected = (r"^--set feedback\.kp_nm_per_rad=\[1e300, 0\.2, 0\.2\]: "
                r"feedback\.kp_nm_per_rad\[0\]: expected a gain the physics "
                r"step can fly")
    with pytest.raises(hbird.InputError, match=expected):
        hbird.controller_model(scenario)
    with pytest.raises(hbird.InputError, match=expected) as caught:
        hbird.run_campaign(scenario)
    assert caught.value.result["error_2norm"].shape == (0, 3)
