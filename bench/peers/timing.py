"""The one timing helper of the benchmark peers: the median of repeated runs of a callable."""

from __future__ import annotations

import time

import numpy as np


def median_seconds(fn, repeats, clock=time.perf_counter, warmup=False):
    """Median over `repeats` timed calls of fn(), by `clock` (perf_counter: wall; process_time:
    this process's CPU time), after one untimed call when `warmup` (caches, numba compiling)."""
    if warmup:
        fn()
    times = []
    for _ in range(repeats):
        t0 = clock()
        fn()
        times.append(clock() - t0)
    return float(np.median(times))
