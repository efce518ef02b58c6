"""Bad input raises a typed exception whose message names the field and the value, as the
command line's does."""

import pytest

import nutate
from conftest import CD_KEY


def test_hierarchy():
    for exc in (
        nutate.ConfigError,
        nutate.StabilityError,
        nutate.ModelError,
        nutate.ModesError,
        nutate.OrbitError,
        nutate.MonteCarloError,
    ):
        assert issubclass(exc, nutate.NutateError)
    assert issubclass(nutate.NutateError, Exception)


@pytest.mark.parametrize(
    "overrides,parts",
    [
        # The section, the field and the offending value appear in the message.
        ({"satellite.spin_rate": -1.0}, ["satellite.spin_rate", "-1"]),
        ({"array.length": 0.0}, ["array", "length = 0"]),
    ],
)
def test_physical_problem_names_field_and_value(cli, overrides, parts):
    with pytest.raises(nutate.ConfigError) as info:
        nutate.eigen(set=overrides)
    message = str(info.value)
    assert all(p in message for p in parts), message
    # The command line refuses the same configuration with the same text.
    proc = cli.run("eigen", overrides=overrides, check=False)
    assert proc.returncode != 0
    for line in message.splitlines():
        assert line.strip() in proc.stderr, (line, proc.stderr)


def test_unknown_key_and_wrong_type():
    with pytest.raises(nutate.ConfigError, match="satellite.spin_rat"):
        nutate.eigen(set={"satellite.spin_rat": 9.65})
    with pytest.raises(nutate.ConfigError, match="spin_rate"):
        nutate.eigen(set={"satellite.spin_rate": "fast"})
    with pytest.raises(nutate.ConfigError):
        nutate.eigen(config={"satellite": {"no_such_field": 1}})


def test_bad_config_argument(tmp_path):
    with pytest.raises(TypeError, match="config must be"):
        nutate.eigen(config=42)
    with pytest.raises(nutate.ConfigError, match="nope.toml"):
        nutate.eigen(config=tmp_path / "nope.toml")
    with pytest.raises(nutate.ConfigError, match="not a finite number"):
        nutate.eigen(set={"satellite.spin_rate": float("nan")})


def test_choices_are_named():
    with pytest.raises(nutate.ConfigError, match='solver = "lapack"'):
        nutate.eigen(solver="lapack")
    with pytest.raises(nutate.ConfigError, match='estimator = "kalman"'):
        nutate.od.estimate(nutate.od.simulate(), estimator="kalman")
    with pytest.raises(TypeError, match="measurements"):
        nutate.od.estimate(3)


def test_montecarlo_errors():
    with pytest.raises(nutate.MonteCarloError, match="montecarlo.parameters is empty"):
        nutate.montecarlo(10)
    bad = [{"key": "satellite.nope", "distribution": "normal", "std": 1.0}]
    with pytest.raises(nutate.MonteCarloError, match="satellite.nope"):
        nutate.montecarlo(10, set={"montecarlo.parameters": bad})
    wide = [{"key": CD_KEY, "distribution": "normal", "std": 10.0}]
    with pytest.raises(nutate.MonteCarloError, match=CD_KEY):
        nutate.montecarlo(50, set={"montecarlo.parameters": wide})
    neg = [{"key": CD_KEY, "distribution": "uniform", "low": 2.0, "high": 1.0}]
    with pytest.raises(nutate.ConfigError, match=r"parameters\[0\]\.high"):
        nutate.montecarlo(10, set={"montecarlo.parameters": neg})
