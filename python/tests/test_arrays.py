"""numpy arrays in and out, the state-space form, pickling, and threads."""

import collections.abc
import math
import pathlib
import pickle
import threading

import numpy as np
import pytest

import nutate


def test_state_space_has_the_eigen_spectrum():
    lm = nutate.linearize()
    ss = lm.state_space()
    a, b, c, d = ss["A"], ss["B"], ss["C"], ss["D"]
    n = len(lm.names)
    assert b.shape == (a.shape[0], n) and c.shape == a.shape and d.shape == (a.shape[0], n)
    assert len(ss["state_names"]) == a.shape[0] and len(ss["input_names"]) == n
    # B = [M⁻¹; 0]: M times the rate block of B is the identity.
    assert np.allclose(lm.M @ b[:n, :], np.eye(n), atol=1e-12 * np.abs(lm.M).max())
    # numpy's LAPACK is an independent solver: compare to a tolerance relative to the
    # spectrum's scale (the largest |λ| is the spin rate, ≈ 8 rad/s; 1e-9 of it is far above
    # LAPACK's backward error). ``eigen`` leaves out the spin and despin coordinates when they
    # decouple (its ``decoupling`` report); their rigid-body eigenvalues are zero, so A has
    # eigen's spectrum plus that many zeros.
    e = nutate.eigen(assembly="lagrange")
    assert e["decoupling"]["decoupled"]
    got = np.linalg.eigvals(a)
    want = np.sort_complex(e["eigenvalues"])
    scale = np.abs(want).max()
    extra = a.shape[0] - len(want)
    assert extra == 4  # alpha3, beta and their rates
    by_size = got[np.argsort(np.abs(got))]
    assert np.all(np.abs(by_size[:extra]) < 1e-9 * scale)
    assert np.allclose(np.sort_complex(by_size[extra:]), want, atol=1e-9 * scale, rtol=0)

def test_inputs_accept_numpy_and_lists():
    r = np.array([0.4, 0.8])
    a = nutate.sweep(r)
    b = nutate.sweep([0.4, 0.8])
    c = nutate.sweep(0.4)
    assert np.array_equal(a["nutation_re"], b["nutation_re"])
    assert c["nutation_re"][0] == a["nutation_re"][0]
    # numpy scalars in set= and config= are numbers.
    e1 = nutate.eigen(set={"satellite.spin_rate": np.float64(9.65)})
    e2 = nutate.eigen(set={"satellite.spin_rate": 9.65})
    assert np.array_equal(e1["eigenvalues"], e2["eigenvalues"])


def test_pickling():
    lm = nutate.linearize()
    back = pickle.loads(pickle.dumps(lm))
    assert np.array_equal(back.M, lm.M) and back.names == lm.names
    assert np.array_equal(back.state_space()["A"], lm.state_space()["A"])
    cd = {"key": "satellite.damper.damping_coefficient", "distribution": "log_normal",
          "sigma": 0.5}
    s = nutate.montecarlo_samples(0, 8, 3, set={"montecarlo.parameters": [cd]})
    t = pickle.loads(pickle.dumps(s))
    assert t.to_json() == s.to_json() and len(t) == 8
    assert np.array_equal(t.values, s.values)
    # Module-level functions pickle by reference (what Dask ships to its workers).
    assert pickle.loads(pickle.dumps(nutate.eigen)) is nutate.eigen


def test_threads_give_the_same_answers():
    """The functions release the GIL; concurrent calls from threads must not interfere."""
    spins = [7.0, 8.0, 9.0, 10.0]
    serial = [nutate.eigen(set={"satellite.spin_rate": w})["eigenvalues"] for w in spins]
    out = [None] * len(spins)

    def work(i):
        out[i] = nutate.eigen(set={"satellite.spin_rate": spins[i]})["eigenvalues"]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(spins))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(serial, out):
        assert np.array_equal(a, b)


def test_modes_units():
    m = nutate.modes()
    # The paper's first bending frequency of the default wing is 0.513 Hz (Fig. 3 input).
    assert abs(m["bending"][0] - 0.513) < 1e-3
    assert np.all(np.diff(m["bending"]) > 0)


def test_the_benchmark_hook_returns_what_eigen_returns():
    # python/bench/eigen_overhead.py times the boundary with this hook; what it converts must
    # be eigen()'s result (the same keys and values, eigenvalues to the bit), however often it
    # converts and in each of its forms (the result, the result read whole, the plain dict).
    want = nutate.eigen()
    for repeat, convert in [(1, "result"), (3, "result"), (2, "all"), (2, "dict")]:
        got = nutate._nutate._eigen_boundary(repeat, convert)
        assert isinstance(got, dict) == (convert == "dict")
        assert got.keys() == want.keys()
        assert got["eigenvalues"].tobytes() == want["eigenvalues"].tobytes()
        assert {k: v for k, v in got.items() if k != "eigenvalues"} == {
            k: v for k, v in want.items() if k != "eigenvalues"
        }


def test_the_work_hook_times_the_analysis():
    # python/bench/eigen_overhead.py times the Rust work inside the extension with this hook:
    # seconds per repetition, positive and finite.
    for repeat in (1, 3):
        t = nutate._nutate._eigen_work(repeat)
        assert isinstance(t, float) and math.isfinite(t) and t > 0.0


def test_eigen_result_reads_as_a_dict():
    r = nutate.eigen()
    assert isinstance(r, nutate.EigenResult) and isinstance(r, collections.abc.Mapping)
    d = r.to_dict()
    assert type(d) is dict and dict(r) == d and r == d and d == r and r == r
    assert list(r) == list(d) == list(r.keys()) and len(r) == len(d)
    assert r.keys() == d.keys() and list(r.values()) == list(d.values())
    assert "decoupling" in r and "builder_coupling" in r and "nope" not in r
    assert r.get("nope") is None and r.get("nope", 3) == 3 and r.get("stable") is r["stable"]
    with pytest.raises(KeyError, match="nope"):
        r["nope"]
    # Converted once, on first access; the lazy keys iterate last.
    assert r["builder_coupling"] is r["builder_coupling"] and r["modes"] is r["modes"]
    assert list(r)[-3:] == ["modes", "decoupling", "builder_coupling"]
    assert len(r["modes"]) == len(r["eigenvalues"]) == len(r["labels"])
    # A plain dict is mutable and independent; the result is read-only and unhashable.
    d["extra"] = 1
    assert "extra" not in r
    with pytest.raises(TypeError):
        r["extra"] = 1
    with pytest.raises(TypeError):
        hash(r)
    # It pickles (to Dask workers and back) as its dict.
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is dict and back.keys() == r.keys()
    assert np.array_equal(back["eigenvalues"], r["eigenvalues"])
    assert {k: v for k, v in back.items() if k != "eigenvalues"} == {
        k: v for k, v in r.items() if k != "eigenvalues"
    }
    assert repr(r).startswith("EigenResult({")
    # A vehicle's result has one lazy key, its modes: the same mapping.
    path = pathlib.Path(__file__).parents[2] / "examples" / "spacecraft" / "single_spin_sink.toml"
    v = nutate.eigen(config=path)
    assert isinstance(v, nutate.EigenResult) and "decoupling" not in v
    assert list(v) == list(v.to_dict()) and list(v)[-1] == "modes" and "modes" in v
    assert v["modes"] is v["modes"] and len(v["modes"]) == len(v["eigenvalues"])
