#!/usr/bin/python3
"""Side-by-side: SciPy's linkage and `cairn agglomerative` on the same CSV file, in the same run.

Usage (Debian's python3-scipy 1.10.1, not a pyenv interpreter; cairn from the release preset):
    /usr/bin/python3 bench/peers/linkage.py [--cairn build/release/bin/cairn] [--work /tmp/cairn_linkage_peer]
Writes 5 000 points in 16 dimensions (Gaussian blobs of several widths, 5 % uniform noise; numpy seed 1983) as
CSV, times scipy.cluster.hierarchy.linkage(points, method) (best of --repeats) for single, complete, average
and ward, runs `cairn agglomerative` on the same file (its JSON "seconds" is the dendrogram alone, without reading
the CSV; 1 and 2 threads), and compares the dendrograms: the merges (a, b, size) must be identical, and the
heights are compared bit for bit (the largest relative difference is printed). With --bench, also runs the
benchmark binary on the same file (its linkage_peer cases: CPU time of the whole process, every thread, and wall
time; the least of --repeats repetitions, as for SciPy) and compares its dendrograms too; SciPy's process CPU time is
measured alongside its wall time. On a loaded
machine quote the CPU-time ratios, with the script pinned (taskset -c 1) for the one-thread figure.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
import scipy
from scipy.cluster.hierarchy import linkage


def make_points(n=5000, d=16, seed=1983):
    rng = np.random.RandomState(seed)
    centres = rng.uniform(-10, 10, size=(10, d))
    spread = rng.choice([0.5, 1.0, 1.5, 2.0], size=10)
    which = rng.randint(0, 10, size=n)
    x = centres[which] + rng.normal(size=(n, d)) * spread[which, None]
    noise = rng.uniform(size=n) < 0.05
    x[noise] = rng.uniform(-12, 12, size=(noise.sum(), d))
    return x


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cairn", default="build/release/bin/cairn")
    parser.add_argument("--work", default="/tmp/cairn_linkage_peer")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--bench", default=None, help="cairn_bench_agglomerative, for CPU-time figures")
    parser.add_argument("--skip-cli", action="store_true", help="time SciPy and the benchmark binary only")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    path = os.path.join(args.work, "blobs_5000x16.csv")
    x = make_points()
    np.savetxt(path, x, delimiter=",", fmt="%.17g", header=",".join(f"x{k}" for k in range(x.shape[1])), comments="")
    x = np.loadtxt(path, delimiter=",", skiprows=1)
    print(f"SciPy {scipy.__version__}, numpy {np.__version__}; cairn: {args.cairn}; data {x.shape[0]} x {x.shape[1]}")
    print(f"{'linkage':9} {'scipy s':>9} {'cairn 1t s':>10} {'cairn 2t s':>10} {'x (1t)':>7} {'x (2t)':>7} "
          f"{'merges':>9} {'heights equal':>13} {'max rel diff':>12}")
    ok = True
    scipy_cpu = {}
    reference = {}
    for method in ["single", "complete", "average", "ward"]:
        best = float("inf")
        best_cpu = float("inf")
        for _ in range(args.repeats):
            start = time.perf_counter()
            start_cpu = time.process_time()
            z = linkage(x, method)
            best_cpu = min(best_cpu, time.process_time() - start_cpu)
            best = min(best, time.perf_counter() - start)
        scipy_cpu[method] = best_cpu
        reference[method] = z
        if args.skip_cli:
            continue
        dendrogram = os.path.join(args.work, f"dendrogram_{method}.csv")
        times = {}
        for threads in (1, 2):
            t = float("inf")
            for _ in range(args.repeats):
                out = subprocess.run([args.cairn, "agglomerative", "--input", path, "--linkage", method,
                                      "--clusters", "10", "--threads", str(threads), "--dendrogram", dendrogram],
                                     check=True, capture_output=True, text=True)
                t = min(t, json.loads(out.stdout)["seconds"])
            times[threads] = t
        ours = np.loadtxt(dendrogram, delimiter=",", skiprows=1)
        same_merges = np.array_equal(ours[:, [0, 1, 3]], z[:, [0, 1, 3]])
        equal = int(np.sum(ours[:, 2] == z[:, 2]))
        rel = float(np.max(np.abs(ours[:, 2] - z[:, 2]) / np.maximum(np.abs(z[:, 2]), 1e-300)))
        ok = ok and same_merges
        print(f"{method:9} {best:>9.4f} {times[1]:>10.4f} {times[2]:>10.4f} {best / times[1]:>7.1f} "
              f"{best / times[2]:>7.1f} {'identical' if same_merges else 'DIFFERENT':>9} "
              f"{equal:>6}/{len(z):<6} {rel:>12.2e}")
    if args.bench:
        out = subprocess.run([args.bench, "--benchmark_filter=linkage_peer", "--benchmark_format=json",
                              "--benchmark_min_time=0.5", f"--benchmark_repetitions={args.repeats}"],
                             check=True, capture_output=True, text=True, env=dict(os.environ, CAIRN_PEER_DIR=args.work))
        print(f"\nCPU time (the benchmark binary on the same file, least of {args.repeats} repetitions; SciPy's process "
              f"CPU time, least of {args.repeats} runs):")
        print(f"{'linkage':9} {'threads':>7} {'scipy cpu s':>11} {'cairn cpu s':>11} {'cairn wall s':>12} "
              f"{'x (cpu)':>8} {'merges':>9} {'heights equal':>13} {'max rel diff':>12}")
        methods = ["single", "complete", "average", "ward"]
        least = {}  # run name -> the repetition with the least CPU time
        for b in json.loads(out.stdout)["benchmarks"]:
            if b.get("run_type", "iteration") != "iteration":
                continue
            name = b.get("run_name", b["name"])
            if name not in least or b["cpu_time"] < least[name]["cpu_time"]:
                least[name] = b
        for b in least.values():
            method = methods[int(b["name"].split("linkage:")[1].split("/")[0])]
            threads = b["name"].split("threads:")[1].split("/")[0]
            scale = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[b["time_unit"]]
            z = reference[method]
            ours = np.loadtxt(os.path.join(args.work, f"dendrogram_{method}_bench.csv"), delimiter=",", skiprows=1)
            same_merges = np.array_equal(ours[:, [0, 1, 3]], z[:, [0, 1, 3]])
            equal = int(np.sum(ours[:, 2] == z[:, 2]))
            rel = float(np.max(np.abs(ours[:, 2] - z[:, 2]) / np.maximum(np.abs(z[:, 2]), 1e-300)))
            ok = ok and same_merges
            cpu = b["cpu_time"] * scale
            print(f"{method:9} {threads:>7} {scipy_cpu[method]:>11.4f} {cpu:>11.4f} {b['real_time'] * scale:>12.4f} "
                  f"{scipy_cpu[method] / cpu:>8.1f} {'identical' if same_merges else 'DIFFERENT':>9} "
                  f"{equal:>6}/{len(z):<6} {rel:>12.2e}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
