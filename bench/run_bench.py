"""Runs fetrans_bench and the Python peers in one go on this machine, then writes
bench/results/latest.json (the machine, the commit, every figure with its unit, peer, ratio and
target) and bench/results/summary.md (the same as a Markdown table), and prints the summary.

    python bench/run_bench.py --bench build/bench/bench/fetrans_bench [--repeats 5] [--clock cpu]

--clock cpu times fetrans_bench and the NumPy peer by their CPU time instead of the wall clock,
for a machine whose cores other jobs share; the DTW and C3D peers (wall clock only) and the
2-thread rows (CPU time says nothing of a speed-up) are then left out.

Ratios are fetrans's speed over the peer's (> 1: fetrans is faster): value / peer for rates,
peer / value for times. A peer that cannot be imported is reported as missing, not fatal.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results"
PEERS = ROOT / "bench" / "peers"

# Every peer runs on one thread, as fetrans does unless a figure says otherwise.
ONE_THREAD = {k: "1" for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                               "NUMBA_NUM_THREADS", "VECLIB_MAXIMUM_THREADS")}

# Targets of issue 11, by figure: (kind, number, text). Kinds: "min"/"max" bound the value;
# "ratio_min" bounds the ratio to the peer; "gemm_fraction" bounds GFLOP/s over the GEMM peak;
# "speedup_min" bounds the ratio to the one-thread figure.
TARGETS = {
    "cd1_train_h3_double": ("ratio_min", 10.0, ">= 10x NumPy"),
    "cd1_train_h3_float": ("ratio_min", 10.0, ">= 10x NumPy"),
    "cd10_train_h3_double": ("ratio_min", 10.0, ">= 10x NumPy"),
    "cd1_train_h100_double_gflops": ("gemm_fraction", 0.5, ">= 50% of GEMM peak"),
    "cd1_train_h100_float_gflops": ("gemm_fraction", 0.5, ">= 50% of GEMM peak"),
    "cd1_train_h100_double_t2": ("speedup_min", 1.7, ">= 1.7x over 1 thread"),
    "cd1_train_h100_double_t2_passive": ("speedup_min", 1.7, ">= 1.7x over 1 thread"),
    "generate_h100": ("min", 30000.0, ">= 30,000 frames/s"),
    "generate_batched100_h100": ("min", 200000.0, ">= 200,000 frames/s"),
    "generate_h100_float": ("min", 30000.0, ">= 30,000 frames/s"),
    "generate_batched100_h100_float": ("min", 200000.0, ">= 200,000 frames/s"),
    "stream_step_p99_h100": ("max", 0.05, "<= 0.05 ms"),
    "dtw_600x700_full": ("max", 5.0, "<= 5 ms"),
    "dtw_600x700_band10": ("max", 2.5, "<= 2.5 ms"),
    "dtw_2000x2300_full": ("max", 60.0, "<= 60 ms"),
    "dtw_2000x2300_band10": ("max", 25.0, "<= 25 ms"),
    "c3d_read_60x36000": ("max", 100.0, "<= 100 ms"),
    "c3d_write_60x36000": ("max", 150.0, "<= 150 ms"),
    "stabilise_60x36000": ("max", 50.0, "<= 50 ms"),
}
# The C3D figures also have a ratio target.
RATIO_TARGETS = {"c3d_read_60x36000": 7.0, "c3d_write_60x36000": 7.0}


def run_json(cmd, env=None, label="", unset=()):
    """Runs a command that prints one JSON object; returns it, or None (with the reason).
    env: variables to set; unset: variables to remove from this process's environment."""
    print(f"[bench] {label or cmd[0]}", file=sys.stderr, flush=True)
    full_env = {k: v for k, v in os.environ.items() if k not in unset}
    full_env.update(env or {})
    proc = subprocess.run(cmd, capture_output=True, text=True, env=full_env)
    if proc.returncode != 0:
        return None, (proc.stderr.strip().splitlines() or ["exit %d" % proc.returncode])[-1]
    return json.loads(proc.stdout), None


