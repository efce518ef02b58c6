"""A configuration with a ``[vehicle]`` (docs/spacecraft.md): every function answers for the
vehicle what the ``nutate`` command answers on the same file, bit for bit (as
test_cli_equivalence.py for the paper's satellite), and refuses what the command refuses,
with the command's exception text."""

import pathlib

import numpy as np
import pytest

import nutate
from test_cli_equivalence import bits

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "spacecraft"
PAPER = str(EXAMPLES / "paper.toml")  # the paper's satellite as a vehicle, flexible wings
TWO_WINGS = str(EXAMPLES / "two_wings_wheel.toml")  # two rotors: the spin rate is ambiguous
SINK = str(EXAMPLES / "single_spin_sink.toml")  # a spinning bus with one pendulum damper


def neutral_as_inf(d):
    """The command's ``decay_time: null`` (a neutral mode) as the package's ``inf``."""
    if d.get("decay_time", 0.0) is None:
        d["decay_time"] = float("inf")
    return d


@pytest.mark.parametrize(
    "path,solver",
    [(PAPER, "auto"), (TWO_WINGS, "auto"), (SINK, "auto"), (SINK, "faer")],
)
def test_eigen(cli, path, solver):
    want = cli.json("eigen", "--config", path, "--solver", solver)
    got = nutate.eigen(config=path, solver=solver)
    ev = got["eigenvalues"]
    assert ev.dtype == np.complex128
    assert np.array_equal(bits(ev.real), bits([e["re"] for e in want["eigenvalues"]]))
    assert np.array_equal(bits(ev.imag), bits([e["im"] for e in want["eigenvalues"]]))
    # Every other field of the command's JSON, and the package's three extras.
    assert set(got) == set(want) | {"labels", "decay_time", "stable"}
    for m in want["modes"]:
        neutral_as_inf(m)
    neutral_as_inf(want["nutation"])
    for key in set(want) - {"eigenvalues"}:
        assert got[key] == want[key], key
    assert got["labels"] == [m["label"] for m in want["modes"]]
    assert got["decay_time"] == want["nutation"]["decay_time"]
    assert got["stable"] == want["verdict"]["stable"]


def test_a_vehicle_is_analysed_not_the_satellite_beside_it():
    # The [satellite] section (the default one here) is not what a [vehicle] file analyses.
    got = nutate.eigen(config=SINK)
    assert got["name"] == nutate.load_config(SINK)["vehicle"]["name"]
    assert "inertia_ratio" not in got
    assert len(got["eigenvalues"]) != len(nutate.eigen()["eigenvalues"])


def nearest_pairs(got, want):
    """For each of `want`, the distance to its nearest unused member of `got` (greedy)."""
    rest = list(got)
    out = []
    for w in want:
        j = int(np.argmin([abs(g - w) for g in rest]))
        out.append(abs(rest.pop(j) - w))
    return np.array(out)


@pytest.mark.parametrize("path", [TWO_WINGS, SINK])
def test_linearize(cli, path):
    want = cli.json("linearize", "--config", path)
    assert want["source"].startswith("vehicle description")
    lm = nutate.linearize(config=path)
    sysj = want["system"]
    for attr, key in [("M", "mass"), ("G", "gyroscopic"), ("D", "damping"),
                      ("K", "stiffness"), ("H", "circulatory")]:
        assert np.array_equal(bits(getattr(lm, attr)), bits(sysj[key])), attr
    assert np.array_equal(bits(lm.f0), bits(sysj["nominal_force"]))
    assert lm.coupling == want["coupling"]
    assert lm.to_dict() == sysj
    assert lm.residual is None
    # The first-order form keeps the coordinates eigen finds cyclic as rates only: its states
    # are eigen's, and so is its spectrum. numpy's LAPACK is an independent solver: each of
    # eigen's eigenvalues must have one of A's within 1e-9 of the spectrum's scale (the
    # largest |λ|), far above both solvers' backward errors (~1e-15 of ‖A‖) and far below
    # the spacing of distinct modes; a wrong reduction (a cyclic coordinate kept, a force
    # lost) moves eigenvalues by O(1) or changes their number.
    e = nutate.eigen(config=path)
    assert lm.cyclic == e["cyclic"]
    ss = lm.state_space()
    assert ss["state_names"] == e["state_names"]
    got = np.linalg.eigvals(ss["A"])
    assert len(got) == len(e["eigenvalues"])
    scale = np.abs(e["eigenvalues"]).max()
    assert nearest_pairs(got, e["eigenvalues"]).max() < 1e-9 * scale


def test_boundary_cd(cli):
    want = cli.json("boundary", "cd", "--config", SINK)
    got = nutate.boundary_cd(config=SINK)
    got["best"] = list(got["best"])
    assert got == want
    assert got["key"] == "vehicle.dampers.0.pendulum.damping_coefficient"
    # spin= sets the bus's spin rate (no rotors), as --spin does; the damper by its name.
    want = cli.json("boundary", "cd", "--config", SINK, "--spin", "2.5", "--damper", "sink")
    got = nutate.boundary_cd(spin=2.5, damper="sink", config=SINK)
    got["best"] = list(got["best"])
    assert got == want


