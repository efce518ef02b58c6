"""The Python overhead of ``nutate.eigen()``: its time from Python against the same Rust work
timed by criterion (``python_baseline/eigen_default_config`` in benches/api.rs, which makes
the binding's calls with the binding's inputs), and the boundary work alone.

Run from the repository root after installing the package, with the cargo profile the
installed extension was built with::

    bash python/test.sh                          # installs the `dev` build
    python python/bench/eigen_overhead.py        # --profile dev is the default
    # or: pip install ./python (release), then
    python python/bench/eigen_overhead.py --profile release

What it does, to be robust on a shared machine:

* pins itself and every child to one core (``--cpu``, default 1; ``--cpu -1`` leaves the
  affinity alone), so both sides run on the same core under the same conditions;
* interleaves ``--rounds`` rounds; in each, one criterion run of the Rust bench (its raw
  samples, each the mean of several iterations, read from sample.json) and then as many
  Python batches (``timeit``) of about the same length. A round's difference compares
  medians taken minutes apart at most, so slow drifts of the machine's load cancel;
* reports medians and minimums of the per-iteration sample means, the median of the
  per-round differences and their spread;
* in each round also times the same Rust work run inside the extension with no Python in
  the loop (the hook ``nutate._nutate._eigen_work(n)``, timed inside Rust), which splits the
  difference into the cost of running the same code from a ``dlopen``ed library and the
  Python boundary proper;
* times the boundary alone with the hook ``nutate._nutate._eigen_boundary(repeat)``: one
  analysis, then ``repeat`` times the GIL release and the result (``EigenResult``), as
  ``eigen()`` does them; ``(t(k + 1) - t(1)) / k`` is that work per call without the Rust
  work in it, in wall time and in the process's CPU time (``time.process_time``: on a
  loaded machine, the time the process ran, not the time it waited for a core). The hook's
  ``convert`` also times, interleaved with it, ``"all"`` (the result and then every key
  converted, ``to_dict()``: the coupling reports that the result converts only when asked
  for) and ``"dict"`` (one plain dict of every key converted at once, as ``eigen()``
  returned before the result class).

With ``--callgrind`` it counts instructions instead (valgrind's callgrind; independent of
the machine's load, slow): ``eigen()`` called 21 times against once, the Rust work
(``examples/eigen_like_python.rs``, same profile) 21 times against once, and the boundary
hook at 201 against 1 (without and with every key converted), each difference divided by
the number of extra calls (Python's
string hashing fixed, ``PYTHONHASHSEED=0``, so that dict layouts repeat run to run).

Prints numbers; asserts nothing.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
import timeit

# Before numpy loads (nutate imports it): one BLAS thread. nutate makes no BLAS call, but
# OpenBLAS's idle worker threads would share the one pinned core with the timed calls.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import nutate  # noqa: E402
from nutate import _nutate  # noqa: E402

BENCH = "python_baseline/eigen_default_config"


def cargo_executable(args, name, profile):
    """The executable of target `name` that ``cargo <args>`` builds (built if needed)."""
    cmd = ["cargo", *args, "--message-format=json"]
    if profile != "bench":
        cmd += ["--profile", profile]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg["target"]["name"] == name \
                and msg.get("executable"):
            return msg["executable"]
    raise SystemExit(f"cargo built no `{name}` executable")


def instructions(cmd):
    """Instructions executed by `cmd` (callgrind's total), and those in ``__tls_get_addr``
    (the dynamic loader's thread-local look-up, which a shared library's thread-locals go
    through and an executable's do not)."""
    with tempfile.TemporaryDirectory() as d:
        err = subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={d}/out", *cmd],
            check=True, capture_output=True, text=True,
            env=dict(os.environ, PYTHONHASHSEED="0")).stderr
        ann = subprocess.run(["callgrind_annotate", f"{d}/out"], check=True,
                             capture_output=True, text=True).stdout
    total = int(re.search(r"Collected : (\d+)", err).group(1))
    tls = re.search(r"^\s*([\d,]+) .*__tls_get_addr", ann, re.M)
    return total, int(tls.group(1).replace(",", "")) if tls else 0


def per_call(cmd_many, cmd_one, extra):
    """(total, __tls_get_addr) instructions per extra call: `cmd_many` makes `extra` more
    calls than `cmd_one`."""
    many, one = instructions(cmd_many), instructions(cmd_one)
    return ((many[0] - one[0]) / extra, (many[1] - one[1]) / extra)


def count(profile):
    """Instructions per call: eigen(), its Rust work, and the boundary alone."""
    exe = cargo_executable(["build", "-p", "nutate", "--example", "eigen_like_python"],
                           "eigen_like_python", profile)
    py = [sys.executable, "-c"]
    loop = "import nutate\nfor _ in range({}): nutate.eigen()"
    hook = "from nutate import _nutate\n_nutate._eigen_boundary({}, {!r})"
    python, python_tls = per_call(py + [loop.format(21)], py + [loop.format(1)], 20)
    rust, rust_tls = per_call([exe, "21"], [exe, "1"], 20)
    hook_calls = {c: per_call(py + [hook.format(201, c)], py + [hook.format(1, c)], 200)[0]
                  for c in ("result", "all", "dict")}
    boundary = hook_calls["result"]
    print(f"instructions per call (callgrind, profile {profile}):")
    print(f"  nutate.eigen():                {python:12.0f}  (__tls_get_addr {python_tls:9.0f})")
    print(f"  the same Rust work:            {rust:12.0f}  (__tls_get_addr {rust_tls:9.0f})")
    print(f"  difference:                    {python - rust:12.0f} "
          f"({(python - rust) / rust * 100:.2f} % of the Rust work)")
    print(f"  boundary alone (result + GIL): {boundary:12.0f}")
    print(f"  the same, every key converted: {hook_calls['all']:12.0f}")
    print(f"  one plain dict of every key:   {hook_calls['dict']:12.0f}  (eigen() before "
          f"the result class)")
    print(f"  thread-local look-ups:         {python_tls - rust_tls:12.0f}")
    print(f"  rest:                          {python - rust - boundary - python_tls + rust_tls:12.0f}")


def rust_samples(exe, seconds):
    """Per-iteration times (s) of one criterion run: one per sample (its mean)."""
    with tempfile.TemporaryDirectory() as home:
        env = dict(os.environ, CRITERION_HOME=home)
        subprocess.run(
            [exe, "--bench", "--exact", BENCH, "--warm-up-time", "1",
             "--measurement-time", str(seconds), "--sample-size", "20", "--noplot"],
            check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(os.path.join(home, BENCH, "new", "sample.json")) as f:
            s = json.load(f)
    return [t * 1e-9 / n for t, n in zip(s["times"], s["iters"])]


def python_samples(seconds, per_call):
    """Per-call times (s) of ``nutate.eigen()``: 20 batches filling about `seconds`."""
    number = max(1, round(seconds / 20 / per_call))
    return [t / number for t in timeit.repeat(nutate.eigen, number=number, repeat=20)]


def extension_samples(seconds, per_call):
    """Per-call times (s) of the same Rust work run inside the extension, no Python in the
    loop (the hook ``_nutate._eigen_work``, timed inside Rust): 20 samples filling about
    `seconds`."""
    number = max(1, round(seconds / 20 / per_call))
    return [_nutate._eigen_work(number) for _ in range(20)]


def boundary(k, repeats, convert, timer):
    """Per-call time (s) of the boundary work alone by `timer`, one estimate per repeat
    (`convert`: the hook's)."""
    out = []
    for _ in range(repeats):
        def best(n):
            return min(timeit.repeat(lambda: _nutate._eigen_boundary(n, convert), number=1,
                                     repeat=5, timer=timer))
        out.append((best(k + 1) - best(1)) / k)
    return out


def boundaries(k, repeats):
    """The boundary estimates of each hook variant, in wall and CPU time, interleaved (one
    estimate of each in turn) so that the load's drifts hit all alike."""
    kinds = [(c, t) for c in ("result", "all", "dict")
             for t in (time.perf_counter, time.process_time)]
    out = {kind: [] for kind in kinds}
    for _ in range(repeats):
        for c, t in kinds:
            out[(c, t)] += boundary(k, 1, c, t)
    return out


def us(x):
    return f"{x * 1e6:9.1f} µs"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--profile", default="dev",
                   help="cargo profile of the installed extension (dev, release, bench)")
    p.add_argument("--rounds", type=int, default=8)
    p.add_argument("--seconds", type=float, default=4.0,
                   help="measurement time per side and round (s)")
    p.add_argument("--cpu", type=int, default=1, help="core to pin to (-1: no pinning)")
    p.add_argument("--callgrind", action="store_true",
                   help="count instructions (valgrind) instead of timing")
    a = p.parse_args()
    if a.callgrind:
        return count(a.profile)
    if a.cpu >= 0:
        os.sched_setaffinity(0, {a.cpu})
    exe = cargo_executable(["bench", "-p", "nutate", "--bench", "api", "--no-run"], "api",
                           a.profile)
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"load average (1, 5, 15 min) at start: {load}")
    print(f"profile {a.profile}, cpu {a.cpu}, {a.rounds} rounds of {a.seconds} s per side")
    per_call = min(timeit.repeat(nutate.eigen, number=20, repeat=3)) / 20  # also warms up
    rust_all, py_all, ext_all, diffs, lib_diffs = [], [], [], [], []
    print("round   Rust median   Python median   difference   in the extension")
    for r in range(a.rounds):
        rs = rust_samples(exe, a.seconds)
        ps = python_samples(a.seconds, per_call)
        es = extension_samples(a.seconds, per_call)
        rust_all += rs
        py_all += ps
        ext_all += es
        d = statistics.median(ps) - statistics.median(rs)
        diffs.append(d)
        lib_diffs.append(statistics.median(es) - statistics.median(rs))
        print(f"{r:5d} {us(statistics.median(rs))} {us(statistics.median(ps))}   {us(d)}"
              f"   {us(statistics.median(es))}")
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"load average (1, 5, 15 min) at end: {load}")
    rm, pm = statistics.median(rust_all), statistics.median(py_all)
    print(f"Rust   (criterion samples, n = {len(rust_all)}): median {us(rm)}, "
          f"minimum {us(min(rust_all))}")
    print(f"Python (timeit batches,   n = {len(py_all)}): median {us(pm)}, "
          f"minimum {us(min(py_all))}")
    print(f"difference: of the medians {us(pm - rm)}, of the minimums "
          f"{us(min(py_all) - min(rust_all))}")
    q = statistics.quantiles(diffs, n=4) if len(diffs) >= 2 else [diffs[0]] * 3
    print(f"per-round differences: median {us(statistics.median(diffs))}, "
          f"quartiles [{us(q[0])}, {us(q[2])}], range [{us(min(diffs))}, {us(max(diffs))}]")
    em = statistics.median(ext_all)
    print(f"the Rust work inside the extension (n = {len(ext_all)}): median {us(em)}, "
          f"minimum {us(min(ext_all))}")
    print(f"  extension − executable: of the medians {us(em - rm)}, per-round median "
          f"{us(statistics.median(lib_diffs))}")
    print(f"  eigen() − extension (the boundary, same library): of the medians {us(pm - em)}")
    est = boundaries(2000, 7)
    print("boundary alone (k = 2000, 7 estimates each, interleaved): median [range]")
    names = {"result": "GIL release + result (eigen())",
             "all": "the same, every key converted",
             "dict": "one plain dict (eigen() before)"}
    for c in ("result", "all", "dict"):
        w, p = est[(c, time.perf_counter)], est[(c, time.process_time)]
        print(f"  {names[c]:32s} wall {us(statistics.median(w))} [{us(min(w))}, "
              f"{us(max(w))}]   CPU {us(statistics.median(p))} [{us(min(p))}, {us(max(p))}]")
    call = min(timeit.repeat(lambda: nutate.n_s_per_m_to_lbf_s_per_ft(1.0),
                             number=100_000, repeat=7)) / 100_000
    print(f"a call of a one-float PyO3 function (fixed cost of any call): {us(call)}")


if __name__ == "__main__":
    sys.exit(main())