def machine():
    model, simd = "unknown", []
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name") and model == "unknown":
                model = line.split(":", 1)[1].strip()
            elif line.startswith("flags") and not simd:
                flags = set(line.split(":", 1)[1].split())
                simd = [f for f in ("sse4_2", "avx", "avx2", "fma", "avx512f") if f in flags]
    except OSError:
        pass

    def git(*args):
        try:
            return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True,
                                  text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return "unknown"

    mem_gib = None
    try:
        kb = next(int(l.split()[1]) for l in Path("/proc/meminfo").read_text().splitlines()
                  if l.startswith("MemTotal"))
        mem_gib = round(kb / 2**20, 1)
    except (OSError, StopIteration):
        pass
    return {
        "cpu": model,
        "simd": simd,
        "cores": os.cpu_count(),
        "memory_gib": mem_gib,
        "os": platform.platform(),
        "python": platform.python_version(),
        "commit": git("rev-parse", "HEAD"),
        "commit_dirty": bool(git("status", "--porcelain", "--untracked-files=no")),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "load_average_start": list(os.getloadavg()),
    }


def speed_ratio(unit, value, peer_value):
    if not peer_value or not value:
        return None
    return value / peer_value if unit.endswith("/s") else peer_value / value


def evaluate(rows, by_name):
    """Adds target, met (True/False/None) to each row."""
    peak = {s: by_name.get(f"gemm_peak_{s}", {}).get("value") for s in ("double", "float")}
    for r in rows:
        name = r["name"]
        target = TARGETS.get(name)
        if r.get("peer") and name in RATIO_TARGETS:
            need = RATIO_TARGETS[name]
            r["target"] = f"{TARGETS[name][2]}, >= {need:g}x peer"
            bound_ok = r["value"] <= TARGETS[name][1]
            r["met"] = bound_ok and r["ratio"] is not None and r["ratio"] >= need
            continue
        if target is None:
            r["target"], r["met"] = "", None
            continue
        kind, number, text = target
        r["target"] = text
        if kind == "min":
            r["met"] = r["value"] >= number
        elif kind == "max":
            r["met"] = r["value"] <= number
        elif kind == "ratio_min":
            r["met"] = None if r["ratio"] is None else r["ratio"] >= number
        elif kind == "speedup_min":
            r["met"] = None if r["ratio"] is None else r["ratio"] >= number
        elif kind == "gemm_fraction":
            # The peak timed in turns with the figure, else the one of the GEMM rows.
            p = r.get("gemm_peak_gflops") or peak["float" if "float" in name else "double"]
            r["gemm_peak_gflops"] = p
            r["ratio"] = r["value"] / p if p else None
            r["ratio_meaning"] = "fraction of the GEMM peak"
            r["met"] = None if r["ratio"] is None else r["ratio"] >= number


