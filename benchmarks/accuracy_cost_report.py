#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""The tables and plots of the accuracy-cost study, from the runs benchmarks/accuracyCost.sh made.

    accuracy_cost_report.py <runs.tsv> <out-dir> [--check] [--best N]
    accuracy_cost_report.py --from-csv <accuracy-cost.csv> <out-dir>

runs.tsv: one line per run, tab-separated: group, name, showCase, resolution (cells per L), settings (the
scene keys, for the table), run folder. Each folder holds the run's summary.json (a run that failed or
diverged keeps its row, with its status and no numbers). --from-csv redraws the table and the plots from
an accuracy-cost.csv this script wrote before (docs/accuracy-cost/), without the run folders.

Writes into out-dir:
  accuracy-cost.csv  every run: settings, St, A/L, C_D, their errors against the literature and against
                     the grid-converged value of its showCase (Richardson-extrapolated from the three
                     finest grids of the resolution sweep when they converge monotonically with an order
                     in [0.5, 4], else the finest grid), wall seconds, core-seconds per flapping period,
                     cell updates per second, peak memory, stage shares;
  accuracy-cost.md   the same as a Markdown table, and the grid-converged values and observed orders;
  cost-error.png     St error against the literature vs core-seconds per period (log-log), one marker
                     series per showCase, and the Pareto front (no run both cheaper and more accurate);
  convergence.png    St error against the grid-converged value (the literature where no limit is
                     extrapolated) vs dx (log-log) per showCase, with the fitted order.
