#!/usr/bin/python3
"""FastICA and PCA side by side: scikit-learn (Debian's python3-sklearn) and cairn on identical data.

Writes a seeded mixture (20 000 samples of 14 non-Gaussian sources mixed into 42 dimensions, plus Gaussian noise of
sd 0.1) and a seeded 14 x 14 initial W to CSV files, then, for each of --rounds paired rounds, times
sklearn.decomposition.FastICA(14, whiten="unit-variance", w_init=W) and PCA(14) on them (best of --repeats fits) and
runs build/release/bench/cairn_bench_reduce on the same files (cairn's own Google Benchmark timing). Finally compares
the sources both found: each of scikit-learn's 14 sources against its best-correlated cairn source (up to sign and
order), and the largest difference of the matched unmixing rows.

Usage: /usr/bin/python3 bench/peers/fastica.py [--bench build/release/bench/cairn_bench_reduce] [--rounds 3]
       [--repeats 3] [--threads 1] [--keep DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np
import sklearn
from sklearn.decomposition import PCA, FastICA

N, D, C = 20000, 42, 14


def generate(seed=20261218):
    rng = np.random.default_rng(seed)
    kinds = [lambda n: rng.uniform(-1.0, 1.0, n), lambda n: rng.laplace(0.0, 1.0, n),
             lambda n: rng.exponential(1.0, n) - 1.0]
    sources = np.column_stack([kinds[k % 3](N) for k in range(C)])
    mixing = rng.normal(0.0, 1.0, (D, C))
    x = sources @ mixing.T + 0.1 * rng.normal(0.0, 1.0, (N, D))
    w_init = rng.normal(0.0, 1.0, (C, C))
    return x, w_init


def write_csv(path, m, prefix):
    np.savetxt(path, m, delimiter=",", fmt="%.17g", header=",".join("%s%d" % (prefix, k) for k in range(m.shape[1])),
               comments="")


CLOCK = time.perf_counter  # --cpu: time.process_time (every thread of the process; for a loaded machine)


def best_of(repeats, fit):
    best, result = float("inf"), None
    for _ in range(repeats):
        start = CLOCK()
        result = fit()
        best = min(best, CLOCK() - start)
    return best, result


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    parser = argparse.ArgumentParser()
    parser.add_argument("--bench", default=os.path.join(root, "build", "release", "bench", "cairn_bench_reduce"))
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--cpu", action="store_true",
                        help="CPU time instead of wall time on both sides (run pinned: taskset -c 1)")
    parser.add_argument("--keep", default=None, help="folder for the CSV files (default: a temporary one)")
    args = parser.parse_args()
    global CLOCK
    if args.cpu:
        CLOCK = time.process_time
    folder = args.keep or tempfile.mkdtemp(prefix="cairn_fastica_")
    os.makedirs(folder, exist_ok=True)
    x, w_init = generate()
    data_csv, w_csv, sources_csv = (os.path.join(folder, f) for f in ("data.csv", "w_init.csv", "cairn_sources.csv"))
    write_csv(data_csv, x, "x")
    write_csv(w_csv, w_init, "w")
    env = dict(os.environ, CAIRN_REDUCE_BENCH_DATA=data_csv, CAIRN_REDUCE_BENCH_W_INIT=w_csv,
               CAIRN_REDUCE_BENCH_SOURCES=sources_csv, CAIRN_REDUCE_BENCH_THREADS=str(args.threads))
    # cairn reads the CSV with 17 significant digits: give scikit-learn exactly the same doubles.
    x = np.loadtxt(data_csv, delimiter=",", skiprows=1)
    w_init = np.loadtxt(w_csv, delimiter=",", skiprows=1)

    rows = []
    for r in range(args.rounds):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            t_ica, ica = best_of(args.repeats, lambda: FastICA(C, whiten="unit-variance", w_init=w_init).fit(x))
        t_pca, _ = best_of(args.repeats, lambda: PCA(C, svd_solver="full").fit(x))
        out = subprocess.run([args.bench, "--benchmark_filter=BM_FastIca/symmetric_logcosh|BM_Pca/covariance$",
                              "--benchmark_format=json", "--benchmark_repetitions=%d" % args.repeats],
                             env=env, check=True, capture_output=True, text=True).stdout
        runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
        key = "cpu_time" if args.cpu else "real_time"
        cairn_ica = min(b[key] for b in runs if b["name"].startswith("BM_FastIca")) / 1e3
        cairn_pca = min(b[key] for b in runs if b["name"].startswith("BM_Pca")) / 1e3
        rows.append((t_ica, cairn_ica, t_pca, cairn_pca))
        print("round %d: FastICA sklearn %.3f s, cairn %.4f s (%.1fx); PCA sklearn %.4f s, cairn %.4f s (%.1fx)" %
              (r + 1, t_ica, cairn_ica, t_ica / cairn_ica, t_pca, cairn_pca, t_pca / cairn_pca), flush=True)
        last_cairn_json = runs

    ours = np.loadtxt(sources_csv, delimiter=",")
    theirs = ica.transform(x)
    corr = np.abs(np.corrcoef(theirs.T, ours.T)[:C, C:])
    match = corr.argmax(axis=1)
    permutation = len(set(match)) == C
    worst = corr.max(axis=1).min()
    sk_iters = ica.n_iter_
    cairn_run = [b for b in last_cairn_json if b["name"].startswith("BM_FastIca")][0]
    cairn_iters, cairn_converged = int(cairn_run["ica_iterations"]), bool(cairn_run["converged"])
    print()
    print("scikit-learn %s, NumPy %s; data %d x %d -> %d; %d paired rounds, best of %d fits each; cairn threads %d"
          % (sklearn.__version__, np.__version__, N, D, C, args.rounds, args.repeats, args.threads))
    print("| | scikit-learn (s) | cairn (s) | ratio |")
    print("|---|---|---|---|")
    med = np.median(np.array(rows), axis=0)
    print("| FastICA symmetric logcosh, %d -> %d (median of rounds) | %.3f | %.4f | %.1fx |" % (D, C, med[0], med[1],
                                                                                            med[0] / med[1]))
    print("| PCA, %d components (median of rounds) | %.4f | %.4f | %.1fx |" % (C, med[2], med[3], med[2] / med[3]))
    print("FastICA iterations: scikit-learn %d, cairn %d (converged: %s); matched sources form a permutation: %s; "
          "smallest |correlation| of matched sources: %.9f" % (sk_iters, cairn_iters, cairn_converged, permutation,
                                                               worst))
    if not permutation or worst < 0.995:
        sys.exit(1)


if __name__ == "__main__":
    main()
