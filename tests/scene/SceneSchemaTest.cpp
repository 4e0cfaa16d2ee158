// SPDX-License-Identifier: AGPL-3.0-or-later
#include <gtest/gtest.h>

#include <stdexcept>

#include "palabos-ibm/scene/EditDistance.h"
#include "palabos-ibm/scene/SceneSchema.h"

namespace pibm {
namespace {

using Paths = std::vector<std::string>;

SceneSchema flowSchema() {
    SceneSchema schema;
    schema.real("flow.Re");
    schema.real("flow.nu");
    schema.real("flow.velocity");
    schema.integer("numerics.resolution");
    schema.real("body.Re");
    schema.choice("fluid.lattice", {"D3Q19", "D3Q27"});
    return schema;
}

TEST(EditDistance, CountsEdits) {
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("flow.Re", "flow.Re"), 0u);
    EXPECT_EQ(editDistance("flow.Rey", "flow.Re"), 1u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("flaw", "lawn"), 2u);
}

TEST(EditDistance, ClosestWordsAreCloseOnly) {
    EXPECT_EQ(closestWords("D3Q91", {"D3Q19", "D3Q27"}, 3), Paths({"D3Q19", "D3Q27"}));
    EXPECT_EQ(closestWords("D3Q2", {"D3Q19", "D3Q27"}, 1), Paths({"D3Q27"}));
    EXPECT_TRUE(closestWords("BGK", {"D3Q19", "D3Q27"}, 3).empty());
}

TEST(SceneSchema, PathsInDeclarationOrder) {
    const SceneSchema schema = flowSchema();
    EXPECT_EQ(schema.paths(), Paths({"flow.Re", "flow.nu", "flow.velocity", "numerics.resolution", "body.Re",
                                     "fluid.lattice"}));
}

TEST(SceneSchema, FindsDeclaredPaths) {
    const SceneSchema schema = flowSchema();
    ASSERT_NE(schema.find("numerics.resolution"), nullptr);
    EXPECT_EQ(schema.find("numerics.resolution")->type, ParamType::Integer);
    ASSERT_NE(schema.find("fluid.lattice"), nullptr);
    EXPECT_EQ(schema.find("fluid.lattice")->choices, Paths({"D3Q19", "D3Q27"}));
    EXPECT_EQ(schema.find("flow"), nullptr);
    EXPECT_EQ(schema.find("flow.Rey"), nullptr);
    EXPECT_TRUE(schema.isGroup("flow"));
    EXPECT_FALSE(schema.isGroup("flow.Re"));
    EXPECT_FALSE(schema.isGroup("flo"));
}

TEST(SceneSchema, ReferencesStayValidAsDeclarationsGrow) {
    SceneSchema schema;
    ParamSpec& first = schema.real("a.first");
    for (int i = 0; i < 100; ++i) {
        schema.real("a.k" + std::to_string(i));
    }
    first.greaterThan(1);
    EXPECT_EQ(schema.find("a.first")->min, 1.0);
}

TEST(SceneSchema, ClosestSuggestsTyposBestFirst) {
    const SceneSchema schema = flowSchema();
    const Paths rey = schema.closest("flow.Rey");
    ASSERT_FALSE(rey.empty());
    EXPECT_EQ(rey.front(), "flow.Re");
    EXPECT_EQ(schema.closest("flow.velocty").front(), "flow.velocity");
    EXPECT_EQ(schema.closest("numerics.resolutoin").front(), "numerics.resolution");
    EXPECT_EQ(schema.closest("Flow.re").front(), "flow.Re");
}

TEST(SceneSchema, ClosestFindsAKeyInTheWrongGroup) {
    const SceneSchema schema = flowSchema();
    EXPECT_EQ(schema.closest("fluid.velocity"), Paths({"flow.velocity"}));
    EXPECT_EQ(schema.closest("numerics.lattice"), Paths({"fluid.lattice"}));
    // A same-group typo ranks before a match of the last component alone.
    EXPECT_EQ(schema.closest("flow.Rey"), Paths({"flow.Re", "body.Re"}));
}

TEST(SceneSchema, ClosestIgnoresFarPaths) {
    const SceneSchema schema = flowSchema();
    EXPECT_TRUE(schema.closest("output.directory").empty());
    EXPECT_TRUE(schema.closest("x").empty());
    EXPECT_EQ(schema.closest("flow.Rey", 1).size(), 1u);
}

TEST(SceneSchema, BadDeclarationsAreLogicErrors) {
    SceneSchema schema;
    schema.real("flow.Re");
    EXPECT_THROW(schema.real("flow.Re"), std::logic_error);       // twice
    EXPECT_THROW(schema.integer("flow.Re.x"), std::logic_error);  // a key inside a key
    EXPECT_THROW(schema.integer("flow"), std::logic_error);       // a group as a key
    EXPECT_THROW(schema.real("flow..nu"), std::logic_error);
    EXPECT_THROW(schema.real(".nu"), std::logic_error);
    EXPECT_THROW(schema.real("nu."), std::logic_error);
    EXPECT_THROW(schema.real(""), std::logic_error);
    EXPECT_THROW(schema.real("1flow.nu"), std::logic_error);
    EXPECT_THROW(schema.real("flow.n u"), std::logic_error);
    EXPECT_THROW(schema.choice("fluid.lattice", {}), std::logic_error);
    EXPECT_EQ(schema.paths(), Paths({"flow.Re"}));
}

TEST(SceneSchema, ValidPaths) {
    EXPECT_TRUE(isValidScenePath("flow.Re"));
    EXPECT_TRUE(isValidScenePath("body_1.x-offset"));
    EXPECT_TRUE(isValidScenePath("_a"));
    EXPECT_FALSE(isValidScenePath("flow."));
    EXPECT_FALSE(isValidScenePath("flow:Re"));
    EXPECT_FALSE(isValidScenePath("-a"));
}

}  // namespace
}  // namespace pibm