--check (the CI quick mode): exit 1 unless every run has a complete row, both plots were written, and in
each resolution sweep the amplitude's error against the literature falls from the coarsest to the finest
grid (it converges from below: docs/validation.md, filament A/L 0.438 at L/12, 0.485 at L/16 against 0.68) and St
on the finest grid is within 5 % of the literature (0.31 +- 0.015 for the filament, Huang, Shin & Sung
2007; 0.264 +- 0.015 for the flag, Huang & Sung 2010). St itself is not a test of the convergence: the
filament's is within 1 % of 0.31 from L/12 on, inside the spread of the published values (0.310-0.316).
--best N: print the scene keys of the N cheapest settings outside the resolution sweep and the baseline
whose St lies within 2 % of the grid-converged value (the sweep script then sweeps their resolution).
"""
import argparse
import csv
import io
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from matplotlib import ticker  # noqa: E402

from report_format import richardson  # noqa: E402

NAN = float("nan")
STAGES = ("collide-and-stream", "ibm-forcing", "solid-update")
CSV_COLUMNS = [
    "group", "name", "showCase", "resolution", "settings", "status", "St", "A_over_L", "C_D",
    "St_error_literature_pct", "A_error_literature_pct", "C_D_error_literature_pct",
    "St_error_converged_pct", "A_error_converged_pct", "wall_seconds", "core_seconds_per_period",
    "million_cell_updates_per_second", "peak_memory_MB", "collide_pct", "ibm_pct", "solid_pct",
]  # fmt: skip
# One colour per showCase (matplotlib's tab10, in the order the report has always used).
COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]


class Run:
    def __init__(self, group, name, show_case, resolution, settings, folder):
        self.group, self.name, self.show_case = group, name, show_case
        self.resolution, self.settings, self.folder = resolution, settings, folder
        self.status = "missing"
        self.st = self.amplitude = self.drag = NAN
        self.ref_st = self.ref_amplitude = self.ref_drag = NAN
        self.wall = self.loop = self.end_time = self.mlups = self.memory = NAN
        self.ranks = 1
        self.stage_percent = {}
        self.err_st_lit = self.err_a_lit = self.err_drag_lit = NAN  # relative, %
        self.err_st_fine = self.err_a_fine = NAN  # against the grid-converged value, %
        self.core_seconds_per_period = NAN

    def complete(self):
        return self.status == "completed" and math.isfinite(self.st) and math.isfinite(self.amplitude)


def finite(value):
    return isinstance(value, float) and math.isfinite(value)


def number(summary, key):
    value = summary.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return NAN
    return float(value)


def load_summary(run):
    path = os.path.join(run.folder, "summary.json")
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        return  # no summary: the run never started ("missing")
    if not text:
        return
    try:
        s = json.loads(text)
        if not isinstance(s, dict):
            raise ValueError("not a JSON object")
        if isinstance(s.get("status"), str):
            run.status = s["status"]
        run.st, run.amplitude, run.drag = number(s, "strouhal"), number(s, "amplitude"), number(s, "drag_mean")
        run.ref_st, run.ref_amplitude = number(s, "reference_strouhal"), number(s, "reference_amplitude")
        run.ref_drag = number(s, "reference_drag")
        run.wall, run.loop = number(s, "wall_seconds"), number(s, "loop_seconds")
        run.end_time = number(s, "end_time")
        run.mlups = number(s, "cell_updates_per_second") / 1e6
        run.memory = number(s, "peak_memory_total_mb")
        if finite(number(s, "ranks")):
            run.ranks = int(number(s, "ranks"))
        if isinstance(s.get("stages"), list):
            for stage in s["stages"]:
                run.stage_percent[str(stage["name"])] = float(stage["percent"])
    except (ValueError, KeyError, TypeError) as e:
        run.status = f"unreadable summary: {e}"


def read_runs(list_file):
    runs = []
    with open(list_file) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line:
                continue
            fields = (line.split("\t") + [""] * 6)[:6]
            try:
                resolution = float(fields[3])
            except ValueError:
                resolution = 0.0
            run = Run(fields[0], fields[1], fields[2], resolution, fields[4], fields[5])
            load_summary(run)
            runs.append(run)
    return runs


def csv_number(text):
    return float(text) if text.strip() else NAN


def read_csv_rows(path):
    """The runs of an accuracy-cost.csv this script wrote. Its error columns are kept as they are: they
    were computed from the full-precision values, of which the CSV holds six digits."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no runs")
    missing = [c for c in CSV_COLUMNS if c not in rows[0]]
    if missing:
        raise ValueError(f"{path}: no column {', '.join(missing)}")
    runs = []
    for row in rows:
        run = Run(row["group"], row["name"], row["showCase"], float(row["resolution"]), row["settings"], "")
        run.status = row["status"]
        run.st, run.amplitude, run.drag = (csv_number(row[c]) for c in ("St", "A_over_L", "C_D"))
        run.err_st_lit = csv_number(row["St_error_literature_pct"])
        run.err_a_lit = csv_number(row["A_error_literature_pct"])
        run.err_drag_lit = csv_number(row["C_D_error_literature_pct"])
        run.err_st_fine = csv_number(row["St_error_converged_pct"])
        run.err_a_fine = csv_number(row["A_error_converged_pct"])
        run.wall = csv_number(row["wall_seconds"])
        run.core_seconds_per_period = csv_number(row["core_seconds_per_period"])
        run.mlups = csv_number(row["million_cell_updates_per_second"])
        run.memory = csv_number(row["peak_memory_MB"])
        for stage, column in zip(STAGES, ("collide_pct", "ibm_pct", "solid_pct")):
            if row[column].strip():
                run.stage_percent[stage] = float(row[column])
        runs.append(run)
    return runs


def relative_percent(value, reference):
    if finite(value) and finite(reference) and reference != 0.0:
        return 100.0 * abs(value - reference) / abs(reference)
    return NAN


class Converged:
    def __init__(self):
        self.st = self.amplitude = NAN  # grid-converged (extrapolated, or the finest grid's)
        self.st_order = self.amplitude_order = NAN
        self.extrapolated = False
        self.sweep = []  # the resolution sweep, coarse to fine


