#!/usr/bin/python3
"""Scores the labels written by hdbscan_run.R and hdbscan_driver against the truth (bench/peers/hdbscan_compare.sh).

Usage: /usr/bin/python3 bench/peers/hdbscan_score.py DIR TAG...   (TAG "hdbscan" and the driver's tags)
ARI = scikit-learn's adjusted_rand_score(truth, labels). HDBSCAN's noise (label 0) counts as one more label: all
noise points form one group, as if they were a cluster of their own. Prints a Markdown table of the suite (ARI,
clusters found; for HDBSCAN the noise share too), the mean ARI per method, and for the 50 blob seeds how many have
ARI >= 0.95 with exactly three clusters.
"""
import os
import sys

import numpy as np
from sklearn.metrics import adjusted_rand_score


def load(path):
    return np.loadtxt(path, dtype=int, ndmin=1)


def main():
    d, tags = sys.argv[1], sys.argv[2:]
    names = open(os.path.join(d, "suite.txt")).read().split()
    header = "| set | n × d | classes | " + " | ".join(f"{t}: ARI (clusters)" for t in tags) + " |"
    print(header)
    print("|" + "---|" * (3 + len(tags)))
    scores = {t: [] for t in tags}
    for name in names:
        truth = load(os.path.join(d, name + ".truth"))
        with open(os.path.join(d, name + ".csv")) as f:
            dim = len(f.readline().split(","))
        cells = []
        for t in tags:
            labels = load(os.path.join(d, f"{name}.{t}"))
            ari = adjusted_rand_score(truth, labels)
            scores[t].append(ari)
            if t == "hdbscan":
                k = len(set(labels) - {0})
                noise = np.mean(labels == 0)
                cells.append(f"{ari:.3f} ({k}, noise {100 * noise:.0f} %)")
            else:
                cells.append(f"{ari:.3f} ({len(set(labels))})")
        print(f"| {name} | {len(truth)} × {dim} | {len(set(truth))} | " + " | ".join(cells) + " |")
    print("| **mean** | | | " + " | ".join(f"**{np.mean(scores[t]):.3f}**" for t in tags) + " |")
    print()
    if "hdbscan" in tags:
        for t in tags:
            if t == "hdbscan":
                continue
            gaps = np.array(scores[t]) - np.array(scores["hdbscan"])
            worst = int(np.argmin(gaps))
            print(f"{t}: ARI minus HDBSCAN's: worst {gaps[worst]:+.3f} ({names[worst]}); sets within 0.05 below or "
                  f"better: {int(np.sum(gaps >= -0.05))}/{len(names)}; mean {np.mean(scores[t]):.3f} vs "
                  f"{np.mean(scores['hdbscan']):.3f}")
    for t in tags:
        good = 0
        for s in range(50):
            truth = load(os.path.join(d, f"blobs3_s{s}.truth"))
            labels = load(os.path.join(d, f"blobs3_s{s}.{t}"))
            k = len(set(labels) - ({0} if t == "hdbscan" else set()))
            good += int(adjusted_rand_score(truth, labels) >= 0.95 and k == 3)
        print(f"{t}: make_blobs(300, 3 centres, 3 features, sd 1), seeds 0-49: {good}/50 with three clusters and ARI >= 0.95")


if __name__ == "__main__":
    main()
