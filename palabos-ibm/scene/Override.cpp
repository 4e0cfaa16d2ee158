// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/scene/Override.h"

#include <string_view>

#include "palabos-ibm/scene/SceneError.h"
#include "palabos-ibm/scene/SceneSchema.h"
#include "palabos-ibm/scene/TextUtil.h"

namespace pibm {

namespace {

const char* const commandLine = "command line";
const char* const form = "key=value, with a dotted key such as flow.Re=100";

}  // namespace

Override parseOverride(const std::string& arg) {
    const auto equals = arg.find('=');
    if (equals == std::string::npos) {
        throw SceneError(commandLine, "", arg, "an override needs '=' between key and value", form);
    }
    Override result{scene_detail::trimmed(std::string_view(arg).substr(0, equals)),
                    scene_detail::trimmed(std::string_view(arg).substr(equals + 1))};
    if (result.path.empty()) {
        throw SceneError(commandLine, "", arg, "the override has no key before '='", form);
    }
    if (!isValidScenePath(result.path)) {
        throw SceneError(commandLine, result.path, result.value,
                         "the key is not a dotted path of element names", form);
    }
    if (result.value.empty()) {
        throw SceneError(commandLine, result.path, "", "the override has no value after '='", form);
    }
    return result;
}

bool looksLikeOverride(const std::string& arg) {
    const auto equals = arg.find('=');
    if (equals == std::string::npos) {
        return false;
    }
    const std::string key = scene_detail::trimmed(std::string_view(arg).substr(0, equals));
    return !key.empty() && key.find_first_of("/\\") == std::string::npos;
}

}  // namespace pibm
