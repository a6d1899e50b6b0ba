#!/usr/bin/python3
"""scikit-learn's KMeans (lloyd and elkan) against cairn_bench_kmeans on the same data and the same initial centres.

    /usr/bin/python3 bench/peers/kmeans.py build/release/bench/cairn_bench_kmeans [--repeats 3]

Draws the benchmark's data with NumPy (100 000 x 16, 16 Gaussian blobs with sigma 1 and centres uniform in [-4, 4],
the initial centres 16 distinct data points; seeded), writes points.csv and centres.csv to a temporary folder, times
KMeans(init=centres, n_init=1, tol=0, max_iter=100) for algorithm lloyd and elkan (the best of --repeats runs, on the
threads scikit-learn uses by default, and on one thread through threadpoolctl when it is installed), then runs the
cairn benchmark with CAIRN_KMEANS_DATA pointing at the folder, so both read the same numbers, and prints one table:
each run's time, its ratio to the fastest scikit-learn run (algorithm and thread count), whether the labels are identical and the relative
difference of the inertia. Uses Debian's python3-sklearn (run with /usr/bin/python3).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import sklearn
from sklearn.cluster import KMeans

try:
    from threadpoolctl import threadpool_limits
except ImportError:  # pragma: no cover
    threadpool_limits = None


def make_data(seed=2010, n=100000, d=16, k=16):
    rng = np.random.RandomState(seed)
    blobs = rng.uniform(-4.0, 4.0, size=(k, d))
    which = rng.randint(0, k, size=n)
    x = blobs[which] + rng.normal(0.0, 1.0, size=(n, d))
    init = x[rng.choice(n, k, replace=False)]
    return x, init


def write_csv(path, m):
    np.savetxt(path, m, delimiter=",", fmt="%.17g")


def time_sklearn(x, init, algorithm, repeats, threads=None):
    best, model = float("inf"), None
    for _ in range(repeats):
        km = KMeans(n_clusters=len(init), init=init, n_init=1, tol=0.0, max_iter=100, algorithm=algorithm)
        start = time.perf_counter()
        if threads is None:
            km.fit(x)
        else:
            with threadpool_limits(limits=threads):
                km.fit(x)
        best = min(best, time.perf_counter() - start)
        model = km
    return best, model


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("bench", help="path of cairn_bench_kmeans (release build)")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    x, init = make_data()
    with tempfile.TemporaryDirectory() as folder:
        write_csv(os.path.join(folder, "points.csv"), x)
        write_csv(os.path.join(folder, "centres.csv"), init)
        x = np.loadtxt(os.path.join(folder, "points.csv"), delimiter=",")  # exactly the numbers cairn reads
        init = np.loadtxt(os.path.join(folder, "centres.csv"), delimiter=",")
        rows = []
        models = {}
        for algorithm in ("lloyd", "elkan"):
            seconds, model = time_sklearn(x, init, algorithm, args.repeats)
            models[algorithm] = model
            rows.append((f"scikit-learn {algorithm} (default threads)", seconds, model.labels_, model.inertia_,
                         model.n_iter_))
            if threadpool_limits is not None:
                seconds, model = time_sklearn(x, init, algorithm, args.repeats, threads=1)
                rows.append((f"scikit-learn {algorithm} (1 thread)", seconds, model.labels_, model.inertia_,
                             model.n_iter_))
        env = dict(os.environ, CAIRN_KMEANS_DATA=folder)
        out = subprocess.run([args.bench, "--benchmark_filter=double", f"--benchmark_repetitions={args.repeats}",
                              "--benchmark_format=json"], env=env, check=True, capture_output=True, text=True)
        report = json.loads(out.stdout)
        for algorithm in ("lloyd", "hamerly", "elkan"):
            labels = np.loadtxt(os.path.join(folder, f"cairn_{algorithm}_labels.csv"), dtype=np.int64)
            summary = np.loadtxt(os.path.join(folder, f"cairn_{algorithm}_summary.csv"), delimiter=",", skiprows=1)
            for threads in (1, 2):
                name = f"kmeans/{algorithm}/double/threads/{threads}/real_time"
                times = [b["real_time"] for b in report["benchmarks"] if b["run_name"] == name and
                         b.get("run_type") == "iteration"]
                rows.append((f"cairn {algorithm} ({threads} thread{'s' if threads > 1 else ''})", min(times) / 1e3,
                             labels, float(summary[0]), int(summary[1])))
    fastest_name, fastest = min(((r[0], r[1]) for r in rows if r[0].startswith("scikit-learn")), key=lambda r: r[1])
    sk = models["elkan"]
    print(f"# scikit-learn {sklearn.__version__}, NumPy {np.__version__}; 100000 x 16, k = 16, tol = 0, "
          f"max_iter = 100; best of {args.repeats}; ratios against the fastest scikit-learn run: {fastest_name}")
    print(f"{'run':40s} {'seconds':>9s} {'vs sklearn fastest':>19s} {'iterations':>10s} {'labels = elkan':>14s} "
          f"{'inertia rel. diff':>17s}")
    for name, seconds, labels, inertia, iterations in rows:
        same = bool(np.array_equal(np.asarray(labels), sk.labels_))
        rel = abs(inertia - sk.inertia_) / sk.inertia_
        print(f"{name:40s} {seconds:9.4f} {fastest / seconds:18.1f}x {iterations:10d} {str(same):>14s} {rel:17.2e}")


if __name__ == "__main__":
    sys.exit(main())