def converge(runs, show_case):
    c = Converged()
    c.sweep = sorted(
        (r for r in runs if r.show_case == show_case and r.group == "resolution" and r.complete()),
        key=lambda r: r.resolution,
    )
    if not c.sweep:
        return c
    c.st, c.amplitude = c.sweep[-1].st, c.sweep[-1].amplitude
    if len(c.sweep) >= 3:
        r1, r2, r3 = c.sweep[-1], c.sweep[-2], c.sweep[-3]
        h = (1 / r1.resolution, 1 / r2.resolution, 1 / r3.resolution)
        st = richardson(*h, r1.st, r2.st, r3.st)
        if st:
            c.st, c.st_order = st
            c.extrapolated = True
        amplitude = richardson(*h, r1.amplitude, r2.amplitude, r3.amplitude)
        if amplitude:
            c.amplitude, c.amplitude_order = amplitude
    return c


def fitted_order(dx, error):
    """Least-squares slope of log(error) against log(dx) over the points with a positive error."""
    points = [(math.log(x), math.log(e)) for x, e in zip(dx, error) if e > 0.0 and x > 0.0]
    if len(points) < 2:
        return NAN
    x, y = np.array(points).T
    m = len(points)
    return (m * (x * y).sum() - x.sum() * y.sum()) / (m * (x * x).sum() - x.sum() ** 2)


def fmt(value, digits=3):
    return "%.*g" % (digits, value) if finite(value) else ""


def csv_field(text):
    return text if not any(c in text for c in ',"') else '"' + text + '"'


def write_atomically(path, text):
    temporary = path + ".tmp"
    with open(temporary, "w") as f:
        f.write(text)
    os.replace(temporary, path)


def derive(runs, from_csv):
    show_cases = list(dict.fromkeys(r.show_case for r in runs))
    converged = {s: converge(runs, s) for s in show_cases}
    if from_csv:
        return show_cases, converged
    for r in runs:
        r.err_st_lit = relative_percent(r.st, r.ref_st)
        r.err_a_lit = relative_percent(r.amplitude, r.ref_amplitude)
        r.err_drag_lit = relative_percent(r.drag, r.ref_drag)
        c = converged[r.show_case]
        r.err_st_fine = relative_percent(r.st, c.st)
        r.err_a_fine = relative_percent(r.amplitude, c.amplitude)
        if r.complete() and r.end_time > 0.0:
            r.core_seconds_per_period = r.loop * r.ranks / (r.end_time * r.st)  # periods run: endTime x St
    return show_cases, converged


def stage(r, name):
    return r.stage_percent.get(name, NAN)


def csv_text(runs):
    out = io.StringIO()
    out.write(",".join(CSV_COLUMNS) + "\n")
    for r in runs:
        values = [r.st, r.amplitude, r.drag, r.err_st_lit, r.err_a_lit, r.err_drag_lit, r.err_st_fine,
                  r.err_a_fine, r.wall, r.core_seconds_per_period, r.mlups, r.memory]  # fmt: skip
        values += [stage(r, s) for s in STAGES]
        head = [r.group, r.name, r.show_case, "%g" % r.resolution, csv_field(r.settings), csv_field(r.status)]
        out.write(",".join(head + [fmt(v, 6) for v in values]) + "\n")
    return out.getvalue()


def markdown_text(runs, show_cases, converged):
    out = io.StringIO()
    out.write(
        "| run | showCase | L/dx | settings | status | St | A/L | C_D | St err. lit. % | A err. lit. % | "
        "St err. conv. % | wall s | core-s / period | MLUPS | peak MB | collide / IBM / solid % |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
    )
    for r in runs:
        cells = [r.name, r.show_case, "%g" % r.resolution, r.settings, r.status, fmt(r.st), fmt(r.amplitude),
                 fmt(r.drag), fmt(r.err_st_lit, 2), fmt(r.err_a_lit, 2), fmt(r.err_st_fine, 2), fmt(r.wall, 3),
                 fmt(r.core_seconds_per_period, 3), fmt(r.mlups, 2), fmt(r.memory, 3),
                 " / ".join(fmt(stage(r, s), 2) for s in STAGES)]  # fmt: skip
        out.write("| " + " | ".join(cells) + " |\n")
    out.write("\n")

    def order(p):
        return fmt(p, 2) if finite(p) else "none in [0.5, 4]"

    for s in show_cases:
        c = converged[s]
        out.write(
            f"- {s}: grid-converged St {fmt(c.st, 4)}"
            + (" (Richardson, three finest grids)" if c.extrapolated else " (the finest grid)")
            + f", A/L {fmt(c.amplitude, 3)}"
            + (" (Richardson, three finest grids)" if finite(c.amplitude_order) else " (the finest grid)")
            + f"; observed order in St {order(c.st_order)}, in A/L {order(c.amplitude_order)}\n"
        )
    return out.getvalue()


