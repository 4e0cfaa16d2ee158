// SPDX-License-Identifier: AGPL-3.0-or-later
#include <gtest/gtest.h>

#include "palabos-ibm/scene/SceneError.h"

namespace pibm {
namespace {

TEST(SceneError, MessageHasEveryPart) {
    const SceneError error("cylinder.xml", "flow.Re", "-3", "too small", "a real number > 0");
    EXPECT_STREQ(error.what(), "cylinder.xml: flow.Re = '-3': too small (allowed: a real number > 0)");
    EXPECT_EQ(error.file(), "cylinder.xml");
    EXPECT_EQ(error.key(), "flow.Re");
    EXPECT_EQ(error.value(), "-3");
    EXPECT_EQ(error.problem(), "too small");
    EXPECT_EQ(error.allowed(), "a real number > 0");
}

TEST(SceneError, MessageLeavesOutEmptyParts) {
    EXPECT_STREQ(SceneError("a.xml", "flow.Re", "", "missing required element", "a real number").what(),
                 "a.xml: flow.Re: missing required element (allowed: a real number)");
    EXPECT_STREQ(SceneError("a.xml", "", "", "no such file", "").what(), "a.xml: no such file");
    EXPECT_STREQ(SceneError("command line", "", "flow.Re", "needs '='", "key=value").what(),
                 "command line: 'flow.Re': needs '=' (allowed: key=value)");
    EXPECT_STREQ(SceneError("", "flow.Re", "1", "bad", "").what(), "flow.Re = '1': bad");
    EXPECT_STREQ(SceneError("", "", "", "", "").what(), "invalid scene");
}

TEST(SceneError, IsARuntimeError) {
    try {
        throw SceneError("a.xml", "k", "v", "p", "");
    } catch (const std::runtime_error& error) {
        EXPECT_STREQ(error.what(), "a.xml: k = 'v': p");
    }
}

}  // namespace
}  // namespace pibm
