#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""plot_rag_displacements.py <results dir>: displacements.png of a waterTunnel run, what the experiment's
digital image correlation measured: the displacement in x (streamwise), y and z of the rag's tracked points
(its centre, the four corners and the four edge midpoints) against the time after the release.

From rag.csv (t, <point>_x, <point>_y, <point>_z in L and L/U) and summary.json's parameters
(rag.releaseTime, tunnel.lengthUnit in m, tunnel.velocityUnit in m/s): millimetres and seconds.
"""
import os

import pibm_plots
from pibm_plots import InputError, plt

USAGE = "usage: plot_rag_displacements.py <results dir>   (reads rag.csv and summary.json there)"
POINTS = ["centre", "corner_i0_j0", "corner_i1_j0", "corner_i0_j1", "corner_i1_j1", "edge_iMin", "edge_iMax",
          "edge_jMin", "edge_jMax"]


def parameter(summary, key, path):
    value = summary.get("parameters", {}).get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"{path}: parameters.{key} is {value!r}, a number is needed (a waterTunnel run?)")
    return float(value)


def plot(results):
    if not os.path.isdir(results):
        raise InputError(f"{results}: no such directory")
    summary_path = os.path.join(results, "summary.json")
    summary = pibm_plots.read_summary(summary_path)
    mm = 1000.0 * parameter(summary, "tunnel.lengthUnit", summary_path)
    per_second = parameter(summary, "tunnel.velocityUnit", summary_path) / (mm / 1000.0)
    release = parameter(summary, "rag.releaseTime", summary_path)
    path = os.path.join(results, "rag.csv")
    columns = ["t"] + [f"{p}_{a}" for p in POINTS for a in "xyz"]
    series = dict(zip(columns, pibm_plots.read_series(path, columns)))
    t = series["t"]
    after = t >= release
    if after.sum() < 2:
        raise InputError(f"{path}: fewer than two samples after the release at t = {release} L/U")
    seconds = (t[after] - release) / per_second
    figure, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for axis, ax in zip("xyz", axes):
        for point in POINTS:
            values = series[f"{point}_{axis}"][after]
            ax.plot(seconds, mm * (values - values[0]), lw=2.0 if point == "centre" else 1.0,
                    label=point.replace("_", " "))
        ax.set_ylabel(f"displacement {axis} (mm)")
        ax.grid(alpha=0.3)
    axes[0].set_title("the rag's tracked points after the release (x streamwise, z up)")
    axes[0].legend(fontsize=7, ncol=3)
    axes[-1].set_xlabel("time after the release (s)")
    figure.tight_layout()
    out = os.path.join(results, "displacements.png")
    pibm_plots.save(figure, out)
    return out


if __name__ == "__main__":
    pibm_plots.main(plot, USAGE)
