#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""The report of benchmarks/stirredTankResolution.sh: per run (baffled<N>, unbaffled<N>, N cells per D) its
cells, steps per revolution, power and flow numbers over the settled revolutions and its cost; per case the
observed order and the Richardson estimate from the three finest grids and the paper's 72 cells per D
extrapolated from the finest run's cell-update rate (Markdown on stdout); resolution.png (Np and Fl against
the grid, and the power number's distance from the literature against core-hours) and spinUp.png (Np and
the tank's kinetic energy per revolution).

Usage: stirred_tank_resolution_report.py <out-dir> [ranks]
"""
import json
import math
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from report_format import number, richardson  # noqa: E402

# The literature (docs/validation.md, the stirred tank): a 4-blade 45-degree pitched-blade turbine, W/D = 0.2,
# D/T = 0.42, Re 5.2e4. Baffled: Np about 1.27 (Handbook of Industrial Mixing, Hemrajani & Tatterson 2004),
# 1.1-1.7 with blade thickness (Chapple et al. 2002), Fl 0.75-0.8. Unbaffled with a lid: Np 0.5-0.65 (the
# Kamei-Hiraoka correlation as used by Furukawa et al. 2012).
BAFFLED = {"np": (1.1, 1.7), "np_ref": 1.27, "fl": (0.75, 0.8)}
CASES = {
    "baffled": {"label": "4 baffles", **BAFFLED},
    "retractedBaffled": {"label": "4 baffles, blades retracted 0.45 dx", **BAFFLED},
    "hat2Baffled": {"label": "4 baffles, hat2 kernel", **BAFFLED},
    "unbaffled": {"label": "no baffles (the paper's tank)", "np": (0.5, 0.65), "np_ref": 0.575, "fl": None},
}
PAPER_RESOLUTION = 72


def runs(out):
    found = {}
    for summary in sorted(out.glob("*/summary.json")):
        m = re.fullmatch(r"(" + "|".join(CASES) + r")(\d+)", summary.parent.name)
        if not m:
            continue
        s = json.loads(summary.read_text())
        if s.get("status") != "completed":
            continue
        found.setdefault(m.group(1), []).append((int(m.group(2)), summary.parent, s))
    return {case: sorted(v, key=lambda r: r[0]) for case, v in found.items()}


def settled_down_flow(run_dir, s):
    """Fl from the downward flow only (Q_down) over the settled whole revolutions."""
    d = np.genfromtxt(run_dir / "tank.csv", delimiter=",", names=True)
    n = s["impeller_speed_rev_per_s"]
    d_imp = float(s["parameters"]["impeller.diameter"])
    first = math.ceil(n * s["settled_from_time"])
    last = math.floor(d["revolutions"][-1])
    keep = (d["revolutions"] >= first) & (d["revolutions"] < last)
    if not keep.any():
        return None
    return float(np.mean(d["Q_down"][keep])) / (n * d_imp**3)


def vessel_box_cells(parameters, resolution):
    """The vessel's lattice box at `resolution` cells per D (SceneRunner, VesselGeometry::boxSide): the
    diameter's cells plus a solid layer and a node each side across, the height's layers plus the bottom and
    the lid."""
    per_metre = resolution / float(parameters["flow.length"])
    side = math.ceil(float(parameters["domain.diameter"]) * per_metre - 1e-9) + 3
    return side * side * (round(float(parameters["domain.height"]) * per_metre) + 2)


def cost(s, ranks):
    steps = s["last_step"]
    per_step = s["loop_seconds"] / max(1, s["steps"])  # the last segment's rate, for a run restarted midway
    seconds = per_step * steps
    return {"steps": steps, "seconds": seconds, "core_hours": seconds * ranks / 3600.0,
            "ms_per_step": 1e3 * per_step, "mlups": s["domain_cells"] * 1e-6 / per_step}


def share(s, stage):
    """A stage's share of the time in stages (the slowest rank's), percent."""
    for entry in s.get("stages", []):
        if entry["name"] == stage:
            return f"{entry['percent']:.0f}"
    return "-"


def observed_order(h, f):
    """(order, limit) through three grids given coarse to fine (report_format.richardson); (None, None) where
    the sequence is not monotone or its order lies outside [0.5, 4] (not in the asymptotic range)."""
    result = richardson(h[2], h[1], h[0], f[2], f[1], f[0])
    return (None, None) if result is None else (result[1], result[0])


def main():
    out = pathlib.Path(sys.argv[1])
    ranks = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    found = runs(out)
    if not found:
        print(f"no completed run in {out}")
        return 1
    print(f"Runs on {ranks} ranks, each from rest; Np and Fl are means over the settled whole revolutions, ± their")
    print("spread from one revolution to the next. Fl is the net downward flow through the impeller's swept disc")
    print("just below the blades over N D^3 (Fl_down: the downward part only). Core-hours: ranks x wall time of")
    print("the time loop.\n")
    print("| case | cells per D | dx (mm) | cells | markers | steps per rev | revolutions (settled) | Np | Fl | "
          "Fl_down | ms per step | MLUPS | collide-and-stream, ibm-forcing (%) | wall (min) | core-hours |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    estimates = {}
    for case, rows in found.items():
        for res, run_dir, s in rows:
            c = cost(s, ranks)
            dt = s["units"]["dt"]
            steps_per_rev = 1.0 / (s["impeller_speed_rev_per_s"] * dt)
            print(f"| {CASES[case]['label']} | {res} | {number(144.0 / res)} | {s['domain_cells']} | "
                  f"{s['markers']} | {steps_per_rev:.0f} | {number(s['revolutions'])} ({s['settled_revolutions']}) | "
                  f"{s['power_number']:.3f} ± {s['power_number_std']:.3f} | "
                  f"{s['flow_number']:.3f} ± {s['flow_number_std']:.3f} | {number(settled_down_flow(run_dir, s))} | "
                  f"{c['ms_per_step']:.1f} | {c['mlups']:.1f} | {share(s, 'collide-and-stream')}, "
                  f"{share(s, 'ibm-forcing')} | {c['seconds'] / 60:.1f} | {c['core_hours']:.3f} |")
        if len(rows) >= 3:
            fine = rows[-3:]
            h = [1.0 / r for r, _, _ in fine]
            estimates[case] = {
                "np": observed_order(h, [s["power_number"] for _, _, s in fine]),
                "fl": observed_order(h, [s["flow_number"] for _, _, s in fine]),
                "grids": [r for r, _, _ in fine]}
    print()
    for case, e in estimates.items():
        for quantity, (p, f0) in (("Np", e["np"]), ("Fl", e["fl"])):
            grids = "/".join(str(g) for g in e["grids"])
            if p is None:
                print(f"- {CASES[case]['label']}, {quantity} over {grids} cells per D: not monotone, or an apparent order "
                      "outside [0.5, 4]: not in the asymptotic range, no limit extrapolated")
            else:
                print(f"- {CASES[case]['label']}, {quantity}: observed order {p:.2f} over {grids} cells per D, "
                      f"Richardson estimate {f0:.3f}")
    print()
    for case, rows in found.items():
        res, _, s = rows[-1]
        c = cost(s, ranks)
        scale = PAPER_RESOLUTION / res
        cells = vessel_box_cells(s["parameters"], PAPER_RESOLUTION)
        steps = c["steps"] * scale
        seconds = cells * steps / (c["mlups"] * 1e6)
        print(f"- {CASES[case]['label']} at the paper's {PAPER_RESOLUTION} cells per D, the same "
              f"{number(s['end_time'])} s: {cells / 1e6:.2f} million cells x {steps:.0f} steps; at the "
              f"{res}-cell run's {c['mlups']:.1f} million cell updates per second on {ranks} ranks "
              f"{seconds / 3600:.1f} h on {ranks} cores, {seconds * ranks / 3600:.1f} core-hours "
              f"(a 64-core node at the same rate per core: {seconds * ranks / 64 / 3600:.2f} h)")
    plot(out, found, estimates, ranks)
    return 0


def plot(out, found, estimates, ranks):
    figure, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for case, rows in found.items():
        res = np.array([r for r, _, _ in rows], dtype=float)
        npm = np.array([s["power_number"] for _, _, s in rows])
        nps = np.array([s["power_number_std"] for _, _, s in rows])
        flm = np.array([s["flow_number"] for _, _, s in rows])
        fls = np.array([s["flow_number_std"] for _, _, s in rows])
        hours = np.array([cost(s, ranks)["core_hours"] for _, _, s in rows])
        label = CASES[case]["label"]
        line = axes[0].errorbar(res, npm, yerr=nps, marker="o", capsize=3, label=label)[0]
        colour = line.get_color()
        lo, hi = CASES[case]["np"]
        axes[0].axhspan(lo, hi, color=colour, alpha=0.15)
        axes[1].errorbar(res, flm, yerr=fls, marker="o", capsize=3, color=colour, label=label)
        if CASES[case]["fl"]:
            axes[1].axhspan(*CASES[case]["fl"], color=colour, alpha=0.15)
        p, f0 = estimates.get(case, {}).get("np", (None, None))
        if p is not None:
            axes[0].axhline(f0, color=colour, linestyle="--", linewidth=1,
                            label=f"{label}: Richardson {f0:.2f} (order {p:.1f})")
        axes[2].loglog(hours, np.abs(npm - CASES[case]["np_ref"]) / CASES[case]["np_ref"], marker="o",
                       color=colour, label=label)
    axes[0].set_xlabel("cells per impeller diameter")
    axes[0].set_ylabel("power number Np")
    axes[0].set_title("Np (bands: the literature)")
    axes[1].set_xlabel("cells per impeller diameter")
    axes[1].set_ylabel("flow number Fl")
    axes[1].set_title("Fl (band: baffled literature)")
    axes[2].set_xlabel(f"core-hours ({ranks} ranks)")
    axes[2].set_ylabel("|Np - literature| / literature")
    axes[2].set_title("what accuracy costs")
    for a in axes:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(out / "resolution.png", dpi=120)

    figure, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex="col")
    for column, case in enumerate(("baffled", "unbaffled")):
        for res, run_dir, s in found.get(case, []):
            d = np.genfromtxt(run_dir / "revolutions.csv", delimiter=",", names=True)
            axes[0][column].plot(d["revolution"], d["Np"], marker=".", label=f"{res} cells per D")
            axes[1][column].plot(d["revolution"], d["kinetic_energy"], marker=".", label=f"{res} cells per D")
        axes[0][column].set_title(f"spin-up from rest, {CASES[case]['label']}")
        axes[0][column].axhspan(*CASES[case]["np"], color="grey", alpha=0.2)
        axes[0][column].set_ylabel("Np per revolution")
        axes[1][column].set_ylabel("mean kinetic energy (J/kg) per revolution")
        axes[1][column].set_xlabel("revolution")
        for a in (axes[0][column], axes[1][column]):
            a.grid(True, alpha=0.3)
            a.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(out / "spinUp.png", dpi=120)


if __name__ == "__main__":
    sys.exit(main())
