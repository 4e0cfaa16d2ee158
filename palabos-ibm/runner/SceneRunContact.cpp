// SPDX-License-Identifier: AGPL-3.0-or-later
// SceneRun: the contact stage (SceneContact.h), its series and its checkpointed state.
#include "palabos-ibm/fsi/FlexibleStructure.h"
#include "palabos-ibm/fsi/FsiCoupling.h"
#include "palabos-ibm/io/MainRank.h"
#include "palabos-ibm/io/StateArchive.h"
#include "palabos-ibm/runner/SceneContact.h"
#include "palabos-ibm/runner/SceneRunner.h"

#include <algorithm>

namespace pibm {

void SceneRun::readContact() {
    const bool domain = context_.scene().string("domain.shape") != "none";  // a solid-only scene has no walls
    const std::vector<ContactWall> walls =
        domain ? contactWalls(layout_, boundaries_, vessel_, frame_.cellsPerUnit * frame_.lengthUnit,
                              structureOrigin_)
               : std::vector<ContactWall>{};
    contact_ = SceneContact::fromScene(context_.scene(), frame_, rigid_, flexible_,
                                       ibmParameters_.kernel.halfWidth(), structureOrigin_, walls);
}

void SceneRun::addContactStage() {
    if (!contact_) return;
    context_.pipeline().add("contact", contact_->describe(), [this](long step) {
        const double t = time(step);
        std::vector<ContactStructureState> states(flexible_.size());
        for (std::size_t s = 0; s < flexible_.size(); ++s) {
            const FlexiblePart& f = flexible_[s];
            ContactStructureState& state = states[s];
            state.structure = coupling_ ? &coupling_->structures().at(s) : &solids_.at(s);
            state.present = present(f, t);
            state.held = coupling_ && t <= f.holdUntil + 1e-12;
            state.released = released_[s];
            const int n = state.structure->pointCount();
            if (coupling_ && state.present && forcesStep_ == step)
                state.otherForce =
                    coupling_->fluidForcePerArea(static_cast<int>(s), forces_, rigidMarkers_.size());
            if (otherForces_[s].cols() == n) {
                if (state.otherForce.cols() == n)
                    state.otherForce += otherForces_[s];
                else
                    state.otherForce = otherForces_[s];
            }
        }
        const double dt = coupling_ ? coupling_->frame().dtStar() : solidTimeStep_;
        contact_->step(states, rigid_, step, dt, frame_.latticeVelocity);
    });
    std::vector<std::string> columns = SceneContact::seriesColumns();
    std::vector<std::size_t> parts;
    for (std::size_t i = 0; i < rigid_.size(); ++i)
        if (contact_->rigidTakesPart(i)) {
            parts.push_back(i);
            for (const char* c : {"_force_x", "_force_y", "_force_z", "_torque_x", "_torque_y", "_torque_z"})
                columns.push_back(rigid_[i].name + c);
        }
    probes_.add("contact.csv", columns, probeEvery_, [this, parts](long) {
        std::vector<double> row = contact_->seriesRow();
        for (std::size_t i : parts) {
            const ContactPartLoad& l = contact_->loads()[i];
            for (std::size_t a = 0; a < 3; ++a) row.push_back(frame_.forceToScene(l.force[a]));
            for (std::size_t a = 0; a < 3; ++a) row.push_back(frame_.torqueToScene(l.torque[a]));
        }
        return row;
    });
}

void SceneRun::registerContactState() {
    if (!contact_) return;
    registry_.add(
        "contact",
        [this](const std::string& dir) {
            onMainRankThenShare([&] {
                StateWriter out;
                contact_->save(out);
                out.save(dir + "/contact.bin");
            });
        },
        [this](const std::string& dir) {
            StateReader in(dir + "/contact.bin");
            contact_->load(in);
            in.finish();
        },
        // Contact holds state only once a structure is in the flow: a spin-up without structures has none.
        [this](double t) { return anyStructurePresent(t); });
}

}  // namespace pibm