def test_sweep(cli):
    want = cli.json("sweep", "--config", SINK, "--spins", "2,3", "--cds", "10,20,40")
    got = nutate.sweep(spins=[2.0, 3.0], cds=np.array([10.0, 20.0, 40.0]), config=SINK)
    assert got["name"] == want["name"] and got["keys"] == want["keys"]
    assert got["shape"] == (2, 3)
    pts = want["points"]
    assert got["values"].shape == (6, 2)
    assert np.array_equal(bits(got["values"]), bits([p["values"] for p in pts]))
    for col, key in [("nutation_re", "re"), ("nutation_im", "im"),
                     ("max_growth_rate", "max_growth_rate")]:
        assert np.array_equal(bits(got[col]), bits([p[key] for p in pts])), col
    assert got["stable"].tolist() == [p["stable"] for p in pts]
    # Without axes: the configured point alone, the nutation of eigen's family.
    one = nutate.sweep(config=SINK)
    want = cli.json("sweep", "--config", SINK)
    assert one["keys"] == [] and one["shape"] == () and one["values"].shape == (1, 0)
    assert one["nutation_re"].tolist() == [p["re"] for p in want["points"]]


def test_modes_of_a_vehicle_configuration_are_its_array_wing(cli):
    # As the command: the [array] wing, the vehicle's appendages having their own data.
    want = cli.json("modes", "--config", SINK)
    got = nutate.modes(config=SINK)
    assert np.array_equal(bits(got["bending"]), bits(want["bending"]))
    assert got["array"] == want["array"]


# (Python call, the command's arguments, what the message must name.)
REFUSALS = [
    (lambda: nutate.boundary_ratio(config=PAPER), ["boundary", "ratio", "--config", PAPER],
     ["boundary ratio", "vehicle.rotors.0.axial_inertia", "nutate vary"]),
    (lambda: nutate.boundary_ratio(0.01, epsilon=1e-6, config=SINK),
     ["boundary", "ratio", "--config", SINK, "--cd", "0.01", "--epsilon", "1e-6"],
     ["boundary ratio", "vehicle.bus.inertia.2.2"]),
    (lambda: nutate.boundary_cd(0.8, config=PAPER),
     ["boundary", "cd", "--ratio", "0.8", "--config", PAPER],
     ["--ratio = 0.8", "vehicle.rotors.0.axial_inertia"]),
    (lambda: nutate.sweep([0.4, 0.8], config=PAPER),
     ["sweep", "--ratios", "0.4,0.8", "--config", PAPER],
     ["--ratios = 0.4,0.8", "vehicle.rotors.0.axial_inertia"]),
    (lambda: nutate.boundary_cd(spin=9.0, config=TWO_WINGS),
     ["boundary", "cd", "--spin", "9", "--config", TWO_WINGS],
     ["--spin = 9", "vehicle.rotors.0.spin_rate (rotor)", "vehicle.rotors.1.spin_rate (wheel)"]),
    (lambda: nutate.sweep(spins=[1.0, 2.0], config=TWO_WINGS),
     ["sweep", "--spins", "1,2", "--config", TWO_WINGS],
     ["--spins = 1,2", "vehicle.rotors.1.spin_rate (wheel)"]),
    (lambda: nutate.boundary_cd(damper="nosuch", config=SINK),
     ["boundary", "cd", "--damper", "nosuch", "--config", SINK],
     ["--damper nosuch", "vehicle.dampers[].name): sink"]),
    (lambda: nutate.sweep(cds=[1.0], damper="nosuch", config=SINK),
     ["sweep", "--cds", "1", "--damper", "nosuch", "--config", SINK],
     ["--damper nosuch", "vehicle.dampers[].name): sink"]),
    (lambda: nutate.eigen(assembly="reference", config=SINK),
     ["eigen", "--assembly", "reference", "--config", SINK],
     ["--assembly = reference", "[vehicle]"]),
    # A vehicle's option on the paper's satellite.
    (lambda: nutate.boundary_cd(damper="damper"), ["boundary", "cd", "--damper", "damper"],
     ["--damper damper", "satellite.damper"]),
    (lambda: nutate.sweep(damper="damper"), ["sweep", "--damper", "damper"],
     ["--damper damper", "satellite.damper"]),
]


@pytest.mark.parametrize("call,args,names", REFUSALS)
def test_refusals_are_the_commands(cli, call, args, names):
    with pytest.raises(nutate.ConfigError) as info:
        call()
    message = str(info.value)
    assert all(n in message for n in names), message
    proc = cli.run(*args, check=False)
    assert proc.returncode != 0
    assert proc.stderr.strip() == f"error: {message}"
