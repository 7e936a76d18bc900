#!/usr/bin/env python3
"""Plots of `gbr bench` (SPEC 9): frame time against light count per strategy (log-log), and
frame time against error with its Pareto front (when rows carry an error).
    scripts/plot_bench.py BENCH_JSON OUT_DIR
Writes OUT_DIR/bench-lights.png and, with errors, OUT_DIR/bench-error.png (atomically).
Each point is a row's median frame time with a bar from its fastest to its slowest frame; a
row whose max/min exceeds 1.5 (SPEC 9's noisy rows) is drawn hollow and named in the legend.
Log axes are labelled with plain numbers (1, 2, 5, 10, 20, ..., 0.001; 1e-6 below 1e-4), not
powers of ten. The Pareto front is a dashed staircase through the points it keeps (ringed).
Coinciding points share one cutoff label."""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

NOISY = 1.5  # SPEC 9: max/min frame time above this flags a row as noisy


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    os.replace(tmp, path)
    plt.close(fig)


def plain(value, _pos=None):
    """1, 2.5, 10, 1000, 65536, 0.001: the number as written, never 10^3 or 1e+05."""
    if value >= 1 and abs(value - round(value)) < 1e-9 * value:
        return "%d" % round(value)
    text = "%g" % value
    if "e" in text:  # 1e-06 -> 1e-6: below 1e-4 a plain decimal would be all zeros
        mantissa, exponent = text.split("e")
        text = "%se%d" % (mantissa, int(exponent))
    return text


def plain_log_axis(axis, subs=(1.0, 2.0, 5.0)):
    """A log10 axis with ticks at 1, 2, 5 x each power of ten, labelled in plain numbers."""
    axis.set_major_locator(LogLocator(base=10, subs=subs))
    axis.set_major_formatter(FuncFormatter(plain))
    axis.set_minor_formatter(NullFormatter())


def noisy(row):
    return row["min_ms"] > 0 and row["max_ms"] / row["min_ms"] > NOISY


def bar(row):
    """The row's min-max bar around its median, as errorbar's (below, above)."""
    return [max(row["median_ms"] - row["min_ms"], 0.0)], [max(row["max_ms"] - row["median_ms"], 0.0)]


def strategy_label(row):
    # An auto row keeps one line across light counts; what it chose is in its rows. Tiled rows
    # asked for as tiled/cpu and tiled/gpu are two lines.
    if row.get("culling_axis"):
        return row["strategy"] + "/" + row["culling"]
    return row["strategy"]


def line_label(row, rows):
    """The strategy, plus the layout and cutoff where the rows have several (--sweep): one line
    per configuration, never one zigzagging through several."""
    layouts = {r.get("layout", "full") for r in rows}
    cutoffs = {r.get("cutoff", 0) for r in rows}
    label = strategy_label(row)
    if len(layouts) > 1:
        label += ", " + row.get("layout", "full")
    if len(cutoffs) > 1:
        label += ", EPS %g" % row.get("cutoff", 0)
    return label


