// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/MainRank.h"

#include <mpi.h>

namespace pibm {

bool isMainRank() {
    int initialized = 0;
    int finalized = 0;
    MPI_Initialized(&initialized);
    MPI_Finalized(&finalized);
    if (!initialized || finalized) return true;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    return rank == 0;
}

}  // namespace pibm
