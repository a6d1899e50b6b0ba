#!/usr/bin/env python3
"""Writes the bundled density-MST demo scenes examples/data/scene_<k>.csv and examples/data/scene_counts.csv.

Each scene imitates one image of Mundhenk et al. 2004 (§3.1): 300 salient-point features split among the
objects in view, 14 columns per feature — 2 spatial coordinates (x, y: where the feature sits in the image) and
12 appearance features (the paper's ICA-reduced descriptors; the paper uses 14 + 2, the demo 2 + 12 so that the
first two columns are the image plane for plotting). Objects come from a catalogue of 8 with fixed appearance
(see catalogue(): similar pairs, two-part objects); in a scene each object gets a random position at least 2
units from the others and a share of the 300 features (at least 15).

Pure Python (random.Random with a fixed seed), so the files are reproducible without numpy:
    python3 scripts/make_scene_data.py            # rewrites the files in examples/data/
    python3 scripts/make_scene_data.py --out DIR --scenes 40 --seed 7   # more scenes (how the defaults were chosen)
"""
import argparse
import os
import random

FEATURES = 12
POINTS = 300
CATALOGUE = 8
# Objects per bundled scene.
SCENES = [2, 3, 5, 8]
SEED = 2004


def catalogue(rng):
    """8 objects; objects 4-7 resemble objects 0-3 (appearance means 0.6 apart per feature at most), and every
    odd object has two parts (two appearance modes, side by side in the image)."""
    objects = []
    for o in range(CATALOGUE):
        if o < CATALOGUE // 2:
            base = [rng.gauss(0.0, 1.0) for _ in range(FEATURES)]
        else:
            base = [m + rng.uniform(-0.6, 0.6) for m in objects[o - CATALOGUE // 2][0][0]]
        parts = [base]
        if o % 2 == 1:
            parts.append([m + rng.gauss(0.0, 0.5) for m in base])
        spread = rng.uniform(0.3, 0.5)
        objects.append((parts, spread))
    return objects


def split(rng, total, parts, minimum):
    counts = [minimum] * parts
    for _ in range(total - minimum * parts):
        counts[rng.randrange(parts)] += 1
    return counts


def scene(rng, objects, count):
    chosen = rng.sample(range(CATALOGUE), count)
    # Positions on a 10 x 7.5 "image", kept apart so that objects do not overlap much.
    centres = []
    while len(centres) < count:
        c = (rng.uniform(1.0, 9.0), rng.uniform(1.0, 6.5))
        if all((c[0] - d[0]) ** 2 + (c[1] - d[1]) ** 2 > 2.0 ** 2 for d in centres):
            centres.append(c)
    rows = []
    for (o, n), (cx, cy) in zip(zip(chosen, split(rng, POINTS, count, 15)), centres):
        parts, spread = objects[o]
        size = rng.uniform(0.5, 0.8)
        for i in range(n):
            part = i % len(parts)
            dx = 0.0 if len(parts) == 1 else (-0.5 if part == 0 else 0.5) * size
            x = cx + dx + rng.gauss(0.0, size)
            y = cy + rng.gauss(0.0, size)
            f = [m + rng.gauss(0.0, spread) for m in parts[part]]
            rows.append([x, y] + f)
    rng.shuffle(rows)
    return rows


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(here, "..", "examples", "data"))
    parser.add_argument("--scenes", type=int, default=0, help="number of scenes with 1-8 random objects (0: the bundled 2, 3, 5, 8)")
    parser.add_argument("--seed", type=int, default=SEED)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    objects = catalogue(rng)
    sizes = SCENES if args.scenes == 0 else [rng.randint(1, CATALOGUE) for _ in range(args.scenes)]
    names = ["x", "y"] + ["f%d" % (k + 1) for k in range(FEATURES)]
    with open(os.path.join(args.out, "scene_counts.csv"), "w") as counts:
        counts.write("scene,count\n")
        for k, count in enumerate(sizes, start=1):
            rows = scene(rng, objects, count)
            with open(os.path.join(args.out, "scene_%d.csv" % k), "w") as f:
                f.write(",".join(names) + "\n")
                for r in rows:
                    f.write(",".join("%.4f" % v for v in r) + "\n")
            counts.write("%d,%d\n" % (k, count))


if __name__ == "__main__":
    main()