def build_rows(ours, numpy64, numpy32, dtw_peers, c3d_peers):
    by_name = {f["name"]: f for f in ours}
    rows = []

    def add(f, peer=None, peer_name="", peer_value=None, ratio=None, note=""):
        rows.append({"name": f["name"], "unit": f["unit"], "value": f["value"],
                     "peer": peer_name if peer is not None or peer_value is not None else "",
                     "peer_value": peer_value,
                     "ratio": ratio if ratio is not None else
                     speed_ratio(f["unit"], f["value"], peer_value), "note": note})

    np64 = {f["name"]: f["value"] for f in (numpy64 or {}).get("figures", [])}
    np32 = {f["name"]: f["value"] for f in (numpy32 or {}).get("figures", [])}
    for f in ours:
        name = f["name"]
        if name.startswith("gemm_peak"):
            add(f, note="Eigen 512x512 GEMM, one thread")
        elif name.startswith("cd") and "_t2" in name:
            one = f.get("one_thread_value") or (by_name.get(name.split("_t2")[0]) or {}).get("value")
            add(f, peer_name="fetrans, 1 thread", peer_value=one,
                note="OpenMP 1 -> 2 threads" +
                (", OMP_WAIT_POLICY=passive" if name.endswith("_passive") else ""))
            rows[-1]["peer"] = "fetrans, 1 thread"
        elif name.startswith("cd"):
            base, scalar = name.rsplit("_", 1)
            table = np64 if scalar == "double" else np32
            pv = table.get(base)
            add(f, peer=pv, peer_name="NumPy " + ("float64" if scalar == "double" else "float32"),
                peer_value=pv, note="FLOPs/frame %d" % f["flops_per_frame"])
            rows.append({"name": name + "_gflops", "unit": "GFLOP/s", "value": f["gflops"],
                         "peer": "", "peer_value": None, "ratio": None,
                         "gemm_peak_gflops": f.get("gemm_peak_gflops"),
                         "note": "FLOPs/frame %d" % f["flops_per_frame"]})
        elif name.startswith("generate"):
            table, dtype = (np32, "float32") if name.endswith("_float") else (np64, "float64")
            pv = table.get(name.removesuffix("_float"))
            add(f, peer=pv, peer_name="NumPy " + dtype, peer_value=pv,
                note="FLOPs/frame %d" % f["flops_per_frame"])
            rows.append({"name": name + "_gflops", "unit": "GFLOP/s", "value": f["gflops"],
                         "peer": "", "peer_value": None, "ratio": None,
                         "note": "FLOPs/frame %d" % f["flops_per_frame"]})
        elif name.startswith("stream_step"):
            add(f, note="GeneratorStream::step latency")
        elif name.startswith("dtw"):
            peers = [p for p in (dtw_peers or {}).get("figures", []) if p["name"] == name]
            if not peers:
                add(f)
            for p in peers:
                add(f, peer=p["value"], peer_name=p["peer"], peer_value=p["value"],
                    note="fetrans computes the path")
        elif name.startswith("c3d"):
            peers = [p for p in (c3d_peers or {}).get("figures", []) if p["name"] == name]
            if not peers:
                add(f)
            for p in peers:
                add(f, peer=p["value"], peer_name=p["peer"], peer_value=p["value"])
        else:
            add(f)
    evaluate(rows, by_name)
    return rows


def fmt(x, unit=""):
    if x is None:
        return "–"
    if unit.endswith("/s") and x >= 1000:
        return f"{x:,.0f}"
    return f"{x:.3g}" if abs(x) < 100 else f"{x:,.0f}"


def feasibility_notes(ours, rows):
    """For the speed targets of figures with a FLOP count (training relative to NumPy,
    generation in frames/s): the GFLOP/s they need (FLOPs per frame times the frame rate),
    against the one-thread GEMM peak measured here."""
    peak = {f["name"]: f["value"] for f in ours if f["name"].startswith("gemm_peak")}
    flops = {f["name"]: f["flops_per_frame"] for f in ours if "flops_per_frame" in f}
    notes = []
    for r in rows:
        kind, number, text = TARGETS.get(r["name"], ("", 0, ""))
        if r["name"] not in flops or kind not in ("ratio_min", "min"):
            continue
        if kind == "ratio_min" and not r["peer_value"]:
            continue
        rate = number * r["peer_value"] if kind == "ratio_min" else number
        need = rate * flops[r["name"]] * 1e-9
        p = peak.get("gemm_peak_" + ("float" if r["name"].endswith("float") else "double"))
        if p and need > p:
            target = f"{number:g}x NumPy" if kind == "ratio_min" else text
            notes.append(f"{r['name']}: {target} would take {need:.0f} GFLOP/s "
                         f"({flops[r['name']]:,.0f} FLOPs/frame), above the one-thread GEMM peak "
                         f"of {p:.0f} GFLOP/s measured here: out of reach on one thread at these "
                         "shapes, however the step is written.")
    return notes


