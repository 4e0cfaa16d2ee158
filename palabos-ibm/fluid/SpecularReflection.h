// SPDX-License-Identifier: AGPL-3.0-or-later
// Free-slip wall as specular reflection on a layer of ghost nodes: the counterpart of Palabos'
// BounceBack with the normal components of the velocities reversed instead of all of them.
// The wall lies half-way between the ghost node and the first fluid node, as for bounce-back.
//
// Why not Palabos' own boundary::freeslip: in Palabos 1.5 its non-local completion reads neighbours
// across block boundaries inconsistently, so a free-slip face split between MPI ranks gives results
// that depend on the number of ranks (seen here: 1e-4 relative after 100 steps). This dynamics is
// purely local, so the fields are the same on any number of ranks.
#pragma once

#include "palabos-ibm/fluid/Palabos.h"

namespace pibm {

template <typename T, template <typename U> class Descriptor>
class SpecularReflection final : public plb::BounceBack<T, Descriptor> {
public:
    // normalAxes: bit a set when the wall normal has a component along axis a (an edge node of two
    // free-slip faces has two bits). Passed as T so that Palabos' one-parameter registry can build it.
    explicit SpecularReflection(T normalAxes = T())
        : plb::BounceBack<T, Descriptor>(T(1)), axes_(static_cast<int>(normalAxes)) {
        for (plb::plint i = 0; i < Descriptor<T>::q; ++i) {
            int c[3];
            for (int a = 0; a < 3; ++a) {
                c[a] = Descriptor<T>::c[i][a];
                if (axes_ & (1 << a)) c[a] = -c[a];
            }
            for (plb::plint j = 0; j < Descriptor<T>::q; ++j) {
                if (Descriptor<T>::c[j][0] == c[0] && Descriptor<T>::c[j][1] == c[1] &&
                    Descriptor<T>::c[j][2] == c[2]) {
                    mirror_[i] = j;
                }
            }
        }
    }
    SpecularReflection* clone() const override { return new SpecularReflection(*this); }
    int getId() const override { return id; }

    void collide(plb::Cell<T, Descriptor>& cell, plb::BlockStatistics&) override {
        T reflected[Descriptor<T>::q];
        for (plb::plint i = 0; i < Descriptor<T>::q; ++i) reflected[i] = cell[mirror_[i]];
        for (plb::plint i = 0; i < Descriptor<T>::q; ++i) cell[i] = reflected[i];
    }

    static int id;

private:
    int axes_;
    plb::plint mirror_[Descriptor<T>::q] = {};
};

template <typename T, template <typename U> class Descriptor>
int SpecularReflection<T, Descriptor>::id =
    plb::meta::registerOneParamDynamics<T, Descriptor, SpecularReflection<T, Descriptor>>(
        "PIBM_SpecularReflection");

}  // namespace pibm
