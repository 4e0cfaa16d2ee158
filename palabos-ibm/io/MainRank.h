// SPDX-License-Identifier: AGPL-3.0-or-later
// Which process prints: rank 0 of MPI_COMM_WORLD (Palabos' main processor).
#pragma once

#include <functional>

namespace pibm {

// True on rank 0 of MPI_COMM_WORLD, and in a process where MPI is not (or no longer) initialised.
bool isMainRank();

// Collective: runs `action` on rank 0 only; an exception there is rethrown, with its message, as a
// std::runtime_error on every rank, so that a failed write cannot leave the other ranks waiting.
void onMainRankThenShare(const std::function<void()>& action);

}  // namespace pibm
