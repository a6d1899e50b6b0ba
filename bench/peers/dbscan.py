#!/usr/bin/python3
"""Side-by-side: scikit-learn's DBSCAN and `cairn dbscan` on the same CSV files, in the same run.

Usage (Debian's python3-sklearn 1.2.1, not a pyenv interpreter; cairn from the release preset):
    taskset -c 1 /usr/bin/python3 bench/peers/dbscan.py [--cairn build/release/bin/cairn]
        [--bench build/release/bench/cairn_bench_dbscan] [--work /tmp/cairn_dbscan_peer]
Writes the data sets (20 000 points, d = 2 and d = 16: 12 Gaussian blobs of several widths plus 10 % uniform
noise, numpy seed 1996 + d) as CSV, times DBSCAN(eps, min_samples).fit on them (best of --repeats runs: wall
time and CPU time of the process), runs `cairn dbscan` on the same files (its JSON "seconds" is the clustering
alone, wall time, without reading the CSV; best of --repeats, 1 and 2 threads), checks that the labels are
identical, and prints the times and ratios. With --bench, also runs the benchmark binary on the same CSV files
(its dbscan_peer cases, CPU time of the whole process — every thread — and wall time, Google Benchmark's
repetitions) and checks its labels too: on a loaded machine the CPU-time ratio is the one to quote.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
import sklearn
from sklearn.cluster import DBSCAN

CASES = [  # name, d, eps, min_samples
    ("blobs_2d", 2, 0.3, 10),
    ("blobs_16d", 16, 3.0, 10),
]


def make_points(d, n=20000, seed=1996):
    """12 Gaussian blobs (standard deviations 0.5, 0.75, 1 or 1.5; centres uniform in [-L, L]^d, L = 30 for d = 2,
    10 above) and 10 % uniform noise in [-1.2 L, 1.2 L]^d."""
    rng = np.random.RandomState(seed + d)
    half = 30.0 if d == 2 else 10.0
    centres = rng.uniform(-half, half, size=(12, d))
    spread = rng.choice([0.5, 0.75, 1.0, 1.5], size=12)
    x = np.empty((n, d))
    noise = rng.uniform(size=n) < 0.1
    which = rng.randint(0, 12, size=n)
    x[~noise] = centres[which[~noise]] + rng.normal(size=((~noise).sum(), d)) * spread[which[~noise], None]
    x[noise] = rng.uniform(-1.2 * half, 1.2 * half, size=(noise.sum(), d))
    return x


def write_csv(path, x):
    np.savetxt(path, x, delimiter=",", fmt="%.17g", header=",".join(f"x{k}" for k in range(x.shape[1])), comments="")


def run_cairn(binary, path, eps, min_samples, threads, labels_path):
    out = subprocess.run([binary, "dbscan", "--input", path, "--eps", repr(eps), "--min-points", str(min_samples),
                          "--threads", str(threads), "--output", labels_path], check=True, capture_output=True,
                         text=True)
    return json.loads(out.stdout)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cairn", default="build/release/bin/cairn")
    parser.add_argument("--work", default="/tmp/cairn_dbscan_peer")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--bench", default=None, help="cairn_bench_dbscan, for CPU-time figures on the same data")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    print(f"scikit-learn {sklearn.__version__}, numpy {np.__version__}; cairn: {args.cairn}")
    print(f"{'data':10} {'n':>6} {'d':>3} {'eps':>5} {'minPts':>6} {'clusters':>8} {'noise':>6} "
          f"{'sklearn s':>10} {'cairn 1t s':>10} {'cairn 2t s':>10} {'x (1t)':>7} {'x (2t)':>7} labels")
    ok = True
    cpu = {}
    for name, d, eps, min_samples in CASES:
        x = make_points(d)
        path = os.path.join(args.work, name + ".csv")
        write_csv(path, x)
        x = np.loadtxt(path, delimiter=",", skiprows=1)  # exactly the values cairn reads
        best = float("inf")
        best_cpu = float("inf")
        for _ in range(args.repeats):
            start = time.perf_counter()
            start_cpu = time.process_time()
            model = DBSCAN(eps=eps, min_samples=min_samples).fit(x)
            best_cpu = min(best_cpu, time.process_time() - start_cpu)
            best = min(best, time.perf_counter() - start)
        reference = model.labels_
        cpu[name] = (best_cpu, reference)
        labels_path = os.path.join(args.work, name + "_labels.csv")
        times = {}
        same = True
        for threads in (1, 2):
            t = float("inf")
            for _ in range(args.repeats):
                summary = run_cairn(args.cairn, path, eps, min_samples, threads, labels_path)
                t = min(t, summary["seconds"])
                labels = np.loadtxt(labels_path, delimiter=",", skiprows=1, dtype=int)[:, 1]
                same = same and np.array_equal(labels, reference)
            times[threads] = t
        ok = ok and same
        clusters = len(set(reference) - {-1})
        noise = int(np.sum(reference == -1))
        print(f"{name:10} {len(x):>6} {d:>3} {eps:>5} {min_samples:>6} {clusters:>8} {noise:>6} {best:>10.4f} "
              f"{times[1]:>10.4f} {times[2]:>10.4f} {best / times[1]:>7.1f} {best / times[2]:>7.1f} "
              f"{'identical' if same else 'DIFFERENT'}")
    if args.bench:
        out = subprocess.run([args.bench, "--benchmark_filter=dbscan_peer", "--benchmark_format=json",
                              "--benchmark_min_time=1"], check=True, capture_output=True, text=True,
                             env=dict(os.environ, CAIRN_PEER_DIR=args.work))
        print(f"\nCPU time (the benchmark binary on the same files; scikit-learn's process CPU time above):")
        print(f"{'data':10} {'threads':>7} {'sklearn cpu s':>13} {'cairn cpu s':>11} {'cairn wall s':>12} "
              f"{'x (cpu)':>8} labels")
        for b in json.loads(out.stdout)["benchmarks"]:
            name = b["name"].split("/")[1]
            threads = b["name"].split("threads:")[1].split("/")[0]
            scale = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[b["time_unit"]]
            sk_cpu, reference = cpu[name]
            labels = np.loadtxt(os.path.join(args.work, name + "_bench_labels.csv"), delimiter=",", skiprows=1,
                                dtype=int)[:, 1]
            same = np.array_equal(labels, reference)
            ok = ok and same
            print(f"{name:10} {threads:>7} {sk_cpu:>13.4f} {b['cpu_time'] * scale:>11.4f} "
                  f"{b['real_time'] * scale:>12.4f} {sk_cpu / (b['cpu_time'] * scale):>8.1f} "
                  f"{'identical' if same else 'DIFFERENT'}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
