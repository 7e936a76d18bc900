#!/usr/bin/env python3
"""Plots of `gbr bench` (SPEC 9): frame time against light count per strategy (log-log), and
frame time against error with its Pareto front (when rows carry an error).
    scripts/plot_bench.py BENCH_JSON OUT_DIR
Writes OUT_DIR/bench-lights.png and, with errors, OUT_DIR/bench-error.png (atomically)."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    os.replace(tmp, path)


def main():
    bench = json.load(open(sys.argv[1]))
    out = sys.argv[2]
    rows = [r for r in bench["rows"] if not r["skipped"]]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for strategy in dict.fromkeys(r["strategy"] for r in rows):
        pts = sorted((r["lights"], r["median_ms"]) for r in rows if r["strategy"] == strategy)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=strategy)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("lights")
    ax.set_ylabel("frame time, median ms")
    ax.set_title("gbr bench %s, %s" % (bench.get("size", ""), bench.get("backend", "")))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    save(fig, os.path.join(out, "bench-lights.png"))

    errors = [r for r in rows if r.get("relative_rmse") is not None]
    if errors:
        # Colour: strategy; marker: G-buffer layout; the cutoff EPS written beside each point.
        # One light count per plot (the first with errors), so points compare like with like.
        lights = errors[0]["lights"]
        errors = [r for r in errors if r["lights"] == lights]
        fig, ax = plt.subplots(figsize=(7.2, 4.6))
        strategies = list(dict.fromkeys(r["strategy"] for r in errors))
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        markers = {"full": "o", "compact": "s"}
        seen = set()
        for r in errors:
            e = max(r["relative_rmse"], 1e-9)
            colour = colours[strategies.index(r["strategy"]) % len(colours)]
            layout = r.get("layout", "full")
            key = (r["strategy"], layout)
            ax.scatter(e, r["median_ms"], color=colour, marker=markers.get(layout, "^"),
                       label="%s, %s" % key if key not in seen else None)
            seen.add(key)
            ax.annotate("%g" % r.get("cutoff", 0), (e, r["median_ms"]), fontsize=6,
                        xytext=(3, 2), textcoords="offset points", color=colour)
        # The Pareto front: the points no other point beats on both time and error.
        pts = sorted((max(r["relative_rmse"], 1e-9), r["median_ms"]) for r in errors)
        front, best = [], float("inf")
        for e, t in pts:
            if t < best:
                front.append((e, t))
                best = t
        ax.step([p[0] for p in front], [p[1] for p in front], "k--", where="post", label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("relative RMSE against the exact reference (labels: cutoff EPS)")
        ax.set_ylabel("frame time, median ms")
        ax.set_title("time against error, %d lights, %s" % (lights, bench.get("size", "")))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
        save(fig, os.path.join(out, "bench-error.png"))

if __name__ == "__main__":
    main()
