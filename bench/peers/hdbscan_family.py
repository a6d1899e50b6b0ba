#!/usr/bin/python3
"""The generated family the density-MST defaults were trained on (bench/peers/hdbscan_train.cpp), as CSV files.

Usage: /usr/bin/python3 bench/peers/hdbscan_family.py OUT_DIR [SCENES] [SEED]   (default 120 scenes, seed 2026)
Writes OUT_DIR/family_NNN.csv (features, header x0,...) and .truth (labels), and OUT_DIR/family.txt (the names).
Scene s (numpy.random.RandomState(SEED + s)): k ~ uniform{1..6} Gaussian clusters (k = 1 is "no structure" as far as
the truth goes) in d ~ {2, 2, 3, 4, 6, 10, 16} dimensions, n ~ uniform[150, 2000] points split among them with
Dirichlet(2) weights (at least 15 each); centres uniform in [-10, 10]^d (make_blobs' box); each cluster's standard
deviation ~ uniform[0.5, 2.5] (make_blobs' default is 1.0), in 1/3 of the scenes stretched by a random linear map per
cluster (singular values in [0.3, 1.5]); in 1/4 of the scenes 5 % uniform background points (labelled with their
nearest centre's cluster). Then, in half of the scenes (alternating), every column is z-scored; the others are kept
as generated. Nothing in it is taken from the evaluation sets (scikit-learn's comparison sets, its bundled data or
the 50 make_blobs seeds).
"""
import os
import sys

import numpy as np


def scene(rng, s):
    k = rng.randint(1, 7)
    d = [2, 2, 3, 4, 6, 10, 16][rng.randint(0, 7)]
    n = rng.randint(150, 2001)
    w = rng.dirichlet(2.0 * np.ones(k))
    sizes = np.maximum(15, np.round(w * n).astype(int))
    centres = rng.uniform(-10, 10, size=(k, d))
    xs, ys = [], []
    stretch = rng.uniform() < 1 / 3
    for c in range(k):
        z = rng.normal(size=(sizes[c], d)) * rng.uniform(0.5, 2.5)
        if stretch:
            q, _ = np.linalg.qr(rng.normal(size=(d, d)))
            z = (z * rng.uniform(0.3, 1.5, size=d)) @ q
        xs.append(centres[c] + z)
        ys.append(np.full(sizes[c], c))
    x, y = np.vstack(xs), np.concatenate(ys)
    if rng.uniform() < 0.25:
        m = int(0.05 * len(x))
        lo, hi = x.min(axis=0), x.max(axis=0)
        b = rng.uniform(lo, hi, size=(m, d))
        x = np.vstack([x, b])
        y = np.concatenate([y, ((b[:, None, :] - centres[None]) ** 2).sum(-1).argmin(1)])
    if s % 2 == 1:
        x = (x - x.mean(axis=0)) / x.std(axis=0)
    return x, y


def main():
    out = sys.argv[1]
    scenes = int(sys.argv[2]) if len(sys.argv) > 2 else 120
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 2026
    os.makedirs(out, exist_ok=True)
    names = []
    for s in range(scenes):
        x, y = scene(np.random.RandomState(seed + s), s)
        name = f"family_{seed}_{s:03d}"
        np.savetxt(os.path.join(out, name + ".csv"), x, delimiter=",", fmt="%.17g",
                   header=",".join(f"x{j}" for j in range(x.shape[1])), comments="")
        np.savetxt(os.path.join(out, name + ".truth"), y, fmt="%d")
        names.append(name)
    with open(os.path.join(out, f"family_{seed}.txt"), "w") as f:
        f.write("\n".join(names) + "\n")


if __name__ == "__main__":
    main()
