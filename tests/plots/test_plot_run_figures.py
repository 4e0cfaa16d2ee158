#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""scripts/plots/plot_slices.py and plot_rag_displacements.py on synthetic runs.

- plot_slices: two slices of a known speed field and a structure's points give slices.png; a run without
  slices draws nothing and exits 0; a summary without units.dt, or a slice without its speed column, gives
  exit status 1, a message naming the file, and no PNG.
- plot_rag_displacements: a rag moving 1 L downstream after its release gives displacements.png; a rag.csv
  without a tracked point's column, or a summary without tunnel.lengthUnit, gives exit status 1 naming the
  file and what is missing, and no PNG.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SLICES = os.path.join(ROOT, "scripts", "plots", "plot_slices.py")
DISPLACEMENTS = os.path.join(ROOT, "scripts", "plots", "plot_rag_displacements.py")
POINTS = ["centre", "corner_i0_j0", "corner_i1_j0", "corner_i0_j1", "corner_i1_j1", "edge_iMin", "edge_iMax",
          "edge_jMin", "edge_jMax"]


def run(script, folder):
    return subprocess.run([sys.executable, script, folder], capture_output=True, text=True)


def write(folder, name, text):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "w") as f:
        f.write(text)


def summary(**extra):
    s = {"program": "waterTunnel", "status": "completed", "units": {"dt": 0.01, "dx": 0.1},
         "part_order": ["pole", "rag"], "parts": {"pole": {"kind": "cylinder"}, "rag": {"kind": "sheet"}},
         "parameters": {"output.slicePosition": 0, "tunnel.lengthUnit": 0.048, "tunnel.velocityUnit": 0.45,
                        "rag.releaseTime": 1.0}}
    s.update(extra)
    return json.dumps(s)


def slice_csv(columns="x,z,u_x,u_y,u_z,speed"):
    rows = [columns]
    for x in np.arange(-1.0, 3.0, 0.1):
        for z in np.arange(-0.5, 0.5, 0.1):
            rows.append(f"{x:.3f},{z:.3f},1,0,0,{1.0 + 0.1 * x:.3f}")
    return "\n".join(rows) + "\n"


def parts_csv():
    rows = ["part,point,x,y,z", "0,0,0,0,0.05", "0,1,0,0.5,0.05"]  # the pole: one marker near the plane
    rows += [f"1,{k},{0.3 + 0.1 * k},0,0" for k in range(5)]
    return "\n".join(rows) + "\n"


def rag_csv(columns=None):
    names = columns or ["t"] + [f"{p}_{a}" for p in POINTS for a in "xyz"]
    rows = [",".join(names)]
    for t in np.arange(0.0, 3.0, 0.05):
        x = 0.5 + max(0.0, t - 1.0) * 0.5  # 1 L after 2 L/U from the release
        rows.append(",".join([f"{t:.3f}"] + [f"{x if n.endswith('_x') else 0.0:.6f}" for n in names[1:]]))
    return "\n".join(rows) + "\n"


class PlotSlices(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.folder = os.path.join(self.tmp.name, "run")
        self.png = os.path.join(self.folder, "slices.png")

    def tearDown(self):
        self.tmp.cleanup()

    def test_draws_the_slices_with_the_parts(self):
        write(self.folder, "summary.json", summary())
        for step in (100, 200):
            write(self.folder, f"slice_{step}.csv", slice_csv())
            write(self.folder, f"parts_{step}.csv", parts_csv())
        result = run(SLICES, self.folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.getsize(self.png) > 10000)

    def test_a_run_without_slices_draws_nothing(self):
        write(self.folder, "summary.json", summary())
        result = run(SLICES, self.folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("no slice", result.stdout)
        self.assertFalse(os.path.exists(self.png))

    def test_refuses_a_summary_without_the_time_step(self):
        write(self.folder, "summary.json", summary(units={}))
        write(self.folder, "slice_100.csv", slice_csv())
        result = run(SLICES, self.folder)
        self.assertEqual(result.returncode, 1)
        self.assertIn("summary.json", result.stderr)
        self.assertIn("units.dt", result.stderr)
        self.assertFalse(os.path.exists(self.png))

    def test_refuses_a_slice_without_speed(self):
        write(self.folder, "summary.json", summary())
        write(self.folder, "slice_100.csv", slice_csv("x,z,u_x,u_y,u_z,rho"))
        result = run(SLICES, self.folder)
        self.assertEqual(result.returncode, 1)
        self.assertIn("slice_100.csv", result.stderr)
        self.assertFalse(os.path.exists(self.png))


class PlotRagDisplacements(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.folder = os.path.join(self.tmp.name, "run")
        self.png = os.path.join(self.folder, "displacements.png")

    def tearDown(self):
        self.tmp.cleanup()

    def test_draws_the_tracked_points(self):
        write(self.folder, "summary.json", summary())
        write(self.folder, "rag.csv", rag_csv())
        result = run(DISPLACEMENTS, self.folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.getsize(self.png) > 10000)

    def test_refuses_a_series_without_a_tracked_point(self):
        write(self.folder, "summary.json", summary())
        names = ["t"] + [f"{p}_{a}" for p in POINTS if p != "edge_jMax" for a in "xyz"]
        write(self.folder, "rag.csv", rag_csv(names))
        result = run(DISPLACEMENTS, self.folder)
        self.assertEqual(result.returncode, 1)
        self.assertIn("rag.csv", result.stderr)
        self.assertIn("edge_jMax_x", result.stderr)
        self.assertFalse(os.path.exists(self.png))

    def test_refuses_a_summary_without_the_length_unit(self):
        s = json.loads(summary())
        del s["parameters"]["tunnel.lengthUnit"]
        write(self.folder, "summary.json", json.dumps(s))
        write(self.folder, "rag.csv", rag_csv())
        result = run(DISPLACEMENTS, self.folder)
        self.assertEqual(result.returncode, 1)
        self.assertIn("tunnel.lengthUnit", result.stderr)
        self.assertFalse(os.path.exists(self.png))


if __name__ == "__main__":
    unittest.main()
