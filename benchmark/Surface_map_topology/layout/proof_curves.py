#!/usr/bin/env python3
# Share of instances proven within a time budget, per method (the plot of thesis Fig. 4.13),
# from the TSV files written by `benchmark_layout_embedding --output F.tsv`.
#
#   proof_curves.py [--svg OUT.svg] [--budgets 1,2,5,10] [--title T] RUN.tsv [RUN2.tsv ...]
#
# Prints a Markdown table (methods as rows, budgets as columns) on stdout; with --svg also
# writes a step plot of the share proven over time (time on a log axis). An instance counts as
# proven within t when its row has proven = 1 and time_s <= t. Rows of the same (instance,
# method) in several files are an error (one measurement per pair). Standard library only.
# SPDX-License-Identifier: GPL-3.0-or-later
import argparse
import csv
import math
import os
import sys
from xml.sax.saxutils import escape


def read_rows(paths):
    rows = {}
    for path in paths:
        try:
            f = open(path, newline="")
        except OSError as e:
            sys.exit(f"{path}: cannot read ({e.strerror})")
        with f:
            reader = csv.DictReader(f, delimiter="\t")
            for column in ("instance", "method", "proven", "time_s"):
                if column not in (reader.fieldnames or []):
                    sys.exit(f"{path}: no column '{column}' (expected a TSV of benchmark_layout_embedding)")
            for line, row in enumerate(reader, start=2):
                if None in row or None in row.values():  # extra fields under None, missing ones None
                    found = len(reader.fieldnames) + len(row[None]) if None in row else sum(v is not None for v in row.values())
                    sys.exit(f"{path}:{line}: {found} fields, expected {len(reader.fieldnames)}")
                key = (row["instance"], row["method"])
                if key in rows:
                    sys.exit(f"{path}:{line}: instance {key[0]} method {key[1]} measured twice")
                if row["proven"] not in ("0", "1"):
                    sys.exit(f"{path}:{line}: proven '{row['proven']}', expected 0 or 1")
                proven = row["proven"] == "1"
                try:
                    time_s = float(row["time_s"])
                except ValueError:
                    sys.exit(f"{path}:{line}: time_s '{row['time_s']}' is not a number")
                if proven and not (math.isfinite(time_s) and time_s >= 0):
                    sys.exit(f"{path}:{line}: proven with time_s '{row['time_s']}', expected a finite time")
                rows[key] = (proven, time_s)
    if not rows:
        sys.exit("no rows read")
    return rows


def proof_times(rows):
    """Per method: the sorted proof times and the number of instances it ran on."""
    methods = {}
    for (instance, method), (proven, time_s) in rows.items():
        times, count = methods.get(method, ([], 0))
        if proven:
            times.append(time_s)
        methods[method] = (times, count + 1)
    return {m: (sorted(t), n) for m, (t, n) in methods.items()}


def share_within(times, count, budget):
    return sum(1 for t in times if t <= budget) / count


def markdown(curves, order, budgets):
    head = "| method | instances | " + " | ".join(f"proven within {b:g} s" for b in budgets) + " |"
    lines = [head, "|---|---|" + "---|" * len(budgets)]
    for m in order:
        times, count = curves[m]
        cells = [f"{round(share_within(times, count, b) * count)} ({100 * share_within(times, count, b):.0f}%)" for b in budgets]
        lines.append(f"| {m} | {count} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def svg(curves, order, budgets, title):
    width, height, left, right, top, bottom = 720, 400, 60, 230, 40, 50
    t_max = max(budgets)
    t_min = min(0.1, min(budgets), t_max / 10)
    def x(t):
        t = min(max(t, t_min), t_max)
        return left + (math.log10(t) - math.log10(t_min)) / (math.log10(t_max) - math.log10(t_min)) * (width - left - right)
    def y(share):
        return height - bottom - share * (height - top - bottom)
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left}" y="22" font-size="14">{escape(title)}</text>']
    for share in (0, 0.25, 0.5, 0.75, 1):
        out.append(f'<line x1="{left}" y1="{y(share):.1f}" x2="{width - right}" y2="{y(share):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{y(share) + 4:.1f}" text-anchor="end">{100 * share:.0f}%</text>')
    ticks = sorted(set([t_min] + [t for t in (0.1, 0.3, 1, 3, 10, 30, 60, 100, 300) if t_min <= t <= t_max] + [t_max]))
    for t in ticks:
        out.append(f'<line x1="{x(t):.1f}" y1="{y(0):.1f}" x2="{x(t):.1f}" y2="{y(1):.1f}" stroke="#eee"/>')
        out.append(f'<text x="{x(t):.1f}" y="{y(0) + 16:.1f}" text-anchor="middle">{t:g}</text>')
    out.append(f'<text x="{(left + width - right) / 2:.1f}" y="{height - 12}" text-anchor="middle">time (s, log scale)</text>')
    out.append(f'<text x="16" y="{(top + height - bottom) / 2:.1f}" transform="rotate(-90 16 {(top + height - bottom) / 2:.1f})" text-anchor="middle">share proven</text>')
    for k, m in enumerate(order):
        times, count = curves[m]
        colour = colours[k % len(colours)]
        points, share = [(x(t_min), y(0))], 0.0
        for t in times:
            if t > t_max:
                break
            points.append((x(t), y(share)))
            share += 1 / count
            points.append((x(t), y(share)))
        points.append((x(t_max), y(share)))
        path = " ".join(f"{px:.1f},{py:.1f}" for px, py in points)
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        ly = top + 16 * k + 10
        out.append(f'<line x1="{width - right + 12}" y1="{ly}" x2="{width - right + 32}" y2="{ly}" stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{width - right + 38}" y="{ly + 4}">{escape(m)} ({share_within(times, count, t_max) * 100:.0f}%)</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description="Share of instances proven within a time budget, per method (thesis Fig. 4.13).")
    parser.add_argument("tsv", nargs="+")
    parser.add_argument("--svg")
    parser.add_argument("--budgets", default="1,2,5,10")
    parser.add_argument("--title", default="Share of instances proven within a time budget")
    args = parser.parse_args()
    try:
        budgets = [float(b) for b in args.budgets.split(",")]
    except ValueError:
        sys.exit(f"--budgets '{args.budgets}': expected comma-separated seconds")
    if not budgets or any(b <= 0 for b in budgets):
        sys.exit(f"--budgets '{args.budgets}': expected positive seconds")
    curves = proof_times(read_rows(args.tsv))
    order = sorted(curves, key=lambda m: (-share_within(*curves[m], max(budgets)), m))
    print(markdown(curves, order, budgets))
    if args.svg:
        text = svg(curves, order, budgets, args.title)
        tmp = args.svg + ".tmp"
        try:
            with open(tmp, "w") as f:
                f.write(text)
            os.replace(tmp, args.svg)  # no half-written output
        except OSError as e:
            if os.path.exists(tmp):
                os.remove(tmp)
            sys.exit(f"{args.svg}: cannot write ({e.strerror})")


if __name__ == "__main__":
    main()
