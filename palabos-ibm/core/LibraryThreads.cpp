// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/core/LibraryThreads.h"

#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace pibm {

void limitLibraryThreads(char** argv) {
    if (std::getenv("OMP_THREAD_LIMIT") != nullptr) return;
    // The new environment is handed to the new image only: if it cannot start (no /proc), this process
    // goes on unchanged, with the libraries' own thread counts, and its reports say so.
    std::vector<std::string> variables;
    for (char** e = environ; *e != nullptr; ++e) variables.emplace_back(*e);
    variables.emplace_back("OMP_THREAD_LIMIT=1");
    if (std::getenv("OMP_NUM_THREADS") == nullptr) variables.emplace_back("OMP_NUM_THREADS=1");
    if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) variables.emplace_back("OPENBLAS_NUM_THREADS=1");
    std::vector<char*> environment;
    for (std::string& v : variables) environment.push_back(v.data());
    environment.push_back(nullptr);
    ::execve("/proc/self/exe", argv, environment.data());
}

}  // namespace pibm
