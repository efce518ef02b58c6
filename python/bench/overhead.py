"""Timings of the Python package, to set beside the criterion benches (benches/api.rs):

* the time of one ``nutate.eigen()`` call (embedded configuration, default solver), whose
  Rust work is ``python_baseline/eigen_default_config`` (``eigen_overhead.py`` measures the
  difference, the binding's overhead, robustly);
* one Monte Carlo run of N rigid samples (default 10⁵) on all cores.

Run after ``pip install ./python`` from the repository root:
``python python/bench/overhead.py [N]``. Prints numbers; asserts nothing.
"""

import os
import sys
import time
import timeit

import nutate

CD = "satellite.damper.damping_coefficient"


def per_call(stmt, number):
    """Best of 7 repeats of ``number`` calls, per call (s)."""
    return min(timeit.repeat(stmt, number=number, repeat=7)) / number


def main():
    samples = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"load average (1, 5, 15 min): {load}")
    nutate.eigen()  # warm up (first-touch allocations, the per-thread eigen workspace)
    t_eigen = per_call(nutate.eigen, 2000)
    t_noop = per_call(nutate.config_default, 2000)
    print(f"nutate.eigen(): {t_eigen * 1e6:.1f} µs per call")
    print(f"nutate.config_default(): {t_noop * 1e6:.1f} µs per call (dict of the configuration)")
    params = [
        {"key": CD, "distribution": "log_normal", "sigma": 1.0},
        {"key": "satellite.spin_rate", "distribution": "normal", "std": 0.3},
    ]
    start = time.perf_counter()
    mc = nutate.montecarlo(samples, 1, set={"montecarlo.parameters": params})
    wall = time.perf_counter() - start
    s = mc["summary"]
    print(
        f"nutate.montecarlo({samples}) rigid, {os.cpu_count()} cpus: {wall:.2f} s "
        f"({wall / samples * 1e6:.1f} µs per sample), P(unstable) = "
        f"{s['probability_unstable']:.5f} [{s['clopper_pearson']['lower']:.5f}, "
        f"{s['clopper_pearson']['upper']:.5f}]"
    )


if __name__ == "__main__":
    main()
