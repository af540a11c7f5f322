"""ezc3d peer of fetrans's C3D reader and writer: a 60-marker × 36,000-frame take, float storage.
Times ezc3d writing the take and reading it back, and ezc3d reading the file fetrans wrote
(--fetrans-file). Prints one JSON object of figures in ms (median of repeats after a warm-up).

    python bench/peers/c3d_peer.py --workdir /tmp --fetrans-file /tmp/fetrans_take.c3d
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

from timing import median_seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--workdir", default="/tmp")
    ap.add_argument("--fetrans-file", help="a C3D file written by fetrans_bench, read by ezc3d")
    ap.add_argument("--markers", type=int, default=60)
    ap.add_argument("--frames", type=int, default=36000)
    args = ap.parse_args()

    import ezc3d

    rng = np.random.default_rng(5)
    points = np.ones((4, args.markers, args.frames))
    points[:3] = 1000.0 + 50.0 * rng.standard_normal((3, args.markers, args.frames))
    path = os.path.join(args.workdir, "ezc3d_take.c3d")

    def write():
        c = ezc3d.c3d()
        c["parameters"]["POINT"]["RATE"]["value"] = [100.0]
        c["parameters"]["POINT"]["LABELS"]["value"] = tuple(f"M{k}" for k in range(args.markers))
        c["data"]["points"] = points
        c.write(path)

    figures = [{"name": f"c3d_write_{args.markers}x{args.frames}", "peer": "ezc3d", "unit": "ms",
                "value": 1e3 * median_seconds(write, args.repeats, warmup=True)},
               {"name": f"c3d_read_{args.markers}x{args.frames}", "peer": "ezc3d", "unit": "ms",
                "value": 1e3 * median_seconds(lambda: ezc3d.c3d(path), args.repeats, warmup=True)}]
    if args.fetrans_file:
        figures.append({"name": f"c3d_read_{args.markers}x{args.frames}",
                        "peer": "ezc3d (fetrans's file)", "unit": "ms",
                        "value": 1e3 * median_seconds(lambda: ezc3d.c3d(args.fetrans_file), args.repeats,
                                                            warmup=True)})
    print(json.dumps({"peer": "ezc3d", "ezc3d": getattr(ezc3d, "__version__", "unknown"),
                      "figures": figures}))


if __name__ == "__main__":
    main()
