#!/usr/bin/python3
"""Writes the data sets of bench/peers/hdbscan_compare.sh as CSV files (features, then the truth separately).

Usage: /usr/bin/python3 bench/peers/hdbscan_data.py OUT_DIR
Writes, for each set NAME of the comparison suite, OUT_DIR/NAME.csv (the features, z-scored: every column minus its
mean, divided by its population standard deviation; constant columns dropped; header x0,x1,...) and
OUT_DIR/NAME.truth (one class label per line), and for s = 0..49 OUT_DIR/blobs3_sS.csv / .truth:
make_blobs(n_samples=300, centers=3, n_features=3, cluster_std=1.0, random_state=s), as generated (not z-scored).
Debian's python3-sklearn 1.2.1 and python3-numpy 1.24.2 were used for the tables in docs/density_mst.md.

The suite (eleven sets):
- the six generators of scikit-learn's example "Comparing different clustering algorithms on toy datasets"
  (n_samples = 1500, the example's seeds): noisy_circles make_circles(factor=0.5, noise=0.05, random_state=30);
  noisy_moons make_moons(noise=0.05, random_state=30); blobs make_blobs(random_state=8); varied
  make_blobs(cluster_std=[1.0, 2.5, 0.5], random_state=170); aniso make_blobs(random_state=170) times
  [[0.6, -0.6], [-0.4, 0.8]]; no_structure numpy.random.RandomState(30).rand(1500, 2), one class;
- blobs3_3d: make_blobs(n_samples=300, centers=3, n_features=3, cluster_std=1.0, random_state=0), z-scored;
- iris, wine, breast_cancer, digits: scikit-learn's bundled copies (load_*), classes as the truth.
"""
import os
import sys

import numpy as np
import sklearn
from sklearn import datasets

N = 1500


def suite():
    yield "noisy_circles", *datasets.make_circles(n_samples=N, factor=0.5, noise=0.05, random_state=30)
    yield "noisy_moons", *datasets.make_moons(n_samples=N, noise=0.05, random_state=30)
    yield "blobs", *datasets.make_blobs(n_samples=N, random_state=8)
    yield "varied", *datasets.make_blobs(n_samples=N, cluster_std=[1.0, 2.5, 0.5], random_state=170)
    x, y = datasets.make_blobs(n_samples=N, random_state=170)
    yield "aniso", x @ np.array([[0.6, -0.6], [-0.4, 0.8]]), y
    yield "no_structure", np.random.RandomState(30).rand(N, 2), np.zeros(N, dtype=int)
    yield "blobs3_3d", *datasets.make_blobs(n_samples=300, centers=3, n_features=3, cluster_std=1.0, random_state=0)
    for name in ("iris", "wine", "breast_cancer", "digits"):
        d = getattr(datasets, "load_" + name)()
        yield name, d.data, d.target


def zscore(x):
    x = np.asarray(x, dtype=float)
    sd = x.std(axis=0)
    keep = sd > 0
    return (x[:, keep] - x[:, keep].mean(axis=0)) / sd[keep]


def write(out, name, x, y):
    np.savetxt(os.path.join(out, name + ".csv"), x, delimiter=",", fmt="%.17g",
               header=",".join(f"x{k}" for k in range(x.shape[1])), comments="")
    np.savetxt(os.path.join(out, name + ".truth"), np.asarray(y, dtype=int), fmt="%d")


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    names = []
    for name, x, y in suite():
        write(out, name, zscore(x), y)
        names.append(name)
    for s in range(50):
        x, y = datasets.make_blobs(n_samples=300, centers=3, n_features=3, cluster_std=1.0, random_state=s)
        write(out, f"blobs3_s{s}", x, y)
    with open(os.path.join(out, "suite.txt"), "w") as f:
        f.write("\n".join(names) + "\n")
    print(f"hdbscan_data.py: scikit-learn {sklearn.__version__}, numpy {np.__version__}: {len(names)} sets + 50 "
          f"blob seeds in {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
