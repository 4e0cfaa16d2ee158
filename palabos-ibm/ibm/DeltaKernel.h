// SPDX-License-Identifier: AGPL-3.0-or-later
// Discrete delta kernels of the immersed boundary, phi(r) with r in lattice units; the 3D kernel is
// the product phi(rx) phi(ry) phi(rz). Formulas: Peskin (2002) 4-point, the cosine 4-point kernel,
// Roma, Peskin & Berger (1999) 3-point, and the 2-point hat.
#pragma once

#include <string>

namespace pibm {

enum class KernelKind { Peskin4, Cosine4, Roma3, Hat2 };

KernelKind parseKernelKind(const std::string& name);  // peskin4|cosine4|roma3|hat2; std::invalid_argument
std::string toString(KernelKind kind);

class DeltaKernel {
public:
    explicit DeltaKernel(KernelKind kind = KernelKind::Peskin4) : kind_(kind) {}

    KernelKind kind() const { return kind_; }
    double operator()(double r) const;  // zero for |r| >= halfWidth()
    double halfWidth() const;           // 2, 2, 1.5, 1
    // Envelope of the fields around each block: a marker whose support touches a block's bulk has its
    // whole support within this many nodes of that bulk (twice the half width, rounded up).
    int envelopeWidth() const;

private:
    KernelKind kind_;
};

}  // namespace pibm
