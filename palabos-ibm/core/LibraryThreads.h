// SPDX-License-Identifier: AGPL-3.0-or-later
// One thread per MPI rank in the libraries the solid calls. CHOLMOD's supernodal factorisation
// (SuiteSparse 5, Debian 12) opens its OpenMP loops with a fixed num_threads(4) that OMP_NUM_THREADS
// does not bound: with one rank per core the extra threads oversubscribe the cores and slow the
// implicit solid by 30-40 %. Only OMP_THREAD_LIMIT bounds them, and libgomp reads it when the program
// is loaded, so limitLibraryThreads sets it (and OMP_NUM_THREADS, OPENBLAS_NUM_THREADS where unset) to
// 1 and starts the program again, once, with the same arguments: before MPI or Palabos start, as its
// main's first call. A run whose environment already sets OMP_THREAD_LIMIT (to any value) is left as it
// is; that is how to give a single rank more threads.
#pragma once

namespace pibm {

void limitLibraryThreads(char** argv);

}  // namespace pibm
