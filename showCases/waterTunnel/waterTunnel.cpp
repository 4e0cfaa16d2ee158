// SPDX-License-Identifier: AGPL-3.0-or-later
// waterTunnel: the paper's Case 2. A rag (a square flexible sheet) clamped along its leading edge to a
// horizontal flagpole across the centre of a water tunnel is released into the stream; its weight (Fr) pulls
// it down, the pole's wake lifts and pushes it. Non-dimensional scene: lengths in the rag's length L, times
// in L/U (waterTunnel.xml and README.md give the physical set). A composed scene of two parts, the pole and
// the rag, in one immersed boundary. The rag's series (rag.csv: its centre, corners and edge midpoints, the
// displacements a digital image correlation measures) come from the runner; this program adds what the
// paper observed, in physical units through tunnel.lengthUnit and tunnel.velocityUnit:
//   summary.json  reynolds, froude, travel_first_second_mm (the centroid's streamwise travel in the first
//                 second after the release), rise_max_mm (its highest point above the release height) and
//                 when, drop_final_mm, travel_final_mm, each tracked point's displacement from the release to
//                 the end (tracked_points_displacement_mm: x, y, z), the pole's drag coefficient while the
//                 rag is clamped
//
//   waterTunnel [scene.xml] [section.key=value ...] [--dry-run] [--help]
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "palabos-ibm/analysis/SeriesStatistics.h"
#include "palabos-ibm/runner/FlappingAnalysis.h"
#include "palabos-ibm/runner/SceneRunner.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"

namespace {

using namespace pibm;

void analyse(SceneRun& run) {
    const Scene& scene = run.scene();
    const double mm = 1000.0 * scene.real("tunnel.lengthUnit");                                 // mm per L
    const double second = scene.real("tunnel.velocityUnit") / scene.real("tunnel.lengthUnit");  // L/U per s
    const ProbeSeries& rag = run.probes().at("rag.csv");
    const std::vector<double> t = rag.column("t"), x = rag.column("centroid_x"), z = rag.column("centroid_z");
    const double release = scene.has("rag.releaseTime") ? scene.real("rag.releaseTime") : 0.0;
    Json& s = run.summary();
    s["reynolds"] = scene.real("flow.Re");
    s["froude"] = scene.real("flow.Fr");
    s["release_time_s"] = release / second;
    if (t.empty() || t.back() <= release) {
        s["travel_first_second_mm"] = Json();
        return;
    }
    const double x0 = valueAt(t, x, release), z0 = valueAt(t, z, release);
    s["travel_first_second_mm"] =
        t.back() >= release + second ? Json(mm * (valueAt(t, x, release + second) - x0)) : Json();
    double rise = 0.0, riseTime = release;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= release && z[i] - z0 > rise) {
            rise = z[i] - z0;
            riseTime = t[i];
        }
    s["rise_max_mm"] = mm * rise;
    s["rise_max_after_s"] = (riseTime - release) / second;
    s["travel_final_mm"] = mm * (x.back() - x0);
    // What a DIC measures: each tracked point's displacement from the release to the end, x, y, z in mm.
    Json tracked = Json::object();
    for (const char* point : {"centre", "corner_i0_j0", "corner_i1_j0", "corner_i0_j1", "corner_i1_j1",
                              "edge_iMin", "edge_iMax", "edge_jMin", "edge_jMax"}) {
        Json d = Json::array();
        for (const char* axis : {"_x", "_y", "_z"}) {
            const std::vector<double> c = rag.column(std::string(point) + axis);
            d.push_back(mm * (c.back() - valueAt(t, c, release)));
        }
        tracked[point] = d;
    }
    s["tracked_points_displacement_mm"] = tracked;
    s["drop_final_mm"] = mm * (z0 - z.back());
    s["simulated_after_release_s"] = (t.back() - release) / second;
    // The pole's drag while the rag is clamped, over 1/2 rho U^2 D l (l: its length).
    const RigidPart& pole = run.rigidPart("pole");
    const double d = pole.diameter / run.frame().cellsPerUnit, l = scene.real("pole.length");
    const ProbeSeries& loads = run.probes().at("pole.csv");
    const ColumnStatistics clamped = loads.statistics("force_x", 0.5 * release, release);
    s["pole_drag_coefficient_clamped"] = clamped.count > 0 ? Json(clamped.mean / (0.5 * d * l)) : Json();
    run.log().info("rag: " + std::to_string(mm * (x.back() - x0)) + " mm downstream and " +
                   std::to_string(mm * (z0 - z.back())) + " mm down after " +
                   std::to_string((t.back() - release) / second) + " s; highest " +
                   std::to_string(mm * rise) + " mm above its release height");
}

int run(int argc, char** argv) {
    ShowCase s;
    s.program = "waterTunnel";
    s.description = "A rag released from a flagpole in a water tunnel (the paper's Case 2).";
    s.declare = [](SceneSchema& schema) {
        schema.real("tunnel.lengthUnit")
            .greaterThan(0)
            .byDefault("0.048")
            .describe("L in metres, for the summary's mm (the rag's length)");
        schema.real("tunnel.velocityUnit")
            .greaterThan(0)
            .byDefault("0.45")
            .describe("U in m/s, for the summary's seconds (the tunnel's mean velocity)");
    };
    s.check = [](const SceneRun& run) {
        (void)run.rigidPart("pole");
        requireTrackedPoint(run, "rag", "centre");
    };
    s.analyse = analyse;
    return runScene(argc, argv, s);
}

}  // namespace

int main(int argc, char** argv) {
    return pibm::runShowCase(argc, argv, run);
}
