// SPDX-License-Identifier: AGPL-3.0-or-later
// Which process prints: rank 0 of MPI_COMM_WORLD (Palabos' main processor).
#pragma once

namespace pibm {

// True on rank 0 of MPI_COMM_WORLD, and in a process where MPI is not (or no longer) initialised.
bool isMainRank();

}  // namespace pibm
