#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""The table of benchmarks/stirredTankContact.sh: one row per run from its summary.json (Markdown), and
rags.png: per rag its height above the bottom, its distance from the axis and its flatness (vector area over
area: 1 flat, toward 0 folded) against time, Sim 1, 2 and 3 side by side (from the runs' rag1.csv, rag2.csv).

Usage: stirred_tank_contact_report.py <out-dir>
"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from report_format import number  # noqa: E402

RUNS = [
    ("sim1", "Sim 1: rags phi 100 N/m, zeta 1e-6 N m, drho 10 kg/m^2"),
    ("sim2", "Sim 2: rags phi 1 N/m, zeta 1e-8 N m, drho 10 kg/m^2, 4 points per cell"),
    ("sim2Default", "Sim 2 with the default 2 points per cell"),
    ("sim3", "Sim 3: as Sim 1, neutrally buoyant (drho 0)"),
    ("noRags", "no rags"),
    ("nearBlades", "rags beside the blades (0.4 s)"),
    ("farFromBlades", "rags near the bottom (0.4 s)"),
]


def stage(summary, name):
    for s in summary.get("stages", []):
        if s["name"] == name:
            return s
    return None


def row(name, label, summary):
    contact = summary.get("contact", {})
    steps = max(1, summary.get("steps", 1))
    points = sum(p.get("points", 0) for p in summary.get("parts", {}).values() if "material" in p)
    c = stage(summary, "contact")
    per_step_ms = 1e3 * c["seconds"] / c["calls"] if c else None
    per_point_us = 1e6 * c["seconds"] / c["calls"] / points if c and points else None
    loop_ms = 1e3 * summary.get("loop_seconds", 0.0) / steps
    np_ = summary.get("power_number")
    fl = summary.get("flow_number")
    rags = [p for p in summary.get("parts", {}).values() if "material" in p]
    strain = max((p.get("max_strain") or 0.0 for p in rags), default=None) if rags else None
    heights = ", ".join(number(p.get("height_above_bottom")) for p in rags if "height_above_bottom" in p) or "-"
    flat = ", ".join(number(p.get("final_flatness"), 2) for p in rags if "final_flatness" in p) or "-"
    return (f"| {label} | {summary.get('status')} | {number(summary.get('revolutions'))} | "
            f"{number(summary.get('settled_revolutions'))} | "
            f"{number(np_)} ± {number(summary.get('power_number_std'), 2)} | "
            f"{number(fl)} ± {number(summary.get('flow_number_std'), 2)} | "
            f"{number(contact.get('penetrations'))} | {number(contact.get('inside_rigid'))} | "
            f"{number(contact.get('min_rigid_gap'))} | {number(contact.get('min_structure_gap'))} | "
            f"{number(contact.get('min_self_gap'))} | {number(contact.get('steps_in_contact'))} | "
            f"{points} | {number(per_step_ms)} | {number(per_point_us)} | "
            f"{number(c['percent'] if c else None, 2)} | {number(loop_ms)} | {number(strain, 2)} | {heights} | "
            f"{flat} |")


def plot_rags(out):
    """rags.png: the material sets side by side."""
    sims = [(n, label) for n, label in RUNS if n in ("sim1", "sim2", "sim3") and (out / n / "rag1.csv").exists()]
    if not sims:
        return
    figure, axes = plt.subplots(3, 2, figsize=(10, 8), sharex=True)
    for column, rag in enumerate(("rag1", "rag2")):
        for name, label in sims:
            d = np.genfromtxt(out / name / f"{rag}.csv", delimiter=",", names=True)
            if "present" in d.dtype.names:
                d = d[d["present"] > 0]
            radius = np.hypot(d["centroid_x"], d["centroid_y"])
            for row, values in enumerate((d["centroid_z"], radius, d["flatness"])):
                axes[row][column].plot(d["t"], values, label=label.split(":")[0])
        axes[0][column].set_title(f"{rag} ({'on the axis' if rag == 'rag1' else 'below a blade tip'})")
        axes[0][column].set_ylabel("height above the bottom (m)")
        axes[1][column].set_ylabel("distance from the axis (m)")
        axes[2][column].set_ylabel("flatness")
        axes[2][column].set_xlabel("t (s)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(out / "rags.png", dpi=120)
    plt.close(figure)


def main():
    out = pathlib.Path(sys.argv[1])
    print("| run | status | revolutions | settled revolutions | Np | Fl | penetrations | inside rigid | "
          "min gap to rigid / walls (dx) | min gap between rags (dx) | min self gap (dx) | steps in contact | "
          "rag points | contact ms / step | contact µs / point / step | contact % of step | step ms | "
          "rags' max strain | rags' final height above the bottom (m) | rags' final flatness |")
    print("|" + "---|" * 20)
    for name, label in RUNS:
        path = out / name / "summary.json"
        if path.exists():
            print(row(name, label, json.loads(path.read_text())))
        else:
            print(f"| {label} | not run |" + " |" * 18)
    plot_rags(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
