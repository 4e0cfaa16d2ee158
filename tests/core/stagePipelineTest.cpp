// SPDX-License-Identifier: AGPL-3.0-or-later
// The stage pipeline: order, cadence, per-stage accounts and the cost table.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "palabos-ibm/core/CommandLine.h"
#include "palabos-ibm/core/StagePipeline.h"
#include "palabos-ibm/scene/SceneError.h"

namespace pibm {
namespace {

TEST(StagePipeline, RunsDueStagesInOrder) {
    StagePipeline pipeline;
    std::vector<std::string> trace;
    pipeline.add("a", "first", [&](long s) { trace.push_back("a" + std::to_string(s)); });
    pipeline.add(
        "b", "every 2", [&](long s) { trace.push_back("b" + std::to_string(s)); }, 2);
    for (long s = 1; s <= 4; ++s) pipeline.runStep(s);
    EXPECT_EQ(trace, (std::vector<std::string>{"a1", "a2", "b2", "a3", "a4", "b4"}));
    EXPECT_EQ(pipeline.stages()[0].calls(), 4);
    EXPECT_EQ(pipeline.stages()[1].calls(), 2);
    EXPECT_EQ(pipeline.names(), (std::vector<std::string>{"a", "b"}));
}

TEST(StagePipeline, RefusesDuplicateNamesAndBadCadence) {
    StagePipeline pipeline;
    pipeline.add("a", "", [](long) {});
    EXPECT_THROW(pipeline.add("a", "", [](long) {}), std::logic_error);
    EXPECT_THROW(pipeline.add(
                     "c", "", [](long) {}, 0),
                 std::invalid_argument);
}

TEST(StagePipeline, TimesEachStage) {
    StagePipeline pipeline;
    pipeline.add("sleep", "", [](long) { std::this_thread::sleep_for(std::chrono::milliseconds(20)); });
    pipeline.add("quick", "", [](long) {});
    for (long s = 1; s <= 3; ++s) pipeline.runStep(s);
    const auto costs = pipeline.costs();
    ASSERT_EQ(costs.size(), 2u);
    EXPECT_GE(costs[0].seconds, 0.055);  // 3 x 20 ms, less scheduler slack of a few ms
    EXPECT_LT(costs[1].seconds, costs[0].seconds);
    EXPECT_NEAR(costs[0].percent + costs[1].percent, 100.0, 1e-9);
    const std::string table = StagePipeline::costTable(costs, 0.07);
    EXPECT_NE(table.find("sleep"), std::string::npos);
    EXPECT_NE(table.find("all stages"), std::string::npos);
    EXPECT_NE(pipeline.listing().find("1. sleep"), std::string::npos);
}

TEST(CommandLine, SplitsSceneAndOverrides) {
    const char* argv[] = {"prog", "scene.xml", "flow.Re=100", "numerics.resolution=20"};
    const CommandLine c = parseCommandLine(4, argv, "default.xml");
    EXPECT_EQ(c.sceneFile, "scene.xml");
    ASSERT_EQ(c.overrides.size(), 2u);
    EXPECT_EQ(c.overrides[0].path, "flow.Re");
    EXPECT_EQ(c.overrides[0].value, "100");
    const char* none[] = {"prog", "flow.Re=3"};
    EXPECT_EQ(parseCommandLine(2, none, "default.xml").sceneFile, "default.xml");
    const char* two[] = {"prog", "a.xml", "b.xml"};
    EXPECT_THROW(parseCommandLine(3, two, "d.xml"), SceneError);
    const char* dry[] = {"prog", "--dry-run", "s.xml"};
    const CommandLine d = parseCommandLine(3, dry, "default.xml");
    EXPECT_TRUE(d.dryRun);
    EXPECT_EQ(d.sceneFile, "s.xml");
    const char* bad[] = {"prog", "=3"};
    EXPECT_THROW(parseCommandLine(2, bad, "d.xml"), SceneError);
}

}  // namespace
}  // namespace pibm
