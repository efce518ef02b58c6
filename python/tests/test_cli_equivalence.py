"""Every function gives the ``nutate`` command's ``--json`` answer on the same configuration,
bit for bit (JSON floats are printed shortest-round-trip, so ``json.loads`` recovers the
command's f64 exactly and ``==`` on floats is the right comparison)."""

import json

import numpy as np
import pytest

import nutate
from conftest import CD_KEY, LOGNORMAL_CD

SPIN = {"satellite.spin_rate": 9.65}


def bits(a):
    """The exact bit patterns of a float array (NaN-safe equality)."""
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def test_config_default(cli):
    assert nutate.config_default() == cli.json("config", "default")


def test_load_config_applies_set_as_the_command_line(cli, tmp_path):
    cfg = nutate.load_config(set=SPIN)
    assert cfg["satellite"]["spin_rate"] == 9.65
    # A dict, a JSON file and a TOML file are the same configuration.
    path = tmp_path / "c.json"
    path.write_text(json.dumps(cfg))
    assert nutate.load_config(path) == cfg
    assert nutate.load_config(str(path)) == cfg
    assert nutate.load_config(cfg) == cfg


@pytest.mark.parametrize("overrides", [None, {"array.length": 4.0}])
def test_modes(cli, overrides):
    want = cli.json("modes", overrides=overrides)
    got = nutate.modes(set=overrides)
    for cls in ("bending", "twisting", "lateral"):
        assert isinstance(got[cls], np.ndarray) and got[cls].dtype == np.float64
        assert np.array_equal(bits(got[cls]), bits(want[cls])), cls
    assert got["critical_tension"] == want["critical_tension"]
    assert got["array"] == want["array"]


def test_linearize(cli):
    want = cli.json("linearize", overrides=SPIN)
    lm = nutate.linearize(set=SPIN)
    sysj = want["system"]
    for attr, key in [
        ("M", "mass"),
        ("G", "gyroscopic"),
        ("D", "damping"),
        ("K", "stiffness"),
        ("H", "circulatory"),
    ]:
        m = getattr(lm, attr)
        assert m.flags["C_CONTIGUOUS"] and m.ndim == 2
        assert np.array_equal(bits(m), bits(sysj[key])), attr
    assert np.array_equal(bits(lm.f0), bits(sysj["nominal_force"]))
    assert lm.coordinates == sysj["coordinates"]
    assert lm.names == [c["name"] for c in sysj["coordinates"]]
    assert lm.groups == [c["group"] for c in sysj["coordinates"]]
    assert lm.coupling == want["coupling"]
    assert lm.to_dict() == sysj


@pytest.mark.parametrize(
    "overrides,solver,assembly",
    [(None, "auto", "lagrange"), (SPIN, "faer", "reference"), (None, "nutate", "lagrange")],
)
def test_eigen(cli, overrides, solver, assembly):
    want = cli.json("eigen", "--solver", solver, "--assembly", assembly, overrides=overrides)
    got = nutate.eigen(set=overrides, solver=solver, assembly=assembly)
    ev = got["eigenvalues"]
    assert ev.dtype == np.complex128
    assert np.array_equal(bits(ev.real), bits([e["re"] for e in want["eigenvalues"]]))
    assert np.array_equal(bits(ev.imag), bits([e["im"] for e in want["eigenvalues"]]))
    # JSON has no infinity: the command prints an undamped mode's decay time as null, the
    # package gives the float inf.
    for m in want["modes"]:
        if m["decay_time"] is None:
            m["decay_time"] = float("inf")
    assert got["modes"] == want["modes"]
    assert got["labels"] == [m["label"] for m in want["modes"]]
    for key in ("nutation_mode", "inertia_ratio", "spin_rate", "eq3_nutation_frequency"):
        assert got[key] == want[key], key
    assert got["verdict"]["stable"] == want["verdict"]["stable"]
    assert got["verdict"]["max_growth_rate"] == want["verdict"]["max_growth_rate"]
    n = want["modes"][want["nutation_mode"]]
    assert got["decay_time"] == n["decay_time"]
    assert got["nutation"]["re"] == n["re"]
    # Converted on first access (EigenResult), equal to the command's.
    for key in ("decoupling", "builder_coupling", "solver", "max_residual", "state_names",
                "assembly"):
        assert got[key] == want[key], key


