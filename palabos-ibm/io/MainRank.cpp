// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/MainRank.h"

#include <mpi.h>

#include <stdexcept>
#include <string>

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

void onMainRankThenShare(const std::function<void()>& action) {
    std::string error;
    if (isMainRank()) {
        try {
            action();
        } catch (const std::exception& exception) {
            error = exception.what();
            if (error.empty()) error = "unknown error";
        }
    }
    int length = static_cast<int>(error.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (length == 0) return;
    error.resize(static_cast<std::size_t>(length));
    MPI_Bcast(error.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
    throw std::runtime_error(error);
}

}  // namespace pibm
