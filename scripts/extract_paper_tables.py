#!/usr/bin/env python3
"""Extracts Tables III-V of the SCHF paper (LaTeX source) into the JSON file the benchmark
harness prints beside its own results (docs/reference/paper-tables.json).

Usage: scripts/extract_paper_tables.py ../shared/reference/schf-paper.tex > docs/reference/paper-tables.json
"""
import json
import re
import sys

PLANNERS = ["RRT", "RRTConnect", "BKPIECE1", "EST", "STRIDE", "PRM"]
THRESHOLDS = ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]
SCENES = "abcdef"


def cells(row):
    """(success, total, mean, sd) pairs of a LaTeX table row."""
    row = re.sub(r"\\cite\{[^}]*\}", "", row)
    row = re.sub(r"\\(textbf|emph)\{([^{}]*)\}", r"\2", row)
    row = re.sub(r"\\(textbf|emph)\{([^{}]*)\}", r"\2", row)
    parts = [p.strip() for p in row.split("&")]
    out = []
    for k, p in enumerate(parts):
        m = re.fullmatch(r"(\d+)/(\d+)", p)
        if not m:
            continue
        t = parts[k + 1] if k + 1 < len(parts) else ""
        t = t.replace("\\\\", "").replace("\\hline", "").strip()
        tm = re.match(r"([\d.]+)\\pm([\d.]+)", t.replace("$", "").replace(" ", ""))
        out.append({"success": int(m.group(1)), "total": int(m.group(2)),
                    "mean_s": float(tm.group(1)) if tm else None, "sd_s": float(tm.group(2)) if tm else None})
    return out


def table_body(tex, label):
    start = tex.index(label)
    return tex[start:tex.index("\\end{table", start)]


def main():
    tex = open(sys.argv[1], encoding="utf-8").read()
    result = {"source": "Zhang et al., semi-coupled hierarchical framework (SCHF), Tables III-V",
              "machine": "Intel i7-8700 (3.2 GHz), 32 GB (the paper's Section IV-A)",
              "time_limits_s": dict(zip(SCENES, [20, 20, 30, 30, 50, 50])),
              "table3": {}, "table4": {}, "table5": {}}
    body = table_body(tex, "label{table_planner}")
    scene = None
    for line in body.split("\n"):
        m = re.search(r"fig_sim_scene\}\(([a-f])\)", line)
        if m:
            scene = m.group(1)
        method = None
        for name, key in (("PJ", "pj"), ("AT", "at"), ("TB", "tb"), ("SCHF", "schf")):
            if re.search(r"\\emph\{(\\textbf\{)?" + name, line):
                method = key
                break
        if scene and method:
            row = line.split("&", 2)[2] if line.count("&") > 2 else line
            values = cells(row)
            if len(values) == 6:
                result["table3"].setdefault(scene, {})[method] = dict(zip(PLANNERS, values))
    for label, key, columns in (("label{table_planner2}", "table4", PLANNERS),
                                ("label{table_different_thres}", "table5", THRESHOLDS)):
        for line in table_body(tex, label).split("\n"):
            m = re.search(r"fig_sim_scene\}\(([a-f])\)", line)
            if not m:
                continue
            values = cells(line.split("&", 1)[1])
            if len(values) == 6:
                result[key][m.group(1)] = dict(zip(columns, values))
    json.dump(result, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