def plot_lights(bench, rows, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    any_noisy = False
    for k, line in enumerate(dict.fromkeys(line_label(r, rows) for r in rows)):
        colour = colours[k % len(colours)]
        mine = sorted((r for r in rows if line_label(r, rows) == line), key=lambda r: r["lights"])
        ax.plot([r["lights"] for r in mine], [r["median_ms"] for r in mine], color=colour, label=line)
        for r in mine:
            lo, hi = bar(r)
            hollow = noisy(r)
            any_noisy |= hollow
            ax.errorbar(r["lights"], r["median_ms"], yerr=[lo, hi], color=colour, marker="o", capsize=3,
                        markerfacecolor="white" if hollow else colour, linestyle="none")
    if any_noisy:
        ax.plot([], [], "o", color="grey", markerfacecolor="white", label="noisy (max/min > %g)" % NOISY)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    counts = sorted({r["lights"] for r in rows})
    ax.set_xticks(counts)
    ax.xaxis.set_major_formatter(FuncFormatter(plain))
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.xaxis.set_minor_locator(plt.NullLocator())
    if len(counts) > 6:
        plt.setp(ax.get_xticklabels(), rotation=30, ha="right")
    plain_log_axis(ax.yaxis)
    ax.set_xlabel("lights")
    ax.set_ylabel("frame time, ms (median; bars: min to max)")
    ax.set_title("gbr bench %s, %s" % (bench.get("size", ""), bench.get("backend", "")))
    ax.grid(True, which="major", alpha=0.3)
    if len(ax.get_legend_handles_labels()[1]) > 6:  # beside the plot, not over its lines
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    else:
        ax.legend(fontsize=8)
    save(fig, os.path.join(out, "bench-lights.png"))


def pareto_front(points):
    """The (error, time) points no other point beats on both: sorted by error, each faster
    than every point of smaller error."""
    front, best = [], float("inf")
    for e, t in sorted(points):
        if t < best:
            front.append((e, t))
            best = t
    return front


def plot_error(bench, errors, out):
    # Colour: strategy; marker: G-buffer layout; the cutoff EPS written beside each point.
    # One light count per plot (the first with errors), so points compare like with like.
    lights = errors[0]["lights"]
    errors = [r for r in errors if r["lights"] == lights]
    fig, ax = plt.subplots(figsize=(7.2, 4.6))
    strategies = list(dict.fromkeys(strategy_label(r) for r in errors))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    markers = {"full": "o", "compact": "s"}
    seen = set()
    labels = {}  # one label per spot: points that coincide share it ("0, 1e-04")
    for r in errors:
        e = max(r["relative_rmse"], 1e-9)
        colour = colours[strategies.index(strategy_label(r)) % len(colours)]
        layout = r.get("layout", "full")
        key = (strategy_label(r), layout)
        lo, hi = bar(r)
        ax.errorbar(e, r["median_ms"], yerr=[lo, hi], color=colour, marker=markers.get(layout, "^"),
                    markerfacecolor="white" if noisy(r) else colour, capsize=2, linestyle="none",
                    label="%s, %s" % key if key not in seen else None)
        seen.add(key)
        spot = (round(math.log10(e), 1), round(math.log10(max(r["median_ms"], 1e-9)), 1))
        entry = labels.setdefault(spot, {"at": (e, r["median_ms"]), "colour": colour, "cutoffs": []})
        if entry["colour"] != colour:
            entry["colour"] = "black"
        cutoff = "%g" % r.get("cutoff", 0)
        if cutoff not in entry["cutoffs"]:
            entry["cutoffs"].append(cutoff)
    for k, entry in enumerate(labels.values()):
        # Alternate above and below, so that neighbouring labels do not print over each other.
        dy = 4 if k % 2 == 0 else -9
        ax.annotate(", ".join(entry["cutoffs"]), entry["at"], fontsize=6, xytext=(4, dy),
                    textcoords="offset points", color=entry["colour"])
    front = pareto_front([(max(r["relative_rmse"], 1e-9), r["median_ms"]) for r in errors])
    # The front as a staircase, carried on to the largest error so that a front of one point
    # is a line too, and its points ringed.
    largest = max(max(r["relative_rmse"], 1e-9) for r in errors)
    xs = [p[0] for p in front] + ([largest * 1.5] if front else [])
    ys = [p[1] for p in front] + ([front[-1][1]] if front else [])
    ax.plot(xs, ys, "k--", drawstyle="steps-post", linewidth=1.2, label="Pareto front")
    ax.plot([p[0] for p in front], [p[1] for p in front], "o", markersize=11, markerfacecolor="none",
            markeredgecolor="black", linewidth=0)
    if any(noisy(r) for r in errors):
        ax.plot([], [], "o", color="grey", markerfacecolor="white", label="noisy (max/min > %g)" % NOISY)
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_axis(ax.xaxis, subs=(1.0,))
    plain_log_axis(ax.yaxis)
    ax.set_xlabel("relative RMSE against the exact reference (labels: cutoff EPS)")
    ax.set_ylabel("frame time, ms (median; bars: min to max)")
    ax.set_title("time against error, %d lights, %s" % (lights, bench.get("size", "")))
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    save(fig, os.path.join(out, "bench-error.png"))


def main():
    bench = json.load(open(sys.argv[1]))
    out = sys.argv[2]
    rows = [r for r in bench["rows"] if not r["skipped"]]
    if not rows:
        print("plot_bench.py: every row was skipped; no plots")
        return
    plot_lights(bench, rows, out)
    errors = [r for r in rows if r.get("relative_rmse") is not None]
    if errors:
        plot_error(bench, errors, out)


if __name__ == "__main__":
    main()
