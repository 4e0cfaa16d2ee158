// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/Json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pibm {
namespace {

TEST(Json, DumpsScalars) {
    EXPECT_EQ(Json().dump(), "null");
    EXPECT_EQ(Json(nullptr).dump(), "null");
    EXPECT_EQ(Json(true).dump(), "true");
    EXPECT_EQ(Json(false).dump(), "false");
    EXPECT_EQ(Json(42).dump(), "42");
    EXPECT_EQ(Json(-7L).dump(), "-7");
    EXPECT_EQ(Json(std::size_t{3}).dump(), "3");
    EXPECT_EQ(Json(0.1).dump(), "0.1");
    EXPECT_EQ(Json(2.5e-30).dump(), "2.5e-30");
    EXPECT_EQ(Json(1e300).dump(), "1e+300");
    EXPECT_EQ(Json("text").dump(), "\"text\"");
    EXPECT_EQ(Json(std::string("s")).dump(), "\"s\"");
}

TEST(Json, NonFiniteNumbersDumpAsNull) {
    EXPECT_EQ(Json(std::numeric_limits<double>::quiet_NaN()).dump(), "null");
    EXPECT_EQ(Json(std::numeric_limits<double>::infinity()).dump(), "null");
    EXPECT_EQ(Json(-std::numeric_limits<double>::infinity()).dump(), "null");
    Json object = Json::object();
    object["residual"] = std::nan("");
    EXPECT_EQ(object.dump(0), "{\"residual\":null}");
}

TEST(Json, EscapesStrings) {
    const std::string tricky = std::string("quote\" backslash\\ slash/ \b\f\n\r\t ") + '\x01' + '\x1f' + " é";
    EXPECT_EQ(Json(tricky).dump(), "\"quote\\\" backslash\\\\ slash/ \\b\\f\\n\\r\\t \\u0001\\u001f é\"");
    EXPECT_EQ(Json::parse(Json(tricky).dump()).asString(), tricky);
    Json object = Json::object();
    object["key \"with\" quotes"] = 1;
    EXPECT_EQ(object.dump(0), "{\"key \\\"with\\\" quotes\":1}");
}

TEST(Json, ObjectsKeepInsertionOrderAndPrettyPrint) {
    Json summary = Json::object();
    summary["zeta"] = 1;
    summary["alpha"] = "a";
    summary["list"] = Json::array();
    summary["list"].push_back(1.5);
    summary["list"].push_back(Json());
    summary["empty"] = Json::object();
    summary["zeta"] = 2;  // overwriting keeps the position
    EXPECT_EQ(summary.dump(),
              "{\n"
              "  \"zeta\": 2,\n"
              "  \"alpha\": \"a\",\n"
              "  \"list\": [\n"
              "    1.5,\n"
              "    null\n"
              "  ],\n"
              "  \"empty\": {}\n"
              "}");
    EXPECT_EQ(summary.dump(0), "{\"zeta\":2,\"alpha\":\"a\",\"list\":[1.5,null],\"empty\":{}}");
    EXPECT_EQ(summary.dump(4).substr(0, 16), "{\n    \"zeta\": 2,");
    ASSERT_EQ(summary.size(), 4u);
    EXPECT_EQ(summary.members()[1].first, "alpha");
}

TEST(Json, NullBecomesObjectOrArrayOnUse) {
    Json object;
    object["a"]["b"] = true;
    EXPECT_TRUE(object.isObject());
    EXPECT_TRUE(object.at("a").at("b").asBool());
    Json array;
    array.push_back("x");
    EXPECT_TRUE(array.isArray());
    EXPECT_EQ(array.at(0).asString(), "x");
    EXPECT_THROW(Json(1)["key"], std::runtime_error);
    EXPECT_THROW(Json("s").push_back(1), std::runtime_error);
    EXPECT_THROW(object.at("missing"), std::out_of_range);
    EXPECT_THROW(array.at(1), std::out_of_range);
    EXPECT_EQ(array[0].asString(), "x");
    EXPECT_THROW(array[1], std::out_of_range);
    const Json& constObject = object;
    EXPECT_TRUE(constObject["a"]["b"].asBool());
    EXPECT_THROW(constObject["missing"], std::out_of_range);
    EXPECT_THROW(Json(1).asString(), std::runtime_error);
    EXPECT_FALSE(Json(1).contains("a"));
}

TEST(Json, RoundTripsThroughParse) {
    Json summary = Json::object();
    summary["name"] = "flag in channel";
    summary["steps"] = 5000;
    summary["dt"] = 1.0 / 3.0;
    summary["converged"] = false;
    summary["nothing"] = Json();
    summary["forces"] = Json::array();
    for (int i = 0; i < 3; ++i) {
        Json force = Json::object();
        force["t"] = 0.1 * i;
        force["fx"] = -1.25e-7 * i;
        summary["forces"].push_back(force);
    }
    summary["unicode"] = "\xce\xbc = 1e-3";
    for (const int indent : {-1, 0, 2, 3}) {
        const Json back = Json::parse(summary.dump(indent));
        EXPECT_EQ(back, summary) << "indent " << indent;
    }
    const Json back = Json::parse(summary.dump());
    EXPECT_EQ(back.at("dt").asNumber(), 1.0 / 3.0);  // shortest round-trip representation is exact
    EXPECT_EQ(back.at("steps").asNumber(), 5000.0);
    EXPECT_EQ(back.at("forces").at(2).at("fx").asNumber(), -2.5e-7);
    EXPECT_TRUE(back.at("nothing").isNull());
}

TEST(Json, ParsesStandardJson) {
    const Json value = Json::parse(
        " { \"a\" : [ 1 , -0.5e2 , 3E+1, 0, -0 ] ,\n\t\"b\":{\"c\":\"\\u00e9\\ud83d\\ude00\\/\"}, \"d\":true "
        "} \r\n");
    EXPECT_EQ(value.at("a").size(), 5u);
    EXPECT_EQ(value.at("a").at(1).asNumber(), -50.0);
    EXPECT_EQ(value.at("a").at(2).asNumber(), 30.0);
    EXPECT_EQ(value.at("b").at("c").asString(), "\xc3\xa9\xf0\x9f\x98\x80/");
    EXPECT_TRUE(value.at("d").asBool());
    EXPECT_EQ(Json::parse("[]").size(), 0u);
    EXPECT_EQ(Json::parse("\"\"").asString(), "");
    EXPECT_EQ(Json::parse("12").asNumber(), 12.0);
}

TEST(Json, RejectsMalformedJson) {
    const char* bad[] = {"",
                         " ",
                         "{",
                         "[1,]",
                         "{\"a\":1,}",
                         "{a:1}",
                         "[1 2]",
                         "01",
                         "1.",
                         ".5",
                         "+1",
                         "1e",
                         "--1",
                         "tru",
                         "nul",
                         "True",
                         "NaN",
                         "\"abc",
                         "\"a\\x\"",
                         "\"\\u12\"",
                         "\"\\ud800\"",
                         "\"\\udc00\"",
                         "\"a\nb\"",
                         "[1] x",
                         "{\"a\" 1}",
                         "{\"a\":1 \"b\":2}",
                         "1e400",
                         "{\"k\":1,\"k\":2}",
                         "[\"\\u00zz\"]"};
    for (const char* text : bad) {
        EXPECT_THROW(Json::parse(text), std::runtime_error) << "accepted: " << text;
    }
    EXPECT_THROW(Json::parse(std::string(600, '[') + std::string(600, ']')), std::runtime_error);
    try {
        Json::parse("{\n  \"a\": tru\n}");
        FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("line 2"), std::string::npos) << error.what();
    }
}

}  // namespace
}  // namespace pibm
