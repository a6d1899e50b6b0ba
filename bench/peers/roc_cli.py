#!/usr/bin/env python3
"""`cairn roc` on a CSV of 10^6 (score, label) rows, timed as a whole process (start-up, CSV parsing, the ROC
analysis, the JSON summary), against scikit-learn's `roc_auc_score` call alone on the same data already in memory
(the file loaded beforehand, not timed). Same data, same machine, one run; each figure is the best of --repeats.

Usage: /usr/bin/python3 bench/peers/roc_cli.py CAIRN_BINARY [--rows 1000000] [--repeats 7] [--work DIR]
Prints both times and the ratio (scikit-learn's call / cairn's whole process; > 1 means cairn is faster).
Data: scores N(0, 1) for negatives and N(1, 1) for positives, 30 % positives, rounded to 6 decimals (ties occur),
numpy seed 2010.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
import sklearn
from sklearn.metrics import roc_auc_score


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cairn")
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--work", default="/tmp/cairn-roc-peer")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    path = os.path.join(a.work, f"roc_{a.rows}.csv")
    rng = np.random.default_rng(2010)
    labels = (rng.random(a.rows) < 0.3).astype(np.int64)
    scores = np.round(rng.normal(size=a.rows) + labels, 6)
    if not os.path.exists(path):
        with open(path, "w") as f:
            f.write("score,label\n")
            for s, l in zip(scores.tolist(), labels.tolist()):
                f.write(f"{s:.6f},{l}\n")
    # The peer: the call alone, on arrays in memory (loaded from the same file beforehand).
    loaded = np.loadtxt(path, delimiter=",", skiprows=1)
    y, s = loaded[:, 1].astype(np.int64), loaded[:, 0]
    sk_times = []
    for _ in range(a.repeats):
        t = time.perf_counter()
        sk_auc = roc_auc_score(y, s)
        sk_times.append(time.perf_counter() - t)
    # cairn: the whole process.
    cmd = [a.cairn, "roc", "--input", path, "--score", "score", "--label", "label"]
    cairn_times = []
    out = None
    for _ in range(a.repeats):
        t = time.perf_counter()
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        cairn_times.append(time.perf_counter() - t)
    cairn_auc = json.loads(out)["auc"]
    if abs(cairn_auc - sk_auc) > 1e-12:
        sys.exit(f"AUC differs: cairn {cairn_auc!r}, scikit-learn {sk_auc!r}")
    best_sk, best_cairn = min(sk_times), min(cairn_times)
    print(f"rows {a.rows}; AUC {cairn_auc:.12f} (both); scikit-learn {sklearn.__version__}")
    print(f"scikit-learn roc_auc_score (call only): best {best_sk * 1e3:.1f} ms, median {sorted(sk_times)[len(sk_times) // 2] * 1e3:.1f} ms")
    print(f"cairn roc (whole process):              best {best_cairn * 1e3:.1f} ms, median {sorted(cairn_times)[len(cairn_times) // 2] * 1e3:.1f} ms")
    print(f"ratio (scikit-learn / cairn), best: {best_sk / best_cairn:.2f}")


if __name__ == "__main__":
    main()
