// SPDX-License-Identifier: AGPL-3.0-or-later
#include <gtest/gtest.h>

#include "palabos-ibm/scene/Override.h"
#include "palabos-ibm/scene/SceneError.h"

namespace pibm {
namespace {

TEST(Override, ParsesKeyAndValue) {
    const Override plain = parseOverride("flow.Re=100");
    EXPECT_EQ(plain.path, "flow.Re");
    EXPECT_EQ(plain.value, "100");
    const Override spaced = parseOverride("  body.position = 1 2 3 ");
    EXPECT_EQ(spaced.path, "body.position");
    EXPECT_EQ(spaced.value, "1 2 3");
    const Override withEquals = parseOverride("output.name=a=b");
    EXPECT_EQ(withEquals.path, "output.name");
    EXPECT_EQ(withEquals.value, "a=b");
    EXPECT_EQ(parseOverride("top=1").path, "top");
}

void expectBad(const std::string& arg, const std::string& problemPart) {
    SCOPED_TRACE(arg);
    try {
        parseOverride(arg);
        ADD_FAILURE() << "no SceneError for '" << arg << "'";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.file(), "command line");
        EXPECT_NE(error.problem().find(problemPart), std::string::npos) << error.what();
        EXPECT_FALSE(error.allowed().empty());
    }
}

TEST(Override, RefusesEveryBadForm) {
    expectBad("flow.Re", "needs '='");
    expectBad("", "needs '='");
    expectBad("=3", "no key");
    expectBad("  =3", "no key");
    expectBad("flow..Re=1", "not a dotted path");
    expectBad(".Re=1", "not a dotted path");
    expectBad("flow.=1", "not a dotted path");
    expectBad("1flow.Re=1", "not a dotted path");
    expectBad("flow Re=1", "not a dotted path");
    expectBad("--flow.Re=1", "not a dotted path");
    expectBad("flow.Re=", "no value");
    expectBad("flow.Re=   ", "no value");
}

TEST(Override, NamesTheKeyOfABadValue) {
    try {
        parseOverride("flow..Re=1");
        ADD_FAILURE();
    } catch (const SceneError& error) {
        EXPECT_EQ(error.key(), "flow..Re");
        EXPECT_EQ(error.value(), "1");
    }
}

TEST(Override, LooksLikeOverride) {
    EXPECT_TRUE(looksLikeOverride("flow.Re=100"));
    EXPECT_TRUE(looksLikeOverride("flow..Re=1"));  // meant as one, parseOverride then says what is wrong
    EXPECT_FALSE(looksLikeOverride("cylinder.xml"));
    EXPECT_FALSE(looksLikeOverride("=3"));
    EXPECT_FALSE(looksLikeOverride(" =3"));
    EXPECT_FALSE(looksLikeOverride("runs/a=b.xml"));
    EXPECT_FALSE(looksLikeOverride(""));
}

}  // namespace
}  // namespace pibm
