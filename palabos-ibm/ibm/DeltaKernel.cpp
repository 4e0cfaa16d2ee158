// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/ibm/DeltaKernel.h"

#include <cmath>
#include <stdexcept>

namespace pibm {

KernelKind parseKernelKind(const std::string& name) {
    if (name == "peskin4") return KernelKind::Peskin4;
    if (name == "cosine4") return KernelKind::Cosine4;
    if (name == "roma3") return KernelKind::Roma3;
    if (name == "hat2") return KernelKind::Hat2;
    throw std::invalid_argument("unknown delta kernel '" + name + "' (peskin4, cosine4, roma3, hat2)");
}

std::string toString(KernelKind kind) {
    switch (kind) {
        case KernelKind::Peskin4:
            return "peskin4";
        case KernelKind::Cosine4:
            return "cosine4";
        case KernelKind::Roma3:
            return "roma3";
        case KernelKind::Hat2:
            return "hat2";
    }
    return "?";
}

double DeltaKernel::halfWidth() const {
    switch (kind_) {
        case KernelKind::Peskin4:
        case KernelKind::Cosine4:
            return 2.0;
        case KernelKind::Roma3:
            return 1.5;
        case KernelKind::Hat2:
            return 1.0;
    }
    return 2.0;
}

int DeltaKernel::envelopeWidth() const {
    return static_cast<int>(std::ceil(2.0 * halfWidth()));
}

double DeltaKernel::operator()(double r) const {
    const double a = std::abs(r);
    constexpr double pi = 3.14159265358979323846;
    switch (kind_) {
        case KernelKind::Peskin4:
            if (a <= 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
            if (a < 2.0) return (5.0 - 2.0 * a - std::sqrt(std::max(0.0, -7.0 + 12.0 * a - 4.0 * a * a))) / 8.0;
            return 0.0;
        case KernelKind::Cosine4:
            return a < 2.0 ? 0.25 * (1.0 + std::cos(0.5 * pi * a)) : 0.0;
        case KernelKind::Roma3:
            if (a <= 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
            if (a < 1.5)
                return (5.0 - 3.0 * a - std::sqrt(std::max(0.0, 1.0 - 3.0 * (1.0 - a) * (1.0 - a)))) / 6.0;
            return 0.0;
        case KernelKind::Hat2:
            return a < 1.0 ? 1.0 - a : 0.0;
    }
    return 0.0;
}

}  // namespace pibm
