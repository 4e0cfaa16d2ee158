#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""The results of benchmarks/waterTunnel.sh: a Markdown table (stdout) and the PNGs in <out-dir>.

Usage: water_tunnel_report.py <out-dir>

Lengths in mm and times in s through the run's tunnel.lengthUnit and tunnel.velocityUnit; times are counted
from the release. The rag's "height" is its centroid's height above the release height.
"""
import json
import pathlib
import sys

from report_format import number

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "scripts" / "plots"))
import plot_rag_displacements  # noqa: E402  (the per-run plots scripts/run.sh draws)
import plot_slices  # noqa: E402

RUNS = [
    ("physical24", "physical Δρ (ρ* 0.03), 24 cells per L (2 mm, the paper's)"),
    ("physical20", "physical Δρ, 20 cells per L (2.4 mm)"),
    ("physical16", "physical Δρ, 16 cells per L (3 mm)"),
    ("trick1", "inertia ρ* 1 (the paper's trick), 16 cells per L"),
    ("trick10", "inertia ρ* 10 (the paper's trick), 16 cells per L"),
]
PAPER_CORE_HOURS = 17.0 * 24.0  # the paper: 17 hours on 24 processors for 2 s


class Run:
    def __init__(self, folder):
        self.folder = folder
        self.summary = json.loads((folder / "summary.json").read_text())
        p = self.summary["parameters"]
        self.mm = 1000.0 * p["tunnel.lengthUnit"]
        self.second = p["tunnel.velocityUnit"] / p["tunnel.lengthUnit"]  # L/U per s
        self.release = p.get("rag.releaseTime", 0.0)
        self.dt = self.summary["units"]["dt"]  # L/U per step
        self.rag = np.genfromtxt(folder / "rag.csv", delimiter=",", names=True)
        self.after = self.rag["t"] >= self.release
        self.t = (self.rag["t"] - self.release) / self.second  # s after the release

    def displacement(self, point, axis):
        column = self.rag[f"{point}_{axis}"]
        return self.mm * (column - np.interp(self.release, self.rag["t"], column))

    def settle_time(self):
        """Seconds after the release when the centroid, past its highest point, is back at the release height."""
        z = self.displacement("centroid", "z")
        peak = int(np.argmax(np.where(self.after, z, -np.inf)))
        below = np.nonzero((np.arange(len(z)) > peak) & (z <= 0.0))[0]
        return float(self.t[below[0]]) if len(below) else None


def table(runs):
    lines = ["| run | status | s after release | travel in the first second (mm) | highest rise (mm, at s) | "
             "back at release height (s) | travel at the end (mm) | drop at the end (mm) | max strain | "
             "penetrations | min gap to pole / walls (dx) | cells | steps | M cell updates / s | wall (min) | "
             "core-hours (paper: 408) |", "|" + "---|" * 16]
    for name, label in RUNS:
        if name not in runs:
            lines.append(f"| {label} | not run |" + " |" * 14)
            continue
        r = runs[name]
        s = r.summary
        contact = s.get("contact", {})
        rag = s.get("parts", {}).get("rag", {})
        wall = s.get("wall_seconds", 0.0)
        core_hours = wall * s.get("mpi_ranks", 1) / 3600.0
        lines.append(
            f"| {label} | {s.get('status')} | {number(s.get('simulated_after_release_s'))} | "
            f"{number(s.get('travel_first_second_mm'))} | {number(s.get('rise_max_mm'))} "
            f"({number(s.get('rise_max_after_s'), 2)}) | {number(r.settle_time(), 2)} | "
            f"{number(s.get('travel_final_mm'))} | {number(s.get('drop_final_mm'))} | "
            f"{number(rag.get('max_strain'), 2)} | {number(contact.get('penetrations'))} | "
            f"{number(contact.get('min_rigid_gap'), 2)} | {number(s.get('domain_cells'))} | {number(s.get('steps'))} | "
            f"{number(s.get('cell_updates_per_second', 0.0) / 1e6)} | {number(wall / 60.0, 3)} | "
            f"{number(core_hours, 2)} |")
    return "\n".join(lines)


def plot_travel(runs, names, path, title):
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for name in names:
        if name not in runs:
            continue
        r = runs[name]
        label = dict(RUNS)[name]
        axes[0].plot(r.t[r.after], r.displacement("centroid", "x")[r.after], label=label)
        axes[1].plot(r.t[r.after], r.displacement("centroid", "z")[r.after], label=label)
    axes[0].set_ylabel("streamwise travel (mm)")
    axes[1].set_ylabel("height above release (mm)")
    axes[1].set_xlabel("time after the release (s)")
    axes[0].set_title(title)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def slices(run):
    """(time after the release in s, step) of every slice the run wrote, in order."""
    found = []
    for f in run.folder.glob("slice_*.csv"):
        step = int(f.stem.split("_")[1])
        found.append(((step * run.dt - run.release) / run.second, step))
    return sorted(found)


def read_slice(run, step):
    d = np.genfromtxt(run.folder / f"slice_{step}.csv", delimiter=",", names=True)
    xs, zs = np.unique(d["x"]), np.unique(d["z"])
    i, k = np.searchsorted(xs, d["x"]), np.searchsorted(zs, d["z"])
    grid = {}
    for name in ("u_x", "u_z", "speed"):
        values = np.full((len(xs), len(zs)), np.nan)
        values[i, k] = d[name]
        grid[name] = values
    return xs, zs, grid


def mean_jet(run):
    """The mean of the slices after the release: x, z and the mean vertical velocity (in U)."""
    frames = [read_slice(run, step) for t, step in slices(run) if t > 0.0]
    if not frames:
        return None
    xs, zs = frames[0][0], frames[0][1]
    return xs, zs, np.mean([f[2]["u_z"] for f in frames], axis=0), len(frames)


def plot_jet(run, path):
    jet = mean_jet(run)
    if jet is None:
        return None
    xs, zs, uz, count = jet
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.5), gridspec_kw={"width_ratios": [3, 1]})
    lim = max(1e-6, float(np.max(np.abs(uz))))
    mesh = axes[0].pcolormesh(xs * run.mm, zs * run.mm, uz.T, shading="auto", cmap="RdBu_r", vmin=-lim, vmax=lim)
    axes[0].add_patch(plt.Circle((0, 0), 0.5 * run.summary["parameters"]["pole.diameter"] * run.mm, color="k"))
    axes[0].set_xlim(-50, 300)
    axes[0].set_aspect("equal")
    axes[0].set_xlabel("x (mm)")
    axes[0].set_ylabel("z (mm)")
    axes[0].set_title(f"mean vertical velocity u_z / U, {count} slices after the release")
    fig.colorbar(mesh, ax=axes[0])
    behind = (xs > 0.2) & (xs < 2.0)  # L behind the pole's axis
    profile = uz[behind].mean(axis=0)
    axes[1].plot(profile, zs * run.mm)
    axes[1].axvline(0, color="k", lw=0.5)
    axes[1].set_xlabel("mean u_z / U, 0.2-2 L behind")
    axes[1].set_ylabel("z (mm)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    near = (np.abs(zs) < 0.5)
    return float(uz[behind][:, near].mean())


def main():
    out = pathlib.Path(sys.argv[1])
    runs = {}
    for name, _ in RUNS:  # the runs that have ended
        path = out / name / "summary.json"
        if path.exists() and json.loads(path.read_text()).get("status") not in (None, "running"):
            runs[name] = Run(out / name)
    print(table(runs))
    best = next((runs[n] for n in ("physical24", "physical20", "physical16") if n in runs), None)
    if best is not None:
        plot_rag_displacements.plot(str(best.folder))  # <run>/displacements.png
        plot_slices.plot(str(best.folder))  # <run>/slices.png (Figure 5)
        jet = plot_jet(best, out / "jet.png")
        if jet is not None:
            print(f"\nMean vertical velocity 0.2-2 L behind the pole, |z| < 0.5 L, over the slices after the release "
                  f"({best.folder.name}): {jet:.4f} U")
    plot_travel(runs, ["physical16", "trick1", "trick10"], out / "trick.png",
                "the paper's trick: physical inertia against a raised one (16 cells per L)")
    plot_travel(runs, ["physical16", "physical20", "physical24"], out / "resolution.png",
                "the physical rag at three grids")
    return 0


if __name__ == "__main__":
    sys.exit(main())