def log_axes(axes):
    """Both axes logarithmic, labelled with plain numbers (0.5, 1, 2, 5, 10) rather than powers of ten."""
    axes.set_xscale("log")
    axes.set_yscale("log")

    def major(value, _):
        return "%g" % value

    def minor(value, _):  # the 2s and 5s between the decades
        leading = round(value / 10 ** math.floor(math.log10(value) + 1e-9))
        return "%g" % value if leading in (2, 5) else ""

    for axis in (axes.xaxis, axes.yaxis):
        axis.set_major_formatter(ticker.FuncFormatter(major))
        axis.set_minor_formatter(ticker.FuncFormatter(minor))
    axes.grid(True, which="major", color="0.85")
    axes.grid(True, which="minor", color="0.94")


def save(figure, path):
    temporary = path + ".tmp.png"
    figure.savefig(temporary, format="png")
    plt.close(figure)
    os.replace(temporary, path)


def plot_cost(runs, show_cases, path):
    figure, axes = plt.subplots(figsize=(8, 5), dpi=100)
    front_points = []
    for i, s in enumerate(show_cases):
        points = [(r.core_seconds_per_period, r.err_st_lit) for r in runs
                  if r.show_case == s and r.complete() and r.err_st_lit > 0.0
                  and r.core_seconds_per_period > 0.0]  # fmt: skip
        front_points += points
        if points:
            x, y = zip(*points)
            axes.scatter(x, y, color=COLORS[i % len(COLORS)], label=s, zorder=3)
    front, lowest = [], math.inf
    for x, y in sorted(front_points):
        if y < lowest:
            front.append((x, y))
            lowest = y
    if front:
        axes.plot(*zip(*front), color="black", linewidth=1, label="Pareto front", zorder=2)
    log_axes(axes)
    axes.set_title("accuracy against cost")
    axes.set_xlabel("core-seconds per flapping period")
    axes.set_ylabel("St error vs literature, %")
    axes.legend(fontsize="small")
    figure.tight_layout()
    save(figure, path)


def plot_convergence(show_cases, converged, path):
    figure, axes = plt.subplots(figsize=(8, 5), dpi=100)
    for i, s in enumerate(show_cases):
        c = converged[s]
        color = COLORS[i % len(COLORS)]
        dx = [1.0 / r.resolution for r in c.sweep]
        # Against the grid-converged value where three grids give one, else against the literature.
        err = [r.err_st_fine if c.extrapolated else r.err_st_lit for r in c.sweep]
        shown = [(x, e) for x, e in zip(dx, err) if e > 0.0]  # a zero error has no place on a log axis
        label = s + (" (vs converged)" if c.extrapolated else " (vs literature)")
        if shown:
            axes.scatter(*zip(*shown), color=color, label=label, zorder=3)
        p = fitted_order(dx, err)
        if finite(p) and len(dx) >= 2:
            # The fitted power law through the points' centre of mass (log space).
            mx = np.mean([math.log(x) for x, _ in shown])
            my = np.mean([math.log(e) for _, e in shown])
            lx = np.array([dx[0], dx[-1]])
            axes.plot(lx, np.exp(my + p * (np.log(lx) - mx)), color=color, linewidth=1,
                      label=f"fit: order {fmt(p, 2)}")  # fmt: skip
    log_axes(axes)
    axes.set_title("grid convergence")
    axes.set_xlabel("dx / L")
    axes.set_ylabel("St error, %")
    axes.legend(fontsize="small")
    figure.tight_layout()
    save(figure, path)


