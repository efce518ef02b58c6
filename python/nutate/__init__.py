"""Nutate from Python: attitude stability of dual-spin spacecraft with flexible appendages,
Monte Carlo stability margins, and range-only orbit determination.

Every function is the Rust library's (the same calls the ``nutate`` command makes), with
numpy arrays and dicts in and out. Units are SI unless a name says otherwise (``*_hz``,
``*_lb_s_per_ft``). Every function accepts ``config=`` (None for the embedded default, a dict,
or a path to a .toml/.json file) and ``set=`` (a dict of dotted keys to values, as the command
line's ``--set``); errors are raised as ``nutate.ConfigError``, ``nutate.StabilityError``, ...
(all subclasses of ``nutate.NutateError``) with the command line's message.

The functions release the GIL while they compute and are picklable (module-level), so they can
be run from threads or shipped to Dask workers; see docs/python.md.
"""

from . import _nutate
from ._nutate import (
    ConfigError,
    EigenResult,
    LinearModel,
    ModelError,
    ModesError,
    MonteCarloError,
    MonteCarloSamples,
    NutateError,
    OrbitError,
    StabilityError,
    __version__,
    boundary_cd,
    boundary_ratio,
    config_default,
    eigen,
    lbf_s_per_ft_to_n_s_per_m,
    linearize,
    load_config,
    modes,
    montecarlo,
    montecarlo_samples,
    montecarlo_summary,
    n_s_per_m_to_lbf_s_per_ft,
    sweep,
)
from . import od

__all__ = [
    "ConfigError",
    "EigenResult",
    "LinearModel",
    "ModelError",
    "ModesError",
    "MonteCarloError",
    "MonteCarloSamples",
    "NutateError",
    "OrbitError",
    "StabilityError",
    "__version__",
    "boundary_cd",
    "boundary_ratio",
    "config_default",
    "eigen",
    "lbf_s_per_ft_to_n_s_per_m",
    "linearize",
    "load_config",
    "modes",
    "montecarlo",
    "montecarlo_samples",
    "montecarlo_summary",
    "n_s_per_m_to_lbf_s_per_ft",
    "od",
    "sweep",
]
