// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/core/LibraryThreads.h"

#include <unistd.h>

#include <cstdlib>

namespace pibm {

void limitLibraryThreads(char** argv) {
    if (std::getenv("OMP_THREAD_LIMIT") != nullptr) return;
    ::setenv("OMP_THREAD_LIMIT", "1", 1);
    ::setenv("OMP_NUM_THREADS", "1", 0);
    ::setenv("OPENBLAS_NUM_THREADS", "1", 0);
    ::execv("/proc/self/exe", argv);
    // Not replaced (no /proc): the run goes on with the libraries' own thread counts.
}

}  // namespace pibm
