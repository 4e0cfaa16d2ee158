// SPDX-License-Identifier: AGPL-3.0-or-later
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "SceneTestSupport.h"
#include "palabos-ibm/scene/Scene.h"

namespace pibm {
namespace {

using test::contains;
using test::sampleSchema;
using test::sampleText;
using test::sceneErrorOf;
using test::wrapped;
using Values = std::vector<std::pair<std::string, std::string>>;

Scene sceneOf(const std::string& text, const std::vector<Override>& overrides = {}) {
    return Scene::fromText(text, "test.xml", overrides, sampleSchema());
}

SceneError errorOf(const std::string& text, const std::vector<Override>& overrides = {}) {
    return sceneErrorOf([&] { sceneOf(text, overrides); });
}

// ---- reading values --------------------------------------------------------------------------------

TEST(Scene, ReadsEveryType) {
    const Scene scene = sceneOf(sampleText());
    EXPECT_EQ(scene.file(), "test.xml");
    EXPECT_DOUBLE_EQ(scene.real("flow.Re"), 200.0);
    EXPECT_EQ(scene.integer("numerics.resolution"), 16);
    EXPECT_TRUE(scene.boolean("output.vtk"));
    EXPECT_EQ(scene.string("output.name"), "cylinder run");
    EXPECT_EQ(scene.string("fluid.lattice"), "D3Q27");
    EXPECT_EQ(scene.vector3("body.position"), (std::array<double, 3>{1.5, -2.0, 0.3}));
    EXPECT_DOUBLE_EQ(scene.real("body.mass"), 2.5);
}

TEST(Scene, DefaultsFillAbsentOptionalKeys) {
    const Scene scene = sceneOf(wrapped("<flow><Re>1</Re></flow>"));
    EXPECT_DOUBLE_EQ(scene.real("flow.smagorinsky"), 0.14);
    EXPECT_EQ(scene.integer("numerics.resolution"), 10);
    EXPECT_FALSE(scene.boolean("output.vtk"));
    EXPECT_EQ(scene.string("output.name"), "run");
    EXPECT_EQ(scene.string("fluid.lattice"), "D3Q19");
    EXPECT_EQ(scene.vector3("body.position"), (std::array<double, 3>{0.0, 0.0, 0.0}));
    EXPECT_TRUE(scene.isSet("flow.Re"));
    EXPECT_TRUE(scene.has("flow.Re"));
    EXPECT_FALSE(scene.isSet("numerics.resolution"));
    EXPECT_TRUE(scene.has("numerics.resolution"));
}

TEST(Scene, AbsentOptionalKeyWithoutDefault) {
    const Scene scene = sceneOf(wrapped("<flow><Re>1</Re></flow>"));
    EXPECT_FALSE(scene.has("body.mass"));
    EXPECT_FALSE(scene.isSet("body.mass"));
    try {
        scene.real("body.mass");
        ADD_FAILURE() << "no SceneError";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.key(), "body.mass");
        EXPECT_EQ(error.problem(), "missing required element");
        EXPECT_EQ(error.allowed(), "a real number < 10");
    }
}

TEST(Scene, ValuesInSchemaOrder) {
    const Scene scene = sceneOf(wrapped("<output><vtk>on</vtk></output><flow><Re>1e-3</Re></flow>"));
    EXPECT_EQ(scene.values(), (Values{{"flow.Re", "1e-3"},
                                      {"flow.smagorinsky", "0.14"},
                                      {"numerics.resolution", "10"},
                                      {"output.vtk", "true"},
                                      {"output.name", "run"},
                                      {"fluid.lattice", "D3Q19"},
                                      {"body.position", "0 0 0"}}));
}

TEST(Scene, ReadingUndeclaredOrMistypedKeysIsALogicError) {
    const Scene scene = sceneOf(sampleText());
    EXPECT_THROW(scene.real("flow.Rey"), std::logic_error);
    EXPECT_THROW(scene.has("flow.Rey"), std::logic_error);
    EXPECT_THROW(scene.isSet("flow"), std::logic_error);
    EXPECT_THROW(scene.integer("flow.Re"), std::logic_error);
    EXPECT_THROW(scene.real("numerics.resolution"), std::logic_error);
    EXPECT_THROW(scene.string("flow.Re"), std::logic_error);
    EXPECT_THROW(scene.boolean("output.name"), std::logic_error);
    EXPECT_THROW(scene.vector3("flow.Re"), std::logic_error);
    EXPECT_THROW(scene.error("nowhere", "p", ""), std::logic_error);
}

TEST(Scene, AnEmptyGroupIsNoValue) {
    const Scene scene = sceneOf(wrapped("<flow><Re>3</Re></flow><body/><output></output>"));
    EXPECT_FALSE(scene.isSet("body.position"));
}

// ---- overrides -------------------------------------------------------------------------------------

TEST(Scene, OverrideReplacesAValue) {
    const Scene scene =
        sceneOf(sampleText(), {parseOverride("flow.Re=50"), parseOverride("fluid.lattice=D3Q19")});
    EXPECT_DOUBLE_EQ(scene.real("flow.Re"), 50.0);
    EXPECT_EQ(scene.string("fluid.lattice"), "D3Q19");
    EXPECT_EQ(scene.integer("numerics.resolution"), 16);
}

TEST(Scene, OverrideInsertsAValue) {
    const Scene scene = sceneOf(wrapped("<flow><Re>3</Re></flow>"),
                                {parseOverride("body.mass=4"), parseOverride("output.name=probe  2")});
    EXPECT_TRUE(scene.isSet("body.mass"));
    EXPECT_DOUBLE_EQ(scene.real("body.mass"), 4.0);
    EXPECT_EQ(scene.string("output.name"), "probe 2");
}

TEST(Scene, OverrideSuppliesARequiredKey) {
    const Scene scene = sceneOf(wrapped(""), {parseOverride("flow.Re=7")});
    EXPECT_DOUBLE_EQ(scene.real("flow.Re"), 7.0);
}

TEST(Scene, LaterOverrideWins) {
    const Scene scene = sceneOf(sampleText(), {parseOverride("flow.Re=1"), parseOverride("flow.Re=2")});
    EXPECT_DOUBLE_EQ(scene.real("flow.Re"), 2.0);
}

TEST(Scene, UnknownOverrideKeyNamesTheClosest) {
    const SceneError error = errorOf(sampleText(), {parseOverride("flow.Rey=100")});
    EXPECT_EQ(error.file(), "command line");
    EXPECT_EQ(error.key(), "flow.Rey");
    EXPECT_EQ(error.value(), "100");
    EXPECT_TRUE(contains(error.problem(), "did you mean flow.Re")) << error.what();
    EXPECT_TRUE(contains(error.what(), "command line: flow.Rey = '100': unknown key; did you mean flow.Re"))
        << error.what();
}

TEST(Scene, OverrideOfAGroupIsRefused) {
    const SceneError error = errorOf(sampleText(), {parseOverride("flow=1")});
    EXPECT_TRUE(contains(error.problem(), "group")) << error.what();
    EXPECT_TRUE(contains(error.allowed(), "flow.Re")) << error.what();
}

TEST(Scene, BadOverrideValueNamesTheCommandLine) {
    const SceneError error = errorOf(sampleText(), {parseOverride("numerics.resolution=1.5")});
    EXPECT_EQ(error.file(), "command line");
    EXPECT_EQ(error.key(), "numerics.resolution");
    EXPECT_EQ(error.problem(), "not an integer");
}

// ---- structure errors ------------------------------------------------------------------------------

TEST(Scene, UnknownElementNamesTheClosest) {
    const SceneError error = errorOf(wrapped("<flow><Rey>100</Rey></flow>"));
    EXPECT_EQ(error.file(), "test.xml");
    EXPECT_EQ(error.key(), "flow.Rey");
    EXPECT_EQ(error.value(), "100");
    EXPECT_EQ(error.problem(), "unknown element; did you mean flow.Re?");
}

TEST(Scene, UnknownElementInTheWrongGroup) {
    const SceneError error = errorOf(wrapped("<flow><Re>1</Re><lattice>D3Q19</lattice></flow>"));
    EXPECT_EQ(error.key(), "flow.lattice");
    EXPECT_TRUE(contains(error.problem(), "did you mean fluid.lattice")) << error.what();
}

TEST(Scene, UnknownElementLikeNothingListsItsGroup) {
    const SceneError error = errorOf(wrapped("<flow><Re>1</Re><temperature>3</temperature></flow>"));
    EXPECT_EQ(error.problem(), "unknown element");
    EXPECT_EQ(error.allowed(), "flow.Re, flow.smagorinsky");
}

TEST(Scene, ElementBelowAValue) {
    const SceneError error = errorOf(wrapped("<flow><Re><x>1</x></Re></flow>"));
    EXPECT_EQ(error.key(), "flow.Re.x");
    EXPECT_TRUE(contains(error.problem(), "flow.Re takes a value")) << error.what();
}

TEST(Scene, ValueOnAGroup) {
    const SceneError error = errorOf(wrapped("<flow>3</flow>"));
    EXPECT_EQ(error.key(), "flow");
    EXPECT_TRUE(contains(error.problem(), "group of keys")) << error.what();
}

TEST(Scene, MissingRequiredKey) {
    const SceneError error = errorOf(wrapped("<numerics><resolution>3</resolution></numerics>"));
    EXPECT_EQ(error.file(), "test.xml");
    EXPECT_EQ(error.key(), "flow.Re");
    EXPECT_EQ(error.problem(), "missing required element");
    EXPECT_EQ(error.allowed(), "a real number > 0");
}

TEST(Scene, ElementWithTextAndChildren) {
    const SceneError error = errorOf(wrapped("<flow>fast<Re>1</Re></flow>"));
    EXPECT_EQ(error.key(), "flow");
    EXPECT_EQ(error.value(), "fast");
    EXPECT_TRUE(contains(error.problem(), "both text and child elements")) << error.what();
}

TEST(Scene, DuplicateLeaf) {
    const SceneError error = errorOf("<scene>\n<flow>\n<Re>1</Re>\n<Re>2</Re>\n</flow>\n</scene>");
    EXPECT_EQ(error.key(), "flow.Re");
    EXPECT_EQ(error.problem(), "given twice (lines 3 and 4)");
}

TEST(Scene, DuplicateGroup) {
    const SceneError error =
        errorOf(wrapped("<flow><Re>1</Re></flow><flow><smagorinsky>0</smagorinsky></flow>"));
    EXPECT_EQ(error.key(), "flow");
    EXPECT_TRUE(contains(error.problem(), "given twice")) << error.what();
}

TEST(Scene, AttributesAreRefused) {
    const SceneError error = errorOf(wrapped("<flow><Re unit=\"1\">1</Re></flow>"));
    EXPECT_EQ(error.key(), "flow.Re");
    EXPECT_TRUE(contains(error.problem(), "attribute unit")) << error.what();
}

TEST(Scene, AttributesOfTheRootAreAllowed) {
    const Scene scene = sceneOf("<scene version=\"1\"><flow><Re>2</Re></flow></scene>");
    EXPECT_DOUBLE_EQ(scene.real("flow.Re"), 2.0);
}

TEST(Scene, TextSplitByACommentIsRefused) {
    const SceneError error = errorOf(wrapped("<flow><Re>1<!-- x -->00</Re></flow>"));
    EXPECT_EQ(error.key(), "flow.Re");
    EXPECT_TRUE(contains(error.problem(), "split")) << error.what();
}

TEST(Scene, SecondRootIsRefused) {
    const SceneError error = errorOf(wrapped("<flow><Re>1</Re></flow>") + "\n<other/>");
    EXPECT_TRUE(contains(error.problem(), "second root element <other> (line 2)")) << error.what();
}

TEST(Scene, ElementNameWithADotIsRefused) {
    const SceneError error = errorOf(wrapped("<flow.Re>1</flow.Re>"));
    EXPECT_TRUE(contains(error.problem(), "not a valid element name")) << error.what();
}

// ---- value errors ----------------------------------------------------------------------------------

SceneError valueError(const std::string& path, const std::string& value) {
    const auto dot = path.find('.');
    const std::string group = path.substr(0, dot);
    const std::string key = path.substr(dot + 1);
    // The required flow.Re is there, unless it is the key under test.
    const std::string required = group == "flow" && key != "Re" ? "<Re>1</Re>" : "";
    std::string inner =
        "<" + group + ">" + required + "<" + key + ">" + value + "</" + key + "></" + group + ">";
    if (group != "flow") {
        inner += "<flow><Re>1</Re></flow>";
    }
    return errorOf(wrapped(inner));
}

void expectValueError(const std::string& path, const std::string& value, const std::string& problem) {
    SCOPED_TRACE(path + " = '" + value + "'");
    const SceneError error = valueError(path, value);
    EXPECT_EQ(error.key(), path);
    EXPECT_EQ(error.problem(), problem) << error.what();
    EXPECT_EQ(error.allowed(), sampleSchema().find(path)->allowedText());
}

TEST(Scene, WrongTypeForAReal) {
    expectValueError("flow.Re", "abc", "not a real number");
    expectValueError("flow.Re", "12abc", "not a real number");
    expectValueError("flow.Re", "1 2", "not a real number");
    expectValueError("flow.Re", "0x10", "not a real number");
    expectValueError("flow.Re", "", "empty value");
    expectValueError("flow.Re", "nan", "not a finite number");
    expectValueError("flow.Re", "inf", "not a finite number");
    expectValueError("flow.Re", "1e999", "out of the range of a double");
    const SceneError error = valueError("flow.Re", "abc");
    EXPECT_STREQ(error.what(), "test.xml: flow.Re = 'abc': not a real number (allowed: a real number > 0)");
}

TEST(Scene, RealForms) {
    EXPECT_DOUBLE_EQ(sceneOf(wrapped("<flow><Re>1e-3</Re></flow>")).real("flow.Re"), 1e-3);
    EXPECT_DOUBLE_EQ(sceneOf(wrapped("<flow><Re> +2.5 </Re></flow>")).real("flow.Re"), 2.5);
    EXPECT_DOUBLE_EQ(sceneOf(wrapped("<flow><Re>.5</Re></flow>")).real("flow.Re"), 0.5);
    EXPECT_DOUBLE_EQ(sceneOf(wrapped("<flow><Re>3</Re></flow>")).real("flow.Re"), 3.0);
}

TEST(Scene, WrongTypeForAnInteger) {
    expectValueError("numerics.resolution", "1.5", "not an integer");
    expectValueError("numerics.resolution", "abc", "not an integer");
    expectValueError("numerics.resolution", "1e1", "not an integer");
    expectValueError("numerics.resolution", "99999999999999999999999", "too large for an integer");
    EXPECT_EQ(sceneOf(wrapped("<flow><Re>1</Re></flow><numerics><resolution>+7</resolution></numerics>"))
                  .integer("numerics.resolution"),
              7);
}

TEST(Scene, BooleanForms) {
    for (const char* yes : {"true", "TRUE", "1", "yes", "Yes", "on"}) {
        EXPECT_TRUE(sceneOf(sampleText(), {{"output.vtk", yes}}).boolean("output.vtk")) << yes;
    }
    for (const char* no : {"false", "False", "0", "no", "off", "OFF"}) {
        EXPECT_FALSE(sceneOf(sampleText(), {{"output.vtk", no}}).boolean("output.vtk")) << no;
    }
    expectValueError("output.vtk", "maybe", "not a boolean (true/false, yes/no, on/off, 1/0)");
    expectValueError("output.vtk", "2", "not a boolean (true/false, yes/no, on/off, 1/0)");
}

TEST(Scene, Vector3Forms) {
    const std::array<double, 3> expected{1.0, 2.0, 3.0};
    for (const char* text : {"1 2 3", "1,2,3", " 1, 2 ,3 ", "1\t2\n3"}) {
        EXPECT_EQ(sceneOf(sampleText(), {{"body.position", text}}).vector3("body.position"), expected)
            << text;
    }
    expectValueError("body.position", "1 2", "not three numbers (found 2 parts)");
    expectValueError("body.position", "1 2 3 4", "not three numbers (found 4 parts)");
    expectValueError("body.position", "1,,3", "y is empty");
    expectValueError("body.position", "1 a 3", "y is not a real number");
    expectValueError("body.position", "1, 2, 3 4", "z is not a real number");
}

TEST(Scene, OutOfRange) {
    expectValueError("flow.Re", "0", "too small");  // > 0
    expectValueError("flow.Re", "-1", "too small");
    expectValueError("flow.smagorinsky", "-0.01", "too small");  // [0, 0.5]
    expectValueError("flow.smagorinsky", "0.51", "too large");
    expectValueError("numerics.resolution", "0", "too small");  // [1, 20]
    expectValueError("numerics.resolution", "21", "too large");
    expectValueError("body.mass", "10", "too large");  // < 10
    const auto inRange = [](const std::string& inner) {
        return sceneOf(wrapped("<flow><Re>1</Re></flow>" + inner));
    };
    EXPECT_DOUBLE_EQ(inRange("").real("flow.Re"), 1.0);
    EXPECT_DOUBLE_EQ(sceneOf(wrapped("<flow><Re>1e-300</Re></flow>")).real("flow.Re"), 1e-300);
    EXPECT_DOUBLE_EQ(
        sceneOf(wrapped("<flow><Re>1</Re><smagorinsky>0</smagorinsky></flow>")).real("flow.smagorinsky"),
        0.0);
    EXPECT_DOUBLE_EQ(
        sceneOf(wrapped("<flow><Re>1</Re><smagorinsky>0.5</smagorinsky></flow>")).real("flow.smagorinsky"),
        0.5);
    EXPECT_EQ(inRange("<numerics><resolution>1</resolution></numerics>").integer("numerics.resolution"), 1);
    EXPECT_EQ(inRange("<numerics><resolution>20</resolution></numerics>").integer("numerics.resolution"), 20);
    EXPECT_DOUBLE_EQ(inRange("<body><mass>9.999</mass></body>").real("body.mass"), 9.999);
}

TEST(Scene, BadChoiceListsTheAllowedOnes) {
    const SceneError error = valueError("fluid.lattice", "D3Q91");
    EXPECT_EQ(error.key(), "fluid.lattice");
    EXPECT_EQ(error.value(), "D3Q91");
    EXPECT_EQ(error.allowed(), "one of D3Q19, D3Q27");
    EXPECT_EQ(error.problem(), "not one of the choices; did you mean D3Q19?");
    EXPECT_EQ(valueError("fluid.lattice", "BGK").problem(), "not one of the choices");
}

TEST(Scene, ChoiceIgnoresCaseAndKeepsItsSpelling) {
    const Scene scene = sceneOf(sampleText(), {{"fluid.lattice", "d3q19"}});
    EXPECT_EQ(scene.string("fluid.lattice"), "D3Q19");
}

// ---- malformed input -------------------------------------------------------------------------------

TEST(Scene, MalformedXmlGivesTheLine) {
    const SceneError error = errorOf("<scene>\n  <flow>\n    <Re>1</Re>\n  </flw>\n</scene>\n");
    EXPECT_EQ(error.file(), "test.xml");
    EXPECT_TRUE(contains(error.problem(), "malformed XML at line 4")) << error.what();
}

TEST(Scene, TruncatedXml) {
    const std::string text = sampleText();
    const SceneError error = errorOf(text.substr(0, text.size() / 2));
    EXPECT_TRUE(contains(error.problem(), "malformed XML")) << error.what();
}

TEST(Scene, EmptyText) {
    EXPECT_EQ(errorOf("").problem(), "the scene is empty");
    EXPECT_EQ(errorOf(" \n\t\n").problem(), "the scene is empty");
}

TEST(Scene, NotXmlAtAll) {
    EXPECT_TRUE(contains(errorOf("flow.Re = 3").problem(), "malformed XML")) << errorOf("flow.Re = 3").what();
}

TEST(Scene, TextAfterTheRootIsRefused) {
    const SceneError error = errorOf(wrapped("<flow><Re>1</Re></flow>") + "\nflow.Re = 3\n");
    EXPECT_TRUE(contains(error.problem(), "text after the root element at line 2")) << error.what();
    EXPECT_EQ(error.value(), "flow.Re = 3");
}

TEST(Scene, NoRootElement) {
    EXPECT_EQ(errorOf("<?xml version=\"1.0\"?>\n<!-- nothing -->").problem(), "no root element");
}

TEST(Scene, InvalidUtf8AndControlCharacters) {
    EXPECT_TRUE(contains(errorOf(wrapped("<flow><Re>1\xff</Re></flow>")).problem(), "not UTF-8"));
    EXPECT_TRUE(contains(errorOf("<scene>\n<flow><Re>1\x01</Re></flow></scene>").problem(), "at line 2"));
    EXPECT_TRUE(contains(errorOf(std::string("<scene>\0</scene>", 16)).problem(), "not UTF-8"));
    const Scene scene = sceneOf(wrapped("<flow><Re>1</Re></flow><output><name>caf\xc3\xa9</name></output>"));
    EXPECT_EQ(scene.string("output.name"), "caf\xc3\xa9");
}

TEST(Scene, EntitiesAreDecoded) {
    const Scene scene =
        sceneOf(wrapped("<flow><Re>1</Re></flow><output><name>a &lt;b&gt; &amp; c</name></output>"));
    EXPECT_EQ(scene.string("output.name"), "a <b> & c");
}

TEST(Scene, BadDefaultInTheSchemaIsALogicError) {
    SceneSchema schema;
    schema.integer("numerics.steps").atLeast(1).byDefault("0");
    EXPECT_THROW(Scene::fromText(wrapped(""), "test.xml", {}, schema), std::logic_error);
}

// ---- files -----------------------------------------------------------------------------------------

// A folder for this process's files (rank 0's name on every rank); removed at the end.
class SceneFile : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = test::fromRankZero(
            (std::filesystem::temp_directory_path() / ("pibm-scene-test-" + std::to_string(::getpid())))
                .string());
        if (test::rank() == 0) {
            std::filesystem::create_directories(folder_);
        }
        MPI_Barrier(MPI_COMM_WORLD);
    }
    void TearDown() override {
        MPI_Barrier(MPI_COMM_WORLD);
        if (test::rank() == 0) {
            std::filesystem::remove_all(folder_);
        }
    }
    std::string write(const std::string& name, const std::string& text) const {
        const std::string path = (folder_ / name).string();
        if (test::rank() == 0) {
            std::ofstream(path, std::ios::binary) << text;
        }
        MPI_Barrier(MPI_COMM_WORLD);
        return path;
    }

    std::filesystem::path folder_;
};