def best_settings(runs, count):
    candidates = [r for r in runs if r.group not in ("resolution", "baseline") and r.complete()
                  and r.err_st_fine <= 2.0]  # fmt: skip
    candidates.sort(key=lambda r: r.core_seconds_per_period)
    return candidates[:count]


def check(runs, show_cases, converged, out):
    ok = True
    for r in runs:
        if not (r.complete() and finite(r.core_seconds_per_period) and finite(r.mlups) and finite(r.memory)):
            print(f"FAIL: run {r.name} has no complete row (status {r.status})", file=sys.stderr)
            ok = False
    for png in ("cost-error.png", "convergence.png"):
        if not os.path.isfile(os.path.join(out, png)):
            print(f"FAIL: {os.path.join(out, png)} was not written", file=sys.stderr)
            ok = False
    for s in show_cases:
        c = converged[s]
        if len(c.sweep) < 2:
            continue
        coarse, fine = c.sweep[0], c.sweep[-1]
        print(f"{s}: A/L error vs literature {fmt(coarse.err_a_lit)} % at L/{coarse.resolution:g}, "
              f"{fmt(fine.err_a_lit)} % at L/{fine.resolution:g}; "
              f"St error {fmt(fine.err_st_lit)} % at L/{fine.resolution:g}")  # fmt: skip
        if not fine.err_a_lit < coarse.err_a_lit:
            print(f"FAIL: {s}: the amplitude's error does not fall with the resolution", file=sys.stderr)
            ok = False
        if not fine.err_st_lit <= 5.0:  # already |.|; NaN fails
            print(f"FAIL: {s}: St on the finest grid is more than 5 % from the literature", file=sys.stderr)
            ok = False
    if ok:
        print(f"ok: {len(runs)} complete rows, plots written, the amplitude's error falls with resolution, "
              "St within 5 %")  # fmt: skip
    return ok


def main():
    parser = argparse.ArgumentParser(description="The accuracy-cost study's tables and plots.")
    parser.add_argument("runs", nargs="?", help="runs.tsv written by benchmarks/accuracyCost.sh")
    parser.add_argument("out", help="the folder the CSV, the Markdown table and the plots go to")
    parser.add_argument("--from-csv", metavar="CSV", help="an accuracy-cost.csv instead of runs.tsv")
    parser.add_argument("--check", action="store_true", help="the CI checks (exit 1 when one fails)")
    parser.add_argument("--best", type=int, default=0, metavar="N", help="print the N best settings")
    args = parser.parse_args()
    if (args.runs is None) == (args.from_csv is None):
        parser.error("give either <runs.tsv> or --from-csv <accuracy-cost.csv>")
    source = args.from_csv or args.runs
    if not os.path.isfile(source):
        print(f"error: {source}: no such file", file=sys.stderr)
        return 2
    if not os.path.isdir(args.out):
        print(f"error: {args.out}: no such directory", file=sys.stderr)
        return 2
    try:
        runs = read_csv_rows(source) if args.from_csv else read_runs(source)
    except (ValueError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    show_cases, converged = derive(runs, from_csv=bool(args.from_csv))
    write_atomically(os.path.join(args.out, "accuracy-cost.csv"), csv_text(runs))
    write_atomically(os.path.join(args.out, "accuracy-cost.md"), markdown_text(runs, show_cases, converged))
    plot_cost(runs, show_cases, os.path.join(args.out, "cost-error.png"))
    plot_convergence(show_cases, converged, os.path.join(args.out, "convergence.png"))
    for r in best_settings(runs, args.best):
        print(f"{r.show_case}\t{r.name}\t{r.settings}")
    if args.check and not check(runs, show_cases, converged, args.out):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
