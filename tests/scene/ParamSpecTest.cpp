// SPDX-License-Identifier: AGPL-3.0-or-later
#include <gtest/gtest.h>

#include <stdexcept>

#include "palabos-ibm/scene/SceneSchema.h"

namespace pibm {
namespace {

TEST(ParamSpec, AllowedTextOfEachType) {
    SceneSchema schema;
    EXPECT_EQ(schema.real("a.real").allowedText(), "a real number");
    EXPECT_EQ(schema.real("a.positive").greaterThan(0).allowedText(), "a real number > 0");
    EXPECT_EQ(schema.real("a.nonNegative").atLeast(0).allowedText(), "a real number >= 0");
    EXPECT_EQ(schema.real("a.small").lessThan(0.5).allowedText(), "a real number < 0.5");
    EXPECT_EQ(schema.real("a.atMost").atMost(1e-3).allowedText(), "a real number <= 0.001");
    EXPECT_EQ(schema.real("a.open").greaterThan(0).lessThan(1).allowedText(), "a real number in (0, 1)");
    EXPECT_EQ(schema.integer("a.count").inRange(1, 20).allowedText(), "an integer in [1, 20]");
    EXPECT_EQ(schema.integer("a.any").allowedText(), "an integer");
    EXPECT_EQ(schema.boolean("a.flag").allowedText(), "true or false");
    EXPECT_EQ(schema.string("a.name").allowedText(), "any text");
    EXPECT_EQ(schema.choice("a.lattice", {"D3Q19", "D3Q27"}).allowedText(), "one of D3Q19, D3Q27");
    EXPECT_EQ(schema.vector3("a.point").allowedText(), "three reals 'x y z'");
    EXPECT_EQ(schema.vector3("a.size").greaterThan(0).allowedText(), "three reals 'x y z', each > 0");
}

TEST(ParamSpec, BuildersSetTheFields) {
    SceneSchema schema;
    const ParamSpec& spec = schema.real("flow.Re").greaterThan(0).atMost(1e4).required().describe("Reynolds");
    EXPECT_TRUE(spec.isRequired);
    EXPECT_FALSE(spec.defaultValue.has_value());
    EXPECT_EQ(spec.min, 0.0);
    EXPECT_TRUE(spec.minExclusive);
    EXPECT_EQ(spec.max, 1e4);
    EXPECT_FALSE(spec.maxExclusive);
    EXPECT_EQ(spec.help, "Reynolds");
    EXPECT_EQ(schema.integer("n").byDefault("3").defaultValue, "3");
}

TEST(ParamSpec, ContradictionsAreLogicErrors) {
    SceneSchema schema;
    EXPECT_THROW(schema.real("a").byDefault("1").required(), std::logic_error);
    EXPECT_THROW(schema.real("b").required().byDefault("1"), std::logic_error);
    EXPECT_THROW(schema.string("c").greaterThan(0), std::logic_error);
    EXPECT_THROW(schema.boolean("d").atMost(1), std::logic_error);
    EXPECT_THROW(schema.choice("e", {"x"}).atLeast(1), std::logic_error);
    EXPECT_THROW(schema.real("f").inRange(2, 1), std::logic_error);
}

}  // namespace
}  // namespace pibm
