#!/usr/bin/env python3
"""Side-by-side timing of nutate-eigen and numpy.linalg on the satellite state matrices.

    cargo build --release --example eigen_compare
    target/release/examples/eigen_compare export target/eigen-matrices
    OPENBLAS_NUM_THREADS=1 python3 benches/compare_numpy.py target/eigen-matrices [ROUNDS]

For each exported matrix and each of ROUNDS rounds (default 3), this times
numpy.linalg.eigvals and numpy.linalg.eig, then runs `eigen_compare time DIR LABEL` for
nutate-eigen's and faer's times on the same matrix right after, so that both sides see the
same machine load. Each time is the median over 7 repeats of the mean of a batch lasting
>= 0.2 s; the table shows the median over the rounds, and ratio = nutate / numpy (below 1:
nutate is faster). Columns:

- eigvals: Workspace::eigenvalues vs numpy.linalg.eigvals; "unsplit": the same without the
  split into irreducible diagonal blocks (Options::split_blocks = false), the whole matrix
  at once as numpy solves it;
- eig: Workspace::eigenpairs (this crate's Schur vectors) vs numpy.linalg.eig;
- auto eig: the solver the crate's decision table picks for all eigenpairs (this crate up to
  n = 100 and where the matrix splits into unlinked blocks of at most that order, faer
  otherwise), without the residual check;
- selected: eigenvalues plus the vectors of the three slowest oscillatory modes;
- |dλ|/‖A‖: largest distance between nutate's and numpy's eigenvalues after matching,
  relative to ‖A‖_F (a few 1e-16 for these well-conditioned modes).

OpenBLAS must run on one thread (OPENBLAS_NUM_THREADS=1, checked with threadpoolctl when it
is installed). Where OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE are set for an old OpenBLAS, unset
both for this command only, so that numpy runs its proper kernel.
"""

import json
import os
import subprocess
import sys
import time

import numpy as np

BIN = os.environ.get("EIGEN_COMPARE_BIN", "target/release/examples/eigen_compare")


def median_time(f):
    t0 = time.perf_counter()
    f()
    once = max(time.perf_counter() - t0, 1e-7)
    batch = max(1, int(np.ceil(0.2 / once)))
    runs = []
    for _ in range(7):
        t = time.perf_counter()
        for _ in range(batch):
            f()
        runs.append((time.perf_counter() - t) / batch)
    return float(np.median(runs))


def matched_distance(x, y):
    """Largest distance from each of x to the nearest unused of y (greedy)."""
    y = list(y)
    worst = 0.0
    for v in x:
        d = [abs(v - w) for w in y]
        k = int(np.argmin(d))
        worst = max(worst, d[k])
        y.pop(k)
    return worst


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "target/eigen-matrices"
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    if os.environ.get("OPENBLAS_NUM_THREADS") != "1":
        sys.exit("set OPENBLAS_NUM_THREADS=1 (single-threaded LAPACK, as the targets are stated)")
    try:
        import threadpoolctl

        for info in threadpoolctl.threadpool_info():
            print(f"# {info.get('internal_api')} {info.get('version')} "
                  f"kernel {info.get('architecture')} threads {info.get('num_threads')}")
    except ImportError:
        print("# threadpoolctl not installed: thread count not verified")
    print(f"# numpy {np.__version__}; {rounds} rounds; load average {os.getloadavg()[0]:.2f} at start")
    with open(os.path.join(out, "matrices.json")) as f:
        mats = json.load(f)
    hdr = ("label", "n", "nutate eigvals", "numpy eigvals", "ratio", "unsplit", "ratio",
           "nutate eig", "numpy eig",
           "ratio", "auto eig", "ratio", "selected", "|dλ|/‖A‖")
    print("| " + " | ".join(hdr) + " |")
    print("|---|" + "---:|" * (len(hdr) - 1))
    for m in mats:
        n = m["n"]
        a = np.array(m["data"], dtype=float).reshape(n, n)
        tv, te, ours = [], [], []
        for _ in range(rounds):
            tv.append(median_time(lambda: np.linalg.eigvals(a)))
            te.append(median_time(lambda: np.linalg.eig(a)))
            res = subprocess.run([BIN, "time", out, m["label"]], capture_output=True, text=True, check=True)
            ours.append(json.loads(res.stdout))
        med = lambda key: float(np.median([o[key] for o in ours]))
        nv, ne, ns = med("eigenvalues"), med("eigenpairs"), med("selected")
        nw = med("eigenvalues_whole")
        auto = ne if ours[0]["auto_solver"] == "Nutate" else med("faer_eigen")
        pv, pe = float(np.median(tv)), float(np.median(te))
        mine = np.array(m["values_re"]) + 1j * np.array(m["values_im"])
        d = matched_distance(mine, np.linalg.eigvals(a)) / np.linalg.norm(a)
        us = lambda t: f"{t * 1e6:.1f} µs"
        print(f"| {m['label']} | {n} | {us(nv)} | {us(pv)} | {nv / pv:.2f} | {us(nw)} | {nw / pv:.2f} | "
              f"{us(ne)} | {us(pe)} | "
              f"{ne / pe:.2f} | {us(auto)} | {auto / pe:.2f} | {us(ns)} | {d:.1e} |", flush=True)
    print(f"# load average {os.getloadavg()[0]:.2f} at end")


if __name__ == "__main__":
    main()
