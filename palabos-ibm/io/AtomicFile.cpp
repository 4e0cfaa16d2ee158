// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/AtomicFile.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace pibm {

namespace {

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void fail(const std::string& path, const std::string& tmpPath, const std::string& what,
                       int error) {
    std::remove(tmpPath.c_str());
    throw std::runtime_error("writeFileAtomically: cannot " + what + " for '" + path +
                             "': " + std::strerror(error));
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
    const std::string tmpPath = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
    FilePtr file(std::fopen(tmpPath.c_str(), "wb"));
    if (!file) {
        const int error = errno;
        fail(path, tmpPath, "create '" + tmpPath + "'", error);
    }
    if (!content.empty() && std::fwrite(content.data(), 1, content.size(), file.get()) != content.size()) {
        const int error = errno;
        file.reset();
        fail(path, tmpPath, "write '" + tmpPath + "'", error);
    }
    if (std::fflush(file.get()) != 0 || ::fsync(::fileno(file.get())) != 0) {
        const int error = errno;
        file.reset();
        fail(path, tmpPath, "flush '" + tmpPath + "'", error);
    }
    if (std::fclose(file.release()) != 0) {
        const int error = errno;
        fail(path, tmpPath, "close '" + tmpPath + "'", error);
    }
    if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const int error = errno;
        fail(path, tmpPath, "rename '" + tmpPath + "' to it", error);
    }
}

}  // namespace pibm