def summary_markdown(info, rows, missing):
    m = info["machine"]
    lines = [
        "# fetrans benchmarks",
        "",
        f"Machine: {m['cpu']} ({', '.join(m['simd'])}), {m['cores']} cores, "
        f"{m['memory_gib']} GiB; commit "
        f"`{m['commit'][:12]}`{' (with uncommitted changes)' if m['commit_dirty'] else ''}; "
        f"{m['date']}.",
        f"Load average at the start {', '.join(f'{x:.2f}' for x in m['load_average_start'])}, "
        f"at the end {', '.join(f'{x:.2f}' for x in m['load_average_end'])}"
        + (": **the machine was shared and loaded while these figures were taken** (other jobs "
           "on its cores), so they are noisy and the 2-thread figure especially so."
           if m["load_average_start"][0] > 0.5 * m["cores"] else
           " (the benchmarks' own load included).")
        + " A virtual machine's speed also drifts with its host's other guests: figures that "
        "are compared with each other are timed in turns (see the notes).",
        "",
        f"Medians of {info['repeats']} runs after a warm-up, one thread unless said, timed by "
        + ("the process's CPU time (fetrans and NumPy; the stream_step latencies by the wall clock). "
           if info["clock"] == "cpu" else "the wall clock. ")
        + "Ratio: how "
        "many times faster fetrans is than the peer (for GFLOP/s rows: the fraction of the "
        "one-thread GEMM peak).",
        "",
        "| figure | fetrans | peer | peer value | ratio | target | met? |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        met = {True: "yes", False: "**no**", None: "–"}[r["met"]]
        ratio = "–" if r["ratio"] is None else f"{r['ratio']:.2f}"
        lines.append(f"| {r['name']} | {fmt(r['value'], r['unit'])} {r['unit']} | "
                     f"{r['peer'] or '–'} | {fmt(r['peer_value'], r['unit'])} | {ratio} | "
                     f"{r['target'] or '–'} | {met} |")
    missed = [r["name"] for r in rows if r["met"] is False]
    lines += ["", f"Targets missed: {', '.join(sorted(set(missed))) if missed else 'none'}.", ""]
    lines += ["Notes:"]
    lines += [f"- {n}" for n in feasibility_notes(info["raw"]["fetrans"]["figures"], rows)]
    lines += [
              "- PyTorch is not measured: PyPI's torch wheel brings the CUDA libraries "
              "(gigabytes) and the CPU-only wheel is not on PyPI.",
              "- The NumPy training peer repeats one fixed minibatch (no gathering of history "
              "rows, no history noise); fetrans trains whole epochs through CdTrainer::train "
              "(shuffling, gathering, Philox random numbers, history noise included).",
              "- dtaidistance (cost only) computes no path; fetrans and the (path) peers do.",
              "- Timed in turns: each one-thread training figure with the GEMM peak its "
              "GFLOP/s row is a fraction of, each _t2 row with its one-thread peer (the host's "
              "other virtual machines make this machine's speed drift between runs).",
              "- _t2 rows: one OpenMP region per minibatch of 100 frames (its chunks, then the "
              "update in fixed column jobs). libgomp's default wait policy spins; the _passive "
              "row repeats it with OMP_WAIT_POLICY=passive (what ./run sets), whose sleeping "
              "threads are woken twice per minibatch.",
              "- Not measured yet: PyTorch, more than 2 threads, the scaling "
              "of training from 10k to 1M frames and its peak memory, the end-to-end evaluation."]
    for what, why in missing:
        lines.append(f"- {what} did not run: {why}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--bench", required=True, help="the fetrans_bench executable")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--clock", default="wall", choices=["wall", "cpu"])
    args = ap.parse_args()
    clock = ["--clock", args.clock]

    info = {"machine": machine(), "repeats": args.repeats, "clock": args.clock,
            "ratio_definition": "fetrans's speed over the peer's (> 1: fetrans faster); for "
                                "GFLOP/s rows the fraction of the one-thread GEMM peak; for _t2 "
                                "rows the speedup over one thread"}
    missing = []
    with tempfile.TemporaryDirectory(prefix="fetrans-bench-") as work:
        # libgomp's default wait policy (./run exports OMP_WAIT_POLICY=passive): the _t2 row.
        ours, err = run_json([args.bench, "--repeats", str(args.repeats), "--workdir", work,
                              *clock], label="fetrans_bench", unset=("OMP_WAIT_POLICY",))
        if ours is None:
            sys.exit(f"[bench] fetrans_bench failed: {err}")
        # Under load, OpenMP threads that spin while they wait (libgomp's default) steal the
        # cores they wait for: the 2-thread figure again with waiting threads that sleep.
        passive = None
        if args.clock == "cpu":
            ours["figures"] = [f for f in ours["figures"] if f.get("threads", 1) == 1]
        else:
            passive, err = run_json([args.bench, "--repeats", str(args.repeats), "--only", "omp"],
                                    {"OMP_WAIT_POLICY": "passive"},
                                    "fetrans_bench, OMP_WAIT_POLICY=passive")
        if passive:
            for f in passive["figures"]:
                f["name"] += "_passive"
                ours["figures"].append(f)
        py = sys.executable
        common = ["--batches", "100", "--repeats", str(args.repeats), *clock]
        numpy64, err = run_json([py, str(PEERS / "numpy_iotrbm.py"), *common, "--hidden", "3",
                                 "100", "200", "--cd", "1", "10", "--gen-hidden", "100"],
                                ONE_THREAD, "NumPy peer (float64)")
        if err:
            missing.append(("NumPy peer (float64)", err))
        numpy32, err = run_json([py, str(PEERS / "numpy_iotrbm.py"), *common, "--hidden", "3",
                                 "100", "--cd", "1", "--dtype", "float32", "--gen-hidden", "100"],
                                ONE_THREAD, "NumPy peer (float32)")
        if err:
            missing.append(("NumPy peer (float32)", err))
        dtw_peers = c3d_peers = None
        if args.clock == "cpu":
            missing.append(("DTW and C3D peers", "they time by the wall clock, not comparable "
                            "with --clock cpu"))
        else:
            dtw_peers, err = run_json([py, str(PEERS / "dtw_peers.py"), "--repeats",
                                       str(args.repeats)], ONE_THREAD, "DTW peers")
            if err:
                missing.append(("DTW peers (dtaidistance, tslearn)", err))
            c3d_peers, err = run_json([py, str(PEERS / "c3d_peer.py"), "--repeats",
                                       str(min(args.repeats, 3)), "--workdir", work,
                                       "--fetrans-file", str(Path(work) / "fetrans_take.c3d")],
                                      ONE_THREAD, "ezc3d peer")
            if err:
                missing.append(("ezc3d peer", err))
    info["machine"]["load_average_end"] = list(os.getloadavg())
    info["versions"] = {k: v for src in (numpy64, dtw_peers, c3d_peers) if src
                        for k, v in src.items() if k not in ("figures", "peer", "dtype")}
    rows = build_rows(ours["figures"], numpy64, numpy32, dtw_peers, c3d_peers)
    info["figures"] = rows
    info["raw"] = {"fetrans": ours, "numpy_float64": numpy64, "numpy_float32": numpy32,
                   "dtw": dtw_peers, "c3d": c3d_peers}
    info["missing"] = [{"what": w, "why": y} for w, y in missing]

    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "latest.json").write_text(json.dumps(info, indent=1) + "\n")
    md = summary_markdown(info, rows, missing)
    (RESULTS / "summary.md").write_text(md)
    print(md)


if __name__ == "__main__":
    main()
