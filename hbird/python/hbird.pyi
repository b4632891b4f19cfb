"""Type stubs of the hbird module (hbird/python/hbird_module.cc), for editors
and type checkers. tests/python/test_stubs.py checks that every public name
of the module is declared here and every name declared here exists."""
from typing import Any, Protocol, Sequence, TypedDict

import numpy as np
import numpy.typing as npt

__version__: str
PLUGIN_ABI_VERSION: int

class Error(RuntimeError):
    """A run-time failure, with the command line's one-line message."""

class InputError(Error):
    """Bad input (a scenario, an override, a plugin), one line naming the key."""

class Scenario:
    """A validated scenario (every default filled in)."""
    @property
    def name(self) -> str: ...
    @property
    def trials(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def law(self) -> str: ...
    @property
    def law_settings(self) -> dict[str, list[float]]: ...
    @property
    def num_samples(self) -> int: ...
    @property
    def sample_period_s(self) -> float: ...
    @property
    def plugins(self) -> list[str]: ...
    @property
    def laws(self) -> list[str]: ...
    def resolved_yaml(self) -> str: ...

class LiftedModel:
    """The controller's lifted model G: y = G u, vectors stacked sample by
    sample (element n*m + i is channel i at sample n, so v.reshape(N, m) is
    the (samples, channels) view)."""
    @property
    def num_samples(self) -> int: ...
    @property
    def num_inputs(self) -> int: ...
    @property
    def num_outputs(self) -> int: ...
    @property
    def input_size(self) -> int: ...
    @property
    def output_size(self) -> int: ...
    @property
    def relative_degrees(self) -> list[int]: ...
    # Per input channel, N m: the torque authority about hover for a law
    # with `uses_input_limits = True`, else -inf / +inf.
    @property
    def input_lower(self) -> npt.NDArray[np.float64]: ...
    @property
    def input_upper(self) -> npt.NDArray[np.float64]: ...
    # u flat (N m,) or by sample (N, m); the result in the same layout.
    def apply(self, u: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def adjoint(self, e: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def dense(self, max_bytes: int = ...) -> npt.NDArray[np.float64]: ...

class Law(Protocol):
    """What run_campaign(law=...) calls: a Python learning law. With a class
    attribute `by_sample = True`, update gets u and e as (N, 3) arrays (one
    row per sample) and may return either layout. With `uses_input_limits =
    True`, reset's model carries the torque authority about hover as
    input_lower / input_upper."""
    def reset(self, model: LiftedModel) -> Any: ...
    def update(self, u: npt.NDArray[np.float64],
               e: npt.NDArray[np.float64]) -> npt.ArrayLike: ...

class TrialSeries(TypedDict):
    trial: int
    time_s: npt.NDArray[np.float64]               # (N,)
    reference_rad: npt.NDArray[np.float64]        # (N, 3): roll, pitch, yaw
    output_rad: npt.NDArray[np.float64]           # (N, 3)
    measured_rad: npt.NDArray[np.float64]         # (N, 3)
    requested_torque_nm: npt.NDArray[np.float64]  # (N, 3)
    applied_torque_nm: npt.NDArray[np.float64]    # (N, 3)
    disturbance_wrench: npt.NDArray[np.float64]   # (N, 6)

class CampaignResult(TypedDict):
    law: str
    error_2norm: npt.NDArray[np.float64]     # (K, 3), rad
    full_error_2norm: npt.NDArray[np.float64]  # (K, 3), rad, unweighted
    error_rms_rad: npt.NDArray[np.float64]   # (K, 3)
    input_2norm: npt.NDArray[np.float64]     # (K,), N m
    law_gain: npt.NDArray[np.float64]        # (K,)
    saturated_samples: npt.NDArray[np.int32]  # (K,)
    elapsed_s: npt.NDArray[np.float64]       # (K,)
    diverged: bool
    divergence_message: str
    warnings: list[str]
    relative_degrees: list[int]
    time_series: list[TrialSeries]

def load_scenario(path: str, overrides: Sequence[str] = ...,
                  plugins: Sequence[str] = ...) -> Scenario: ...
def parse_scenario(text: str, source_name: str = ..., overrides: Sequence[str] = ...,
                   plugins: Sequence[str] = ...) -> Scenario: ...
def controller_model(scenario: Scenario) -> LiftedModel: ...
def run_campaign(scenario: Scenario, law: Law | None = None,
                 time_series: bool = True) -> CampaignResult: ...
def laws(plugins: Sequence[str] = ...) -> list[dict[str, Any]]: ...