TEST_F(SceneFile, LoadsAFile) {
    const std::string path = write("cylinder.xml", sampleText());
    const Scene scene = Scene::load(path, {parseOverride("flow.Re=300")}, sampleSchema());
    EXPECT_EQ(scene.file(), path);
    EXPECT_DOUBLE_EQ(scene.real("flow.Re"), 300.0);
    EXPECT_EQ(scene.integer("numerics.resolution"), 16);
}

TEST_F(SceneFile, MissingFile) {
    const std::string path = (folder_ / "absent.xml").string();
    const SceneError error = sceneErrorOf([&] { Scene::load(path, {}, sampleSchema()); });
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.problem(), "no such file");
}

TEST_F(SceneFile, DirectoryIsNoFile) {
    const SceneError error = sceneErrorOf([&] { Scene::load(folder_.string(), {}, sampleSchema()); });
    EXPECT_TRUE(contains(error.problem(), "directory")) << error.what();
}

TEST_F(SceneFile, EmptyFile) {
    const std::string path = write("empty.xml", "");
    EXPECT_EQ(sceneErrorOf([&] { Scene::load(path, {}, sampleSchema()); }).problem(), "the scene is empty");
}

TEST_F(SceneFile, UnreadableFile) {
    const std::string path = write("locked.xml", sampleText());
    if (test::rank() == 0) {
        std::filesystem::permissions(path, std::filesystem::perms::none);
    }
    // Whether rank 0 can open it (root can) decides the outcome; every rank must agree on it.
    int readable = std::ifstream(path).is_open() ? 1 : 0;
    MPI_Bcast(&readable, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (readable != 0) {
        EXPECT_NO_THROW(Scene::load(path, {}, sampleSchema()));
    } else {
        EXPECT_EQ(sceneErrorOf([&] { Scene::load(path, {}, sampleSchema()); }).problem(),
                  "cannot open the file for reading");
    }
}

TEST_F(SceneFile, MalformedFileGivesTheLine) {
    const std::string path = write("broken.xml", "<scene>\n<flow>\n<Re>1</Re>\n</scene>\n");
    const SceneError error = sceneErrorOf([&] { Scene::load(path, {}, sampleSchema()); });
    EXPECT_EQ(error.file(), path);
    EXPECT_TRUE(contains(error.problem(), "malformed XML at line")) << error.what();
}

TEST_F(SceneFile, ToXmlReloadsFromAFile) {
    const Scene first =
        Scene::fromText(sampleText(), "test.xml", {parseOverride("body.mass=1")}, sampleSchema());
    const std::string path = write("used.xml", first.toXml());
    EXPECT_EQ(Scene::load(path, {}, sampleSchema()).values(), first.values());
}

// ---- round trip and errors named after the scene ---------------------------------------------------

TEST(Scene, ToXmlRoundTrips) {
    const Scene first = sceneOf(sampleText(), {parseOverride("output.name=a <b> & 'c' \"d\""),
                                               parseOverride("flow.smagorinsky=0.2")});
    const std::string xml = first.toXml();
    const Scene second = Scene::fromText(xml, "used.xml", {}, sampleSchema());
    EXPECT_EQ(second.values(), first.values()) << xml;
    EXPECT_EQ(second.string("output.name"), "a <b> & 'c' \"d\"");
    // Every value of the first is given explicitly in the second.
    for (const auto& [path, value] : first.values()) {
        EXPECT_TRUE(second.isSet(path)) << path;
    }
    EXPECT_TRUE(contains(xml, "<scene>")) << xml;
}

TEST(Scene, ToXmlKeepsTheRootNameAndGroupsKeys) {
    SceneSchema schema;
    schema.real("a.x").byDefault("1");
    schema.real("b.y").byDefault("2");
    schema.real("a.z").byDefault("3");
    const Scene scene = Scene::fromText("<case></case>", "t", {}, schema);
    EXPECT_EQ(scene.toXml(),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<!-- The scene as used: defaults and command-line overrides applied. -->\n"
              "<case>\n  <a>\n    <x>1</x>\n    <z>3</z>\n  </a>\n  <b>\n    <y>2</y>\n  </b>\n</case>\n");
    EXPECT_EQ(Scene::fromText(scene.toXml(), "t", {}, schema).values(), scene.values());
}

TEST(Scene, ToXmlOfAnEmptyScene) {
    const Scene scene = Scene::fromText("<scene/>", "t", {}, SceneSchema());
    EXPECT_TRUE(scene.values().empty());
    EXPECT_TRUE(Scene::fromText(scene.toXml(), "t", {}, SceneSchema()).values().empty());
}

TEST(Scene, ErrorNamesTheOriginOfTheValue) {
    const Scene scene = sceneOf(sampleText(), {parseOverride("body.mass=3")});
    const SceneError fromFile = scene.error("flow.Re", "gives tau <= 0.5", "a smaller Re");
    EXPECT_STREQ(fromFile.what(), "test.xml: flow.Re = '200': gives tau <= 0.5 (allowed: a smaller Re)");
    EXPECT_EQ(scene.error("body.mass", "too heavy", "").file(), "command line");
    EXPECT_EQ(scene.error("flow.smagorinsky", "p", "").file(), "test.xml (default)");
    EXPECT_EQ(scene.error("flow.smagorinsky", "p", "").value(), "0.14");
    const Scene bare = sceneOf(wrapped("<flow><Re>1</Re></flow>"));
    const SceneError absent = bare.error("body.mass", "needed here", "");
    EXPECT_STREQ(absent.what(), "test.xml: body.mass: needed here");
}

// ---- collective behaviour --------------------------------------------------------------------------

TEST(Scene, EveryRankThrowsAndTheNextLoadStillWorks) {
    // sceneErrorOf checks that every rank threw rank 0's error; the loads after each error show that no
    // rank was left behind in a broadcast.
    for (const std::string& bad : {std::string(""), std::string("<scene><flow>"), wrapped("<x>1</x>"),
                                   wrapped("<flow><Re>-1</Re></flow>")}) {
        errorOf(bad);
        EXPECT_DOUBLE_EQ(sceneOf(sampleText()).real("flow.Re"), 200.0);
    }
}

TEST(Scene, TextOfRankZeroCounts) {
    // Only rank 0 reads the text: a rank with different text still gets rank 0's scene.
    const std::string text = test::rank() == 0 ? sampleText() : std::string("garbage");
    EXPECT_DOUBLE_EQ(sceneOf(text).real("flow.Re"), 200.0);
    if (test::ranks() > 1) {
        const std::string bad = test::rank() == 0 ? std::string("garbage") : sampleText();
        EXPECT_TRUE(contains(errorOf(bad).problem(), "malformed XML"));
    }
}

}  // namespace
}  // namespace pibm
