"""NumPy peer of the IOTRBM: the CD-k training step and the online generation loop, written
the way a researcher would from the paper and ../shared/docs/MODEL.md (vectorised over the
minibatch, float64 or float32). Prints one JSON object of figures (median of repeats).

    python bench/peers/numpy_iotrbm.py --hidden 3 100 200 --cd 1 10 --repeats 7
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from timing import median_seconds


def sigmoid(x):
    # Stable for large |x|: exp never overflows.
    out = np.empty_like(x)
    pos = x >= 0
    out[pos] = 1.0 / (1.0 + np.exp(-x[pos]))
    ex = np.exp(x[~pos])
    out[~pos] = ex / (1.0 + ex)
    return out


class Iotrbm:
    def __init__(self, n_out, n_in, n_hidden, out_order, in_order, rng, dtype):
        s = 0.01
        self.W = (s * rng.standard_normal((n_out, n_hidden))).astype(dtype)
        self.c = np.zeros(n_out, dtype)
        self.d = np.full(n_hidden, -1.0, dtype)
        self.C = (s * rng.standard_normal((n_out, out_order * n_out))).astype(dtype)
        self.P = (s * rng.standard_normal((n_out, in_order * n_in))).astype(dtype)
        self.D = (s * rng.standard_normal((n_hidden, out_order * n_out))).astype(dtype)
        self.Q = (s * rng.standard_normal((n_hidden, in_order * n_in))).astype(dtype)
        self.names = ["W", "c", "d", "C", "P", "D", "Q"]
        self.vel = {k: np.zeros_like(getattr(self, k)) for k in self.names}

    def cd_step(self, O, Xo, Xs, k, rng, lr=1e-3, lr_ar=1e-5, decay=0.025, momentum=0.7):
        B = O.shape[0]
        Ch = self.c + Xo @ self.C.T + Xs @ self.P.T
        Dh = self.d + Xo @ self.D.T + Xs @ self.Q.T
        Hpos = sigmoid(Dh + O @ self.W)
        Hs = (rng.random(Hpos.shape) < Hpos).astype(O.dtype)
        for step in range(k):
            Oneg = Ch + Hs @ self.W.T
            Hneg = sigmoid(Dh + Oneg @ self.W)
            if step + 1 < k:
                Hs = (rng.random(Hneg.shape) < Hneg).astype(O.dtype)
        dH = Hpos - Hneg
        dO = O - Oneg
        grads = {
            "W": (O.T @ Hpos - Oneg.T @ Hneg) / B,
            "c": dO.mean(0),
            "d": dH.mean(0),
            "C": dO.T @ Xo / B,
            "P": dO.T @ Xs / B,
            "D": dH.T @ Xo / B,
            "Q": dH.T @ Xs / B,
        }
        for name, g in grads.items():
            theta = getattr(self, name)
            rate = lr_ar if name in ("C", "P") else lr
            if name in ("W", "C", "P", "D", "Q"):
                g = g - decay * theta
            v = self.vel[name]
            v *= momentum
            v += rate * g
            theta += v

    def generate(self, S, O_init, out_order, in_order, rng, gibbs=30):
        T = S.shape[0]
        n_out = self.W.shape[0]
        O = np.zeros((T, n_out), S.dtype)
        O[:out_order] = O_init
        start = max(out_order, in_order - 1)
        for t in range(start, T):
            xo = O[t - out_order:t][::-1].reshape(-1)
            xs = S[t - in_order + 1:t + 1][::-1].reshape(-1)
            ch = self.c + self.C @ xo + self.P @ xs
            dh = self.d + self.D @ xo + self.Q @ xs
            v = O[t - 1] + 0.01 * rng.standard_normal(n_out)
            for _ in range(gibbs):
                p = sigmoid(dh + v @ self.W)
                h = (rng.random(p.shape) < p).astype(S.dtype)
                v = ch + self.W @ h
            p = sigmoid(dh + v @ self.W)
            O[t] = ch + self.W @ p
        return O

    def generate_batch(self, S, O_init, out_order, in_order, rng, gibbs=30):
        """generate() for B sequences at once, one matrix product per Gibbs step.
        S: B × T × Ns, O_init: B × out_order × No."""
        B, T, _ = S.shape
        n_out = self.W.shape[0]
        O = np.zeros((B, T, n_out), S.dtype)
        O[:, :out_order] = O_init
        start = max(out_order, in_order - 1)
        for t in range(start, T):
            xo = O[:, t - out_order:t][:, ::-1].reshape(B, -1)
            xs = S[:, t - in_order + 1:t + 1][:, ::-1].reshape(B, -1)
            ch = self.c + xo @ self.C.T + xs @ self.P.T
            dh = self.d + xo @ self.D.T + xs @ self.Q.T
            v = O[:, t - 1] + 0.01 * rng.standard_normal((B, n_out))
            for _ in range(gibbs):
                p = sigmoid(dh + v @ self.W)
                h = (rng.random(p.shape) < p).astype(S.dtype)
                v = ch + h @ self.W.T
            p = sigmoid(dh + v @ self.W)
            O[:, t] = ch + p @ self.W.T
        return O


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--hidden", type=int, nargs="+", default=[3, 100, 200])
    ap.add_argument("--cd", type=int, nargs="+", default=[1, 10])
    ap.add_argument("--dtype", default="float64", choices=["float64", "float32"])
    ap.add_argument("--dims", type=int, default=30, help="PCA dimensions on each side")
    ap.add_argument("--batch", type=int, default=100)
    ap.add_argument("--batches", type=int, default=200, help="minibatches per timed run")
    ap.add_argument("--gen-frames", type=int, default=2000)
    ap.add_argument("--gen-batch", type=int, default=100, help="sequences generated together")
    ap.add_argument("--gen-batch-frames", type=int, default=300)
    ap.add_argument("--gen-hidden", type=int, nargs="*", default=None,
                    help="hidden sizes whose generation is timed (default: all; none: skip)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--clock", default="wall", choices=["wall", "cpu"],
                    help="cpu: time by the process's CPU time (on a machine shared with other jobs)")
    args = ap.parse_args()
    clock = time.process_time if args.clock == "cpu" else time.perf_counter

    dtype = np.dtype(args.dtype)
    N, M, nd = 4, 6, args.dims
    rng = np.random.default_rng(0)
    O = rng.standard_normal((args.batch, nd)).astype(dtype)
    Xo = rng.standard_normal((args.batch, M * nd)).astype(dtype)
    Xs = rng.standard_normal((args.batch, N * nd)).astype(dtype)
    figures = []
    for nh in args.hidden:
        model = Iotrbm(nd, nd, nh, M, N, rng, dtype)
        for k in args.cd:
            def train():
                for _ in range(args.batches):
                    model.cd_step(O, Xo, Xs, k, rng)
            sec = median_seconds(train, args.repeats, clock)
            figures.append({"name": f"cd{k}_train_h{nh}", "unit": "frames/s",
                            "value": args.batch * args.batches / sec})
        if args.gen_hidden is not None and nh not in args.gen_hidden:
            continue
        S = rng.standard_normal((args.gen_frames, nd)).astype(dtype)
        sec = median_seconds(lambda: model.generate(S, S[:M], M, N, rng), max(1, args.repeats // 2), clock)
        figures.append({"name": f"generate_h{nh}", "unit": "frames/s",
                        "value": (args.gen_frames - M) / sec})
        B, T = args.gen_batch, args.gen_batch_frames
        SB = rng.standard_normal((B, T, nd)).astype(dtype)
        sec = median_seconds(lambda: model.generate_batch(SB, SB[:, :M], M, N, rng),
                             max(1, args.repeats // 2), clock)
        figures.append({"name": f"generate_batched{B}_h{nh}", "unit": "frames/s",
                        "value": B * (T - M) / sec})
    print(json.dumps({"peer": "numpy", "numpy": np.__version__, "dtype": args.dtype,
                      "figures": figures}))


if __name__ == "__main__":
    main()