@pytest.mark.parametrize("ratio,spin", [(None, None), (0.6, None), (None, 9.65)])
def test_boundary_cd(cli, ratio, spin):
    args = ["boundary", "cd"]
    if ratio is not None:
        args += ["--ratio", repr(ratio)]
    if spin is not None:
        args += ["--spin", repr(spin)]
    want = cli.json(*args)
    got = nutate.boundary_cd(ratio, spin)
    got["best"] = list(got["best"])
    assert got == want


def test_boundary_ratio(cli):
    # The command reads a bare number as SI (N s/m), as the package does.
    cd = nutate.lbf_s_per_ft_to_n_s_per_m(0.02)
    want = cli.json("boundary", "ratio", "--cd", repr(cd), "--epsilon", "1e-4")
    assert nutate.boundary_ratio(cd, epsilon=1e-4) == want
    assert nutate.boundary_ratio() == cli.json("boundary", "ratio")


def test_sweep(cli):
    ratios = np.linspace(0.3, 1.1, 5)
    cds = [nutate.lbf_s_per_ft_to_n_s_per_m(c) for c in (0.01, 0.05)]
    want = cli.json(
        "sweep",
        "--ratios",
        ",".join(repr(float(r)) for r in ratios),
        "--cds",
        ",".join(map(repr, cds)),
    )["points"]
    got = nutate.sweep(ratios, cds=np.array(cds))
    assert got["shape"][0] * got["shape"][1] * got["shape"][2] == len(want)
    for key in ("inertia_ratio", "spin_rate", "damping_coefficient", "nutation_re",
                "nutation_im", "max_growth_rate"):
        assert np.array_equal(bits(got[key]), bits([p[key] for p in want])), key
    assert got["stable"].tolist() == [p["stable"] for p in want]


def test_od_simulate_and_estimate(cli, tmp_path):
    path = tmp_path / "ranges.json"
    cli.run("od", "simulate", "--out", str(path))
    file = json.loads(path.read_text())
    sim = nutate.od.simulate()
    assert np.array_equal(bits(sim["t"]), bits([o["t"] for o in file]))
    assert np.array_equal(bits(sim["range"]), bits([o["range"] for o in file]))
    assert np.array_equal(bits(sim["sigma"]), bits([o["sigma"] for o in file]))
    assert sim["link"] == [o["link"] for o in file]
    assert sim["tracker"].shape == (len(sim["times"]), 6)

    want = cli.json("od", "estimate", "--measurements", str(path), "--estimator", "batch")
    for measurements in (path, sim):
        got = nutate.od.estimate(measurements, estimator="batch")
        # The report is the command's; the package adds numpy views of it.
        extra = {"state", "covariance_matrix", "residual_series"}
        assert {k: v for k, v in got.items() if k not in extra} == want
        n = len(got["state"])
        assert got["covariance_matrix"].shape == (n, n)
        epoch = np.concatenate([s["state"] for s in want["satellites"]])
        assert np.array_equal(bits(got["state"]), bits(epoch))
        res = got["residual_series"]
        assert len(res["t"]) == len(res["residual"]) == len(res["used"])


def test_montecarlo(cli):
    overrides = {"montecarlo.parameters": LOGNORMAL_CD}
    want = cli.json("montecarlo", "--samples", "300", "--seed", "5", overrides=overrides)
    got = nutate.montecarlo(300, 5, set=overrides)
    assert got["nominal"] == want["nominal"]
    assert got["summary"] == want["summary"]
    assert got["samples"].keys == [CD_KEY]
