// SPDX-License-Identifier: AGPL-3.0-or-later
// One thread per MPI rank in the libraries the solid calls. CHOLMOD's supernodal factorisation
// (SuiteSparse 5, Debian 12) opens its OpenMP loops with a fixed num_threads(4) that OMP_NUM_THREADS
// does not bound: with one rank per core the extra threads oversubscribe the cores, and even alone they
// slow the implicit solid (2.80 against 3.92 us per point and step at 2601 points, docs/solid.md). Only
// OMP_THREAD_LIMIT bounds them, and libgomp reads it when the program is loaded, so limitLibraryThreads
// starts the program again, once, with the same arguments and OMP_THREAD_LIMIT=1 (and OMP_NUM_THREADS,
// OPENBLAS_NUM_THREADS = 1 where unset): as its main's first call, before MPI or Palabos start. A run
// whose environment already sets OMP_THREAD_LIMIT (to any value) is left as it is: that is how to give a
// single rank more threads, or to run under a tool that /proc/self/exe would bypass (valgrind, ld.so).
#pragma once

namespace pibm {

void limitLibraryThreads(char** argv);

}  // namespace pibm
