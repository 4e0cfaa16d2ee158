// SPDX-License-Identifier: AGPL-3.0-or-later
// Moments of the discrete delta kernels, at many offsets of the marker from the nodes.
// References (formulas: Peskin 2002 Acta Numerica 11, sec. 6; Roma, Peskin & Berger 1999 JCP 153):
//   sum_i phi(i - X) = 1 for every kernel and every X (partition of unity);
//   sum_i (i - X) phi(i - X) = 0 for Peskin 4-point, Roma 3-point and the hat (first moment);
//   sum_i phi(i - X)^2 = 3/8 for Peskin 4-point, for every X (Peskin's fourth condition);
//   sum_i phi(i - X)^2 = 1/2 for Roma 3-point (its construction condition).
// The cosine 4-point kernel satisfies only the zeroth moment exactly: its first moment is
// (1/4) sum (i - X) cos(pi (i - X)/2), which reaches about 0.021 (computed here; we bound it at 0.025),
// and its sum of squares is 3/8 as well (the cos terms of four nodes a quarter period apart cancel).
// Tolerance 1e-14: round-off of sums of four terms of order one.
#include <gtest/gtest.h>

#include <cmath>

#include "palabos-ibm/ibm/DeltaKernel.h"

namespace pibm {
namespace {

struct Moments {
    double zeroth = 0.0, first = 0.0, squares = 0.0;
};

Moments moments(const DeltaKernel& kernel, double x) {
    Moments m;
    for (int i = static_cast<int>(std::floor(x)) - 3; i <= static_cast<int>(std::floor(x)) + 3; ++i) {
        const double r = i - x;
        const double phi = kernel(r);
        m.zeroth += phi;
        m.first += r * phi;
        m.squares += phi * phi;
    }
    return m;
}

TEST(DeltaKernel, MomentsAtEveryOffset) {
    for (KernelKind kind : {KernelKind::Peskin4, KernelKind::Cosine4, KernelKind::Roma3, KernelKind::Hat2}) {
        const DeltaKernel kernel(kind);
        for (int s = 0; s <= 1000; ++s) {
            const double x = 3.0 + s / 1000.0 * 1.0 + 1e-3 * std::sin(7.0 * s);
            const Moments m = moments(kernel, x);
            EXPECT_NEAR(m.zeroth, 1.0, 1e-14) << toString(kind) << " x = " << x;
            if (kind == KernelKind::Cosine4) {
                EXPECT_LT(std::abs(m.first), 0.025) << "x = " << x;
                EXPECT_NEAR(m.squares, 3.0 / 8.0, 1e-14) << "x = " << x;
            } else {
                EXPECT_NEAR(m.first, 0.0, 1e-14) << toString(kind) << " x = " << x;
            }
            if (kind == KernelKind::Peskin4) {
                EXPECT_NEAR(m.squares, 3.0 / 8.0, 1e-14) << "x = " << x;
            }
            if (kind == KernelKind::Roma3) {
                EXPECT_NEAR(m.squares, 0.5, 1e-14) << "x = " << x;
            }
        }
    }
}

TEST(DeltaKernel, SupportAndEnvelope) {
    EXPECT_EQ(DeltaKernel(KernelKind::Peskin4).envelopeWidth(), 4);
    EXPECT_EQ(DeltaKernel(KernelKind::Cosine4).envelopeWidth(), 4);
    EXPECT_EQ(DeltaKernel(KernelKind::Roma3).envelopeWidth(), 3);
    EXPECT_EQ(DeltaKernel(KernelKind::Hat2).envelopeWidth(), 2);
    for (KernelKind kind : {KernelKind::Peskin4, KernelKind::Cosine4, KernelKind::Roma3, KernelKind::Hat2}) {
        const DeltaKernel kernel(kind);
        EXPECT_EQ(kernel(kernel.halfWidth()), 0.0);
        EXPECT_EQ(kernel(-kernel.halfWidth() - 0.1), 0.0);
        EXPECT_GT(kernel(0.0), 0.0);
        EXPECT_EQ(parseKernelKind(toString(kind)), kind);
    }
    EXPECT_THROW(parseKernelKind("gauss"), std::invalid_argument);
}

}  // namespace
}  // namespace pibm
