#!/usr/bin/env python3
"""Markdown tables of docs/density_tree.md from a cairn_bench_density_tree JSON file.

    build/release/bench/cairn_bench_density_tree --benchmark_filter='fast|naive|machine' \
        --benchmark_out=tree.json --benchmark_out_format=json
    python3 scripts/density_tree_tables.py tree.json
"""
import json
import re
import sys


def main(path):
    runs = json.load(open(path))["benchmarks"]
    fast, naive = {}, {}
    for b in runs:
        m = re.match(r"density_tree/(fast|naive)/(float|double)/n:(\d+)/d:(\d+)(?:/threads:(\d+))?", b["name"])
        if not m:
            continue
        kind, scalar, n, d, threads = m.group(1), m.group(2), int(m.group(3)), int(m.group(4)), m.group(5)
        ms = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        if kind == "fast":
            fast[(scalar, n, d, int(threads))] = (ms, b.get("pairs_per_s", 0.0), b.get("of_limit", 0.0))
        else:
            naive[(scalar, n, d)] = ms
    for scalar in ("float", "double"):
        print(f"#### {scalar}: fast path vs the naive reference\n")
        print("| n | d | naive (ms) | fast, 1 thread (ms) | fast, 2 threads (ms) | naive / fast (1 thr) "
              "| naive / fast (2 thr) | pairs/s (1 thr) | of limit (1 thr) | of limit (2 thr) |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        sizes = sorted({(n, d) for (s, n, d, t) in fast if s == scalar})
        for n, d in sizes:
            one = fast.get((scalar, n, d, 1))
            two = fast.get((scalar, n, d, 2))
            if one is None or two is None:
                continue
            ref = naive.get((scalar, n, d))
            ratio = lambda t: f"{ref / t:.0f}×" if ref else "–"
            print(f"| {n} | {d} | {f'{ref:.1f}' if ref else '–'} | {one[0]:.3g} | {two[0]:.3g} | {ratio(one[0])} | "
                  f"{ratio(two[0])} | {one[1] / 1e9:.2f} G | {one[2]:.2f} | {two[2]:.2f} |")
        print()


if __name__ == "__main__":
    main(sys.argv[1])
