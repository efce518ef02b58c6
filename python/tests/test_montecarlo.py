"""Monte Carlo from Python: the deterministic limit, an exactly known probability, seeds."""

import numpy as np
import pytest

import nutate
from conftest import CD_KEY, LOGNORMAL_CD, REPO


def test_zero_width_distributions_reproduce_the_deterministic_verdict():
    params = [
        {"key": CD_KEY, "distribution": "normal", "std": 0.0},
        {"key": "satellite.fuel.viscosity", "distribution": "log_normal", "sigma": 0.0},
    ]
    # With the hand-derived oracle, each sample is the deterministic analysis bit for bit.
    mc = nutate.montecarlo(
        20, set={"montecarlo.parameters": params, "montecarlo.assembly": "reference"}
    )
    e = nutate.eigen(assembly="reference")
    s = mc["samples"]
    assert np.all(s.stable == e["stable"])
    assert np.all(s.decay_time == e["decay_time"])
    assert mc["summary"]["unstable"] == (0 if e["stable"] else 20)
    assert mc["nominal"]["decay_time"] == e["decay_time"]
    # The default component assembly re-evaluates recorded linear maps per sample: the same
    # analysis to rounding (matrices to 1e-12 of their largest entry; 1e-9 is a wide margin).
    mc = nutate.montecarlo(20, set={"montecarlo.parameters": params})
    e = nutate.eigen()
    s = mc["samples"]
    assert np.all(s.stable == e["stable"])
    assert np.allclose(s.decay_time, e["decay_time"], rtol=1e-9, atol=0.0)
    assert mc["summary"]["unstable"] == (0 if e["stable"] else 20)


def test_interval_covers_the_probability_known_from_the_cd_band():
    """c_d uniform on [a, b] around the stabilizing band [c_d1, c_d2] of ``boundary_cd``:
    P(unstable) = 1 − (c_d2 − c_d1)/(b − a) exactly. The 99 % Clopper–Pearson interval of 400
    samples (half-width ≈ 0.06) must contain it."""
    band = nutate.boundary_cd()
    lo, hi = band["lower"], band["upper"]
    a, b = 0.5 * lo, hi + 0.5 * (hi - lo)
    exact = 1.0 - (hi - lo) / (b - a)
    params = [{"key": CD_KEY, "distribution": "uniform", "low": a, "high": b}]
    mc = nutate.montecarlo(
        400, 11, set={"montecarlo.parameters": params, "montecarlo.confidence": 0.99}
    )
    ci = mc["summary"]["clopper_pearson"]
    assert ci["lower"] <= exact <= ci["upper"], (exact, mc["summary"]["probability_unstable"])
    s = mc["samples"]
    inside = (s.values[:, 0] > lo) & (s.values[:, 0] < hi)
    assert np.array_equal(s.stable, inside)


def test_reproducible_by_seed_and_chunks_equal_the_whole():
    overrides = {"montecarlo.parameters": LOGNORMAL_CD}
    whole = nutate.montecarlo(60, 4, set=overrides)
    again = nutate.montecarlo(60, 4, set=overrides)
    assert whole["summary"] == again["summary"]
    other = nutate.montecarlo(60, 5, set=overrides)
    assert not np.array_equal(other["samples"].values, whole["samples"].values)
    parts = [nutate.montecarlo_samples(i, 20, 4, set=overrides) for i in (40, 0, 20)]
    assert nutate.montecarlo_summary(parts, set=overrides) == whole["summary"]
    assert np.array_equal(parts[1].values, whole["samples"].values[:20])


def test_figures(tmp_path):
    nutate.montecarlo(30, set={"montecarlo.parameters": LOGNORMAL_CD}, figures=tmp_path)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "montecarlo_decay_time.png" in names and "montecarlo_growth_rate.svg" in names
    assert all((tmp_path / n).stat().st_size > 0 for n in names)


def test_montecarlo_on_a_vehicle_equals_the_command_line(cli):
    """A ``[vehicle]`` configuration (the single spinner with an energy sink, its damper
    coefficient log-normal): the package's run is the command's, sample for sample, and the
    seed alone decides the samples, in one run or in chunks."""
    path = str(REPO / "examples" / "spacecraft" / "single_spin_sink.toml")
    key = "vehicle.dampers.0.pendulum.damping_coefficient"
    param = {"key": key, "distribution": "log_normal", "sigma": 1.0}
    overrides = {"montecarlo.parameters": [param]}
    want = cli.json(
        "--config", path, "montecarlo", "--samples", "40", "--seed", "2", overrides=overrides
    )
    got = nutate.montecarlo(40, 2, config=path, set=overrides)
    assert got["nominal"] == want["nominal"]
    assert got["summary"] == want["summary"]
    parts = [nutate.montecarlo_samples(s, 20, 2, config=path, set=overrides) for s in (20, 0)]
    assert nutate.montecarlo_summary(parts, config=path, set=overrides) == want["summary"]
    # A key of the paper's satellite is refused for a vehicle, naming the prefix to use.
    bad = {"montecarlo.parameters": LOGNORMAL_CD}
    with pytest.raises(nutate.MonteCarloError, match='"vehicle."'):
        nutate.montecarlo(2, config=path, set=bad)
