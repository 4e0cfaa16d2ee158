// SPDX-License-Identifier: AGPL-3.0-or-later
// Whole-file replacement that readers never see half-written.
#pragma once

#include <string>

namespace pibm {

// Writes content to "<path>.tmp.<pid>", flushes it to disk and renames it over path, so that path holds
// either its old or its new content at every moment. Throws std::runtime_error naming the path on failure
// (the temporary file is removed then).
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace pibm
