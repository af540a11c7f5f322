"""DTW peers of fetrans::dtw (30-dimensional random walks, full and a 10% Sakoe-Chiba band):
dtaidistance's C distance (cost only, no path: the fastest it offers), dtaidistance's warping path
(C matrix and back-tracking) and tslearn's dtw_path (numba; path and cost, like fetrans).
Prints one JSON object of figures in ms (median of repeats after a warm-up run).

    python bench/peers/dtw_peers.py --repeats 5
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from timing import median_seconds


def random_walk(frames, dims, rng):
    return np.cumsum(0.1 * rng.standard_normal((frames, dims)), axis=0)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()

    from dtaidistance import dtw_ndim
    import dtaidistance
    from tslearn.metrics import dtw_path
    import tslearn

    rng = np.random.default_rng(3)
    figures = []
    for n, m in [(600, 700), (2000, 2300)]:
        x, y = random_walk(n, 30, rng), random_walk(m, 30, rng)
        repeats = min(args.repeats, 3) if n > 1000 else args.repeats
        for band in (0.0, 0.1):
            radius = int(round(band * max(n, m))) if band else None
            suffix = f"dtw_{n}x{m}_" + ("band10" if band else "full")
            figures.append({"name": suffix, "peer": "dtaidistance (cost only)", "unit": "ms",
                            "value": 1e3 * median_seconds(lambda: dtw_ndim.distance_fast(x, y, window=radius),
                                               repeats, warmup=True)})
            figures.append({"name": suffix, "peer": "dtaidistance (path)", "unit": "ms",
                            "value": 1e3 * median_seconds(lambda: dtw_ndim.warping_path(
                                x, y, window=radius, use_c=True), repeats, warmup=True)})
            kw = {"global_constraint": "sakoe_chiba", "sakoe_chiba_radius": radius} if band else {}
            figures.append({"name": suffix, "peer": "tslearn (path)", "unit": "ms",
                            "value": 1e3 * median_seconds(lambda: dtw_path(x, y, **kw), repeats, warmup=True)})
    print(json.dumps({"peer": "dtw", "dtaidistance": dtaidistance.__version__,
                      "tslearn": tslearn.__version__, "figures": figures}))


if __name__ == "__main__":
    main()
