"""Type hints of the nutate package (the compiled module nutate._nutate). SI units unless a
name says otherwise."""

import os
from typing import Any, Iterator, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import od as od

ConfigArg = Union[None, Mapping[str, Any], str, "os.PathLike[str]"]
SetArg = Optional[Mapping[str, Any]]
Numbers = Union[float, Sequence[float], npt.NDArray[np.float64]]

__version__: str

class NutateError(Exception): ...
class ConfigError(NutateError): ...
class StabilityError(NutateError): ...
class ModelError(NutateError): ...
class ModesError(NutateError): ...
class OrbitError(NutateError): ...
class MonteCarloError(NutateError): ...

def config_default() -> dict[str, Any]:
    """The embedded default configuration (``nutate config default --json``)."""

def load_config(config: ConfigArg = None, set: SetArg = None) -> dict[str, Any]:
    """The effective, checked configuration."""

def lbf_s_per_ft_to_n_s_per_m(x: float) -> float:
    """lb-s/ft → N s/m."""

def n_s_per_m_to_lbf_s_per_ft(x: float) -> float:
    """N s/m → lb-s/ft."""

def modes(
    *,
    config: ConfigArg = None,
    set: SetArg = None,
    modal: bool = False,
    lateral_hz: Optional[float] = None,
) -> dict[str, Any]:
    """Array natural frequencies: bending, twisting, lateral (numpy, Hz), critical_tension
    [N/m], array, modal_data (with modal=True). Of the [array] wing, also for a [vehicle]
    configuration (as the command)."""

class LinearModel:
    """M q̈ + (G + D) q̇ + (K + H) q = f0, labelled, SI; matrices row-major numpy arrays."""

    @property
    def M(self) -> npt.NDArray[np.float64]: ...
    @property
    def G(self) -> npt.NDArray[np.float64]: ...
    @property
    def D(self) -> npt.NDArray[np.float64]: ...
    @property
    def K(self) -> npt.NDArray[np.float64]: ...
    @property
    def H(self) -> npt.NDArray[np.float64]: ...
    @property
    def f0(self) -> npt.NDArray[np.float64]: ...
    @property
    def coordinates(self) -> list[dict[str, Any]]: ...
    @property
    def names(self) -> list[str]: ...
    @property
    def groups(self) -> list[str]: ...
    @property
    def coupling(self) -> dict[str, Any]: ...
    @property
    def residual(self) -> Optional[str]: ...
    @property
    def cyclic(self) -> list[str]:
        """Coordinates state_space() keeps as rates only (as eigen)."""
    def to_dict(self) -> dict[str, Any]: ...
    def state_space(self) -> dict[str, Any]:
        """{A, B, C, D, state_names, input_names}: ẏ = A y + B u, x = C y + D u."""

def linearize(
    *, config: ConfigArg = None, set: SetArg = None, coupling_tolerance: float = 1e-12
) -> LinearModel:
    """The paper satellite's or the [vehicle]'s linearized equations."""

class EigenResult(Mapping[str, Any]):
    """What eigen() returns: a read-only mapping that reads as the dict of the command's
    --json (modes, decoupling and builder_coupling converted on first access, and last in
    iteration); pickles as a dict."""

    def __getitem__(self, key: str) -> Any: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_dict(self) -> dict[str, Any]:
        """A plain, mutable dict of every key."""
    def copy(self) -> dict[str, Any]:
        """to_dict()."""

def eigen(
    *,
    config: ConfigArg = None,
    set: SetArg = None,
    solver: str = "auto",
    assembly: str = "lagrange",
) -> EigenResult:
    """eigenvalues (complex numpy; Re 1/s, Im rad/s), labels, modes, nutation_mode, nutation,
    decay_time [s], stable, verdict, solver, max_residual, state_names; the paper's satellite:
    inertia_ratio, spin_rate [rad/s], eq3_nutation_frequency [rad/s], decoupling,
    builder_coupling, assembly; a [vehicle]: name, inertial_nutation_frequency [rad/s],
    bus_nutation_frequency [rad/s], cyclic (assembly="reference" refused)."""

def boundary_cd(
    ratio: Optional[float] = None,
    spin: Optional[float] = None,
    *,
    damper: Optional[str] = None,
    config: ConfigArg = None,
    set: SetArg = None,
) -> dict[str, Any]:
    """The stabilizing band [lower, upper] of c_d [N s/m] (and in lb-s/ft); for a [vehicle]
    of its pendulum damper `damper` (ratio refused), spin [rad/s] its spin rate."""

def boundary_ratio(
    cd: Optional[float] = None,
    spin: Optional[float] = None,
    *,
    rotor_only: bool = False,
    epsilon: float = 0.0,
    config: ConfigArg = None,
    set: SetArg = None,
) -> dict[str, Any]:
    """The inertia-ratio boundary R* at c_d [N s/m] (a [vehicle] refused: ConfigError)."""

def sweep(
    ratios: Optional[Numbers] = None,
    spins: Optional[Numbers] = None,
    cds: Optional[Numbers] = None,
    *,
    damper: Optional[str] = None,
    config: ConfigArg = None,
    set: SetArg = None,
) -> dict[str, Any]:
    """Grid ratios × spins [rad/s] × cds [N s/m]: numpy arrays in grid order and shape; for a
    [vehicle] spins × the c_d of `damper` (ratios refused): name, keys, values (2-D), ..."""

class MonteCarloSamples:
    """The samples of a Monte Carlo run or chunk (picklable)."""

    @property
    def keys(self) -> list[str]: ...
    @property
    def seed(self) -> int: ...
    @property
    def index(self) -> npt.NDArray[np.uint64]: ...
    @property
    def values(self) -> npt.NDArray[np.float64]: ...
    @property
    def stable(self) -> npt.NDArray[np.bool_]: ...
    @property
    def max_growth_rate(self) -> npt.NDArray[np.float64]: ...
    @property
    def nutation_re(self) -> npt.NDArray[np.float64]: ...
    @property
    def nutation_frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def decay_time(self) -> npt.NDArray[np.float64]: ...
    @property
    def discarded(self) -> list[Tuple[int, str]]: ...
    def to_json(self) -> str: ...
    def __len__(self) -> int: ...

def montecarlo(
    samples: Optional[int] = None,
    seed: Optional[int] = None,
    *,
    config: ConfigArg = None,
    set: SetArg = None,
    figures: Union[None, str, "os.PathLike[str]"] = None,
) -> dict[str, Any]:
    """{nominal, summary, samples}: P(unstable) with Wilson and Clopper–Pearson intervals,
    decay-time [s] and margin [1/s] spreads, Spearman sensitivities."""

def montecarlo_samples(
    start: int,
    count: int,
    seed: Optional[int] = None,
    *,
    config: ConfigArg = None,
    set: SetArg = None,
) -> MonteCarloSamples:
    """Samples start .. start + count of the run with seed (for clusters)."""

def montecarlo_summary(
    parts: Sequence[MonteCarloSamples], *, config: ConfigArg = None, set: SetArg = None
) -> dict[str, Any]:
    """The summary of merged chunks, equal to montecarlo()'s for the same samples."""
