// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/rigid/SolidCore.h"

#include <mpi.h>

#include <cmath>

namespace pibm {
namespace {

// |a - b| along one axis, through the nearest periodic image when extent > 0.
double axisDistance(double a, double b, long extent) {
    double d = std::abs(a - b);
    if (extent > 0) d = std::min(d, static_cast<double>(extent) - d);
    return d;
}

}  // namespace

std::vector<NodeIndex> solidCoreNodes(const InsideTest& inside, const std::vector<Marker>& markers,
                                      double halfWidth, const plb::Box3D& box,
                                      const NodeIndex& periodicExtent) {
    std::vector<NodeIndex> nodes;
    for (plb::plint z = box.z0; z <= box.z1; ++z)
        for (plb::plint y = box.y0; y <= box.y1; ++y)
            for (plb::plint x = box.x0; x <= box.x1; ++x) {
                const Vec3 p{static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)};
                if (!inside(p[0], p[1], p[2])) continue;
                bool reached = false;
                for (const Marker& m : markers) {
                    bool within = true;
                    for (int a = 0; a < 3 && within; ++a)
                        within = axisDistance(p[a], m.position[a], periodicExtent[a]) < halfWidth;
                    if (within) {
                        reached = true;
                        break;
                    }
                }
                if (!reached) nodes.push_back({x, y, z});
            }
    return nodes;
}

SolidCore::SolidCore(std::vector<NodeIndex> nodes)
    : nodes_(std::make_shared<const std::vector<NodeIndex>>(std::move(nodes))) {}

SolidCore::~SolidCore() = default;

Vec3 SolidCore::apply() {
    auto removed = std::make_shared<std::vector<double>>(3 * nodes_->size(), 0.0);
    reset(removed);
    if (!removed->empty())
        MPI_Allreduce(MPI_IN_PLACE, removed->data(), static_cast<int>(removed->size()), MPI_DOUBLE, MPI_SUM,
                      MPI_COMM_WORLD);
    Vec3 force{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < nodes_->size(); ++i)
        for (int a = 0; a < 3; ++a) force[a] += (*removed)[3 * i + static_cast<std::size_t>(a)];
    return force;
}

}  // namespace pibm
