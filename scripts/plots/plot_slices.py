#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""plot_slices.py <results dir>: slices.png, the run's mid-plane slices with the parts drawn in (the paper's
Figures 5 and 6: the water tunnel's and the stirred tank's snapshots).

One panel per slice the run wrote (output.sliceTimes: slice_<step>.csv with the plane's two coordinates,
u_x, u_y, u_z and speed), at most six, evenly chosen: the speed over the plane, the rigid parts' markers within
two lattice spacings of it and every point of the structures projected onto it (parts_<step>.csv: part,
point, x, y, z; which parts are structures from summary.json's part_order and parts). The time of a slice is its step
times the time step of summary.json (units.dt, in the scene's time unit: s for a physical scene, L/U
otherwise). In the scene's units, the speed in the scene's velocity unit.
"""
import glob
import os
import re

import numpy as np

import pibm_plots
from pibm_plots import InputError, plt

USAGE = "usage: plot_slices.py <results dir>   (reads slice_<step>.csv, parts_<step>.csv and summary.json there)"
MOST = 6


def read_slice(path):
    """The plane's two coordinate names, their values and the speed on the grid they span."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    if len(header) < 6 or header[-1] != "speed":
        raise InputError(f"{path}: expected the columns <a>,<b>,u_x,u_y,u_z,speed, found {','.join(header)}")
    a, b, speed = pibm_plots.read_series(path, [header[0], header[1], "speed"])
    xs, ys = np.unique(a), np.unique(b)
    grid = np.full((len(xs), len(ys)), np.nan)
    grid[np.searchsorted(xs, a), np.searchsorted(ys, b)] = speed
    return header[0], header[1], xs, ys, grid


def plot(results):
    if not os.path.isdir(results):
        raise InputError(f"{results}: no such directory")
    summary_path = os.path.join(results, "summary.json")
    summary = pibm_plots.read_summary(summary_path)
    units = summary.get("units")
    if not isinstance(units, dict) or not isinstance(units.get("dt"), (int, float)):
        raise InputError(f"{summary_path}: no units.dt (did the run start?)")
    dt, dx = float(units["dt"]), float(units.get("dx", 0.0))
    files = sorted(glob.glob(os.path.join(results, "slice_*.csv")),
                   key=lambda p: int(re.search(r"slice_(\d+)\.csv$", p).group(1)))
    if not files:  # a run that ended before its first slice time: nothing to draw
        print(f"{results}: no slice_<step>.csv (output.sliceTimes within the run), no slices.png")
        return None
    if len(files) > MOST:
        files = [files[int(round(k))] for k in np.linspace(0, len(files) - 1, MOST)]
    slices = [read_slice(p) for p in files]
    a, b, xs, ys, _ = slices[0]
    normal = ({"x", "y", "z"} - {a, b}).pop()
    vmax = max(float(np.nanpercentile(s[4], 99)) for s in slices)
    wide = (xs[-1] - xs[0]) > 1.5 * (ys[-1] - ys[0])
    rows, cols = (len(slices), 1) if wide else ((len(slices) + 1) // 2, min(2, len(slices)))
    size = (9, 1.0 + (0.7 + 7.5 * (ys[-1] - ys[0]) / (xs[-1] - xs[0])) * rows) if wide else (4.2 * cols, 4.2 * rows)
    figure, axes = plt.subplots(rows, cols, figsize=size, squeeze=False, constrained_layout=True)
    plane = summary.get("parameters", {}).get("output.slicePosition", 0.0)
    # The structures (sheets, filaments) drawn whole, projected onto the plane; the rigid parts near it only.
    order, described = summary.get("part_order", []), summary.get("parts", {})
    sheets = [k for k, name in enumerate(order) if described.get(name, {}).get("kind") in ("sheet", "filament")]
    for ax, path, (_, _, xs, ys, grid) in zip(axes.flat, files, slices):
        step = int(re.search(r"slice_(\d+)\.csv$", path).group(1))
        mesh = ax.pcolormesh(xs, ys, grid.T, shading="auto", cmap="viridis", vmin=0.0, vmax=vmax)
        parts = os.path.join(results, f"parts_{step}.csv")
        if os.path.isfile(parts):
            part, pa, pb, pn = pibm_plots.read_series(parts, ["part", a, b, normal])
            near = np.abs(pn - float(plane)) <= 2.0 * dx if dx > 0 else np.ones_like(pn, dtype=bool)
            flexible = np.isin(part, sheets)
            ax.plot(pa[near & ~flexible], pb[near & ~flexible], "w.", ms=1.0)
            ax.plot(pa[flexible], pb[flexible], ".", color="tab:red", ms=1.5)
        ax.set_aspect("equal")
        ax.set_title(f"t = {step * dt:.4g}", fontsize=9)
        ax.set_xlabel(a)
        ax.set_ylabel(b)
    for ax in list(axes.flat)[len(slices):]:
        ax.set_visible(False)
    figure.colorbar(mesh, ax=axes, label="speed", shrink=0.8 if not wide else 0.5)
    figure.suptitle(f"{summary.get('program', '')}: speed on the plane {normal} = {plane}; rigid parts' markers near it "
                    "(white), the structures' points projected (red)", fontsize=9)
    out = os.path.join(results, "slices.png")
    pibm_plots.save(figure, out)
    return out


if __name__ == "__main__":
    pibm_plots.main(plot, USAGE)
