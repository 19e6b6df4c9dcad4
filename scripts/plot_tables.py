#!/usr/bin/python3
"""Plots of `m3plan-bench tables` results (results.jsonl): success and planning time per framework
and planner (Tables III and IV), the thres sweep (Table V), and the team-size scaling when a
scaling.jsonl is given. Needs Debian's python3-matplotlib (apt install python3-matplotlib).

Usage: scripts/plot_tables.py RESULTS_DIR [--scaling SCALING.jsonl]
Writes RESULTS_DIR/table3.png, table4.png, table5.png (and scaling.png).
"""
import argparse
import json
import math
import os
import statistics
import sys
from collections import defaultdict

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_tables: needs matplotlib (apt install python3-matplotlib)")

PLANNERS = ["RRT", "RRTConnect", "BKPIECE1", "EST", "STRIDE", "PRM"]
LABELS = {"pj": "PJ", "at": "AT", "tb": "TB", "schf_paper": "SCHF paper mode", "schf": "SCHF default",
          "decoupled": "decoupled (one attempt)", "decoupled_retrying": "decoupled (retrying)"}


def load(path):
    records = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue  # a line an interruption cut short
            records[r["key"]] = r
    return list(records.values())


def stats(runs):
    times = [r["time_s"] for r in runs if r["success"]]
    mean = statistics.fmean(times) if times else math.nan
    sd = statistics.stdev(times) if len(times) > 1 else 0.0
    return len(times) / len(runs), mean, sd


def grouped(records, table, column):
    cells = defaultdict(list)
    for r in records:
        if r["table"] == table:
            cells[(r["scene"], r["framework"], column(r))].append(r)
    return cells


def bar_figure(records, table, frameworks, out):
    cells = grouped(records, table, lambda r: r["planner"])
    scenes = sorted({s for s, _, _ in cells})
    if not scenes:
        return False
    planners = [p for p in PLANNERS if any(k[2] == p for k in cells)]
    fig, axes = plt.subplots(2, len(scenes), figsize=(4.5 * len(scenes), 7), squeeze=False)
    width = 0.8 / max(1, len(frameworks))
    for col, scene in enumerate(scenes):
        for k, fw in enumerate(frameworks):
            xs, success, means, sds = [], [], [], []
            for p_index, planner in enumerate(planners):
                runs = cells.get((scene, fw, planner))
                if not runs:
                    continue
                rate, mean, sd = stats(runs)
                xs.append(p_index + (k - (len(frameworks) - 1) / 2) * width)
                success.append(rate)
                means.append(0.0 if math.isnan(mean) else mean)  # no success: no bar
                sds.append(sd)
            if not xs:
                continue
            axes[0][col].bar(xs, success, width, label=LABELS.get(fw, fw))
            axes[1][col].bar(xs, means, width, yerr=sds, label=LABELS.get(fw, fw))
        for row in (0, 1):
            axes[row][col].set_xticks(range(len(planners)))
            axes[row][col].set_xticklabels(planners, rotation=30, fontsize=8)
        axes[0][col].set_title(f"scene ({scene})")
        axes[0][col].set_ylim(0, 1.05)
        if any(bar.get_height() > 0 for bar in axes[1][col].patches):
            axes[1][col].set_yscale("log")
    axes[0][0].set_ylabel("success rate")
    axes[1][0].set_ylabel("planning time of successes [s]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"Table {table}, measured here")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def threshold_figure(records, out):
    cells = grouped(records, "V", lambda r: r["threshold"])
    scenes = sorted({s for s, _, _ in cells})
    if not scenes:
        return False
    fig, (ax_s, ax_t) = plt.subplots(1, 2, figsize=(11, 4))
    for scene in scenes:
        thresholds = sorted(t for s, _, t in cells if s == scene)
        rates, means = [], []
        for t in thresholds:
            rate, mean, _ = stats(cells[(scene, "schf", t)])
            rates.append(rate)
            means.append(mean)  # NaN where none succeeded: a gap in the line
        ax_s.plot(thresholds, rates, marker="o", label=f"({scene})")
        ax_t.plot(thresholds, means, marker="o", label=f"({scene})")
    ax_s.set_xlabel("thres")
    ax_s.set_ylabel("success rate")
    ax_t.set_xlabel("thres")
    ax_t.set_ylabel("planning time of successes [s]")
    ax_t.set_yscale("log")
    ax_s.legend()
    fig.suptitle("Table V: SCHF (default) with different thres, RRTConnect")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def scaling_figure(path, out):
    rows = [json.loads(line) for line in open(path, encoding="utf-8") if line.strip()]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for framework in sorted({r["framework"] for r in rows}):
        pts = sorted((r["robots"], r["check_us"]) for r in rows if r["framework"] == framework)
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker="o", label=LABELS.get(framework, framework))
    ax.set_xlabel("robots n")
    ax.set_ylabel("time per validity check [µs]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results_dir")
    parser.add_argument("--scaling", help="scaling results (JSON lines) to plot too")
    args = parser.parse_args()
    records = load(os.path.join(args.results_dir, "results.jsonl"))
    written = []
    if bar_figure(records, "III", ["pj", "at", "tb", "schf_paper", "schf"], os.path.join(args.results_dir, "table3.png")):
        written.append("table3.png")
    if bar_figure(records, "IV", ["decoupled", "decoupled_retrying"], os.path.join(args.results_dir, "table4.png")):
        written.append("table4.png")
    if threshold_figure(records, os.path.join(args.results_dir, "table5.png")):
        written.append("table5.png")
    if args.scaling:
        scaling_figure(args.scaling, os.path.join(args.results_dir, "scaling.png"))
        written.append("scaling.png")
    print("plot_tables: wrote " + (", ".join(written) if written else "nothing (no records)") + " in " + args.results_dir)


if __name__ == "__main__":
    main()
