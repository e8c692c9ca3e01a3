// Unit tests of the strict YAML layer: parsing, typed readers, suggestions, number formatting.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "episervo/io/yaml_strict.h"

namespace {

using episervo::io::InputError;
using episervo::io::Location;
using episervo::io::YamlValue;
namespace io = episervo::io;

/// The InputError thrown by \p function; fails the test if none is thrown.
template <class Function>
InputError errorOf(Function function) {
  try {
    function();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", 0, "", "");
}

YamlValue scalar(const std::string& text) {
  return io::parseYamlString(text, "test");
}

TEST(InputError, WhatIsFileLineKeyMessage) {
  const InputError e("a.yaml", 12, "controller.kc", "expected a number > 0, got -1");
  EXPECT_STREQ(e.what(), "a.yaml:12: controller.kc: expected a number > 0, got -1");
  EXPECT_EQ(e.file(), "a.yaml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "controller.kc");
  EXPECT_EQ(e.message(), "expected a number > 0, got -1");
  const InputError no_key("b.yaml", 0, "", "no such file");
  EXPECT_STREQ(no_key.what(), "b.yaml: no such file");  // no line: no `:0`
  const InputError override_error(io::overrideOrigin("scene=x.yaml"), 0, "scene", "scene file not found");
  EXPECT_STREQ(override_error.what(), "--set scene=x.yaml: scene: scene file not found");
  EXPECT_TRUE(io::isOverrideOrigin(override_error.file()));
  EXPECT_FALSE(io::isOverrideOrigin("settings.yaml"));
  EXPECT_EQ(io::locationPrefix("a\nb.yaml", 3), "a\\nb.yaml:3: ");
}

TEST(ParseYaml, KeepsLinesAndOrder) {
  const YamlValue root = io::parseYamlString("a: 1\nb:\n  c: [1, 2]\n  d: \"x\"\n", "t.yaml");
  ASSERT_EQ(root.kind, YamlValue::Kind::Map);
  ASSERT_EQ(root.entries.size(), 2u);
  EXPECT_EQ(root.entries[0].key, "a");
  EXPECT_EQ(root.entries[0].key_line, 1);
  const io::YamlEntry* b = root.find("b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->key_line, 2);
  EXPECT_EQ(b->value.find("c")->key_line, 3);
  EXPECT_EQ(b->value.find("c")->value.items.size(), 2u);
  EXPECT_FALSE(b->value.find("d")->value.plain);
  EXPECT_TRUE(b->value.find("c")->value.items[0].plain);
}

TEST(ParseYaml, RejectsDuplicateKeysAtAnyDepth) {
  const InputError top = errorOf([] { io::parseYamlString("a: 1\nb: 2\na: 3\n", "t.yaml"); });
  EXPECT_EQ(top.line(), 3);
  EXPECT_EQ(top.key(), "a");
  EXPECT_NE(top.message().find("first given on line 1"), std::string::npos);
  const InputError nested = errorOf([] { io::parseYamlString("l:\n  - {x: 1, x: 2}\n", "t.yaml"); });
  EXPECT_EQ(nested.line(), 2);
  EXPECT_EQ(nested.key(), "l[0].x");
}

TEST(ParseYaml, SyntaxErrorHasTheParserLine) {
  const InputError e = errorOf([] { io::parseYamlString("a: 1\nb: [1, 2\nc: 3\n", "t.yaml"); });
  EXPECT_EQ(e.file(), "t.yaml");
  EXPECT_GE(e.line(), 2);
  EXPECT_NE(e.message().find("invalid YAML"), std::string::npos);
}

TEST(ParseYaml, EmptyTextIsNull) {
  EXPECT_EQ(io::parseYamlString("", "t").kind, YamlValue::Kind::Null);
  EXPECT_EQ(io::parseYamlString("# only a comment\n", "t").kind, YamlValue::Kind::Null);
}

TEST(ParseYaml, MissingFileIsAnInputError) {
  const InputError e = errorOf([] { io::parseYamlFile("/nonexistent/dir/x.yaml"); });
  EXPECT_EQ(e.file(), "/nonexistent/dir/x.yaml");
  EXPECT_EQ(e.line(), 0);
}

TEST(ReadNumber, AcceptsIntegersAndFloats) {
  const Location at{"t", "k", 1};
  EXPECT_EQ(io::readNumber(scalar("3"), at), 3.0);
  EXPECT_EQ(io::readNumber(scalar("-2.5"), at), -2.5);
  EXPECT_EQ(io::readNumber(scalar("+.5"), at), 0.5);
  EXPECT_EQ(io::readNumber(scalar("1e-3"), at), 1e-3);
  EXPECT_EQ(io::readNumber(scalar("1.5E+2"), at), 150.0);
}

TEST(ReadNumber, RejectsNanInfinityStringsAndLists) {
  const Location at{"t", "k", 7};
  for (const char* text : {".nan", ".NaN", ".inf", "-.inf", "+.INF", "nan", "inf", "\"1\"", "'2'", "abc", "1_000",
                           "0x10", "[1]", "{a: 1}", "~", "1e999", "1.2.3"}) {
    const InputError e = errorOf([&] { io::readNumber(scalar(text), at); });
    EXPECT_EQ(e.line(), 7) << text;
    EXPECT_EQ(e.key(), "k") << text;
    EXPECT_NE(e.message().find("expected a"), std::string::npos) << text;
  }
}

TEST(ReadInteger, RejectsFloats) {
  const Location at{"t", "k", 1};
  EXPECT_EQ(io::readInt(scalar("-12"), at), -12);
  EXPECT_THROW(io::readInt(scalar("2.5"), at), InputError);
  EXPECT_THROW(io::readInt(scalar("2.0"), at), InputError);
  EXPECT_THROW(io::readInt(scalar("99999999999"), at), InputError);
  EXPECT_EQ(io::readUnsigned(scalar("18446744073709551615"), at), 18446744073709551615ull);
  EXPECT_THROW(io::readUnsigned(scalar("-1"), at), InputError);
}

TEST(ReadBool, OnlyTrueOrFalse) {
  const Location at{"t", "k", 1};
  EXPECT_TRUE(io::readBool(scalar("true"), at));
  EXPECT_FALSE(io::readBool(scalar("false"), at));
  EXPECT_THROW(io::readBool(scalar("yes"), at), InputError);
  EXPECT_THROW(io::readBool(scalar("1"), at), InputError);
  EXPECT_THROW(io::readBool(scalar("\"true\""), at), InputError);
}

TEST(ReadNumbers, ChecksLengthAndItems) {
  const Location at{"t", "robot.initial_pose", 4};
  EXPECT_EQ(io::readNumbers(scalar("[1, 2, 3]"), at, 3), (std::vector<double>{1, 2, 3}));
  const InputError short_list = errorOf([&] { io::readNumbers(scalar("[1, 2]"), at, 3, "[x, z, phi]"); });
  EXPECT_EQ(short_list.key(), "robot.initial_pose");
  EXPECT_NE(short_list.message().find("a list of 3 numbers [x, z, phi]"), std::string::npos);
  const InputError bad_item = errorOf([&] { io::readNumbers(scalar("[1, .nan, 3]"), at, 3); });
  EXPECT_EQ(bad_item.key(), "robot.initial_pose[1]");
}

TEST(Suggest, EditDistance) {
  EXPECT_EQ(io::editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(io::editDistance("", "abc"), 3u);
  EXPECT_EQ(io::editDistance("same", "same"), 0u);
}

TEST(Suggest, NearMissesOnly) {
  const std::vector<std::string> keys{"robot.max_v_mps", "robot.max_w_radps", "controller.T_s", "controller.kc",
                                      "controller.M", "sim.dt_s"};
  EXPECT_EQ(io::suggestKey("robot.max_v", keys), "robot.max_v_mps");    // prefix
  EXPECT_EQ(io::suggestKey("controller.Ts", keys), "controller.T_s");   // typo
  EXPECT_EQ(io::suggestKey("controller.t_s", keys), "controller.T_s");  // case
  EXPECT_EQ(io::suggestKey("controler.kc", keys), "controller.kc");     // section typo
  EXPECT_EQ(io::suggestKey("max_w_radps", keys), "robot.max_w_radps");  // wrong section
  EXPECT_EQ(io::suggestKey("controller.Q", keys), "");                  // a whole one-letter name is no typo
  EXPECT_EQ(io::suggestKey("frobnicate", keys), "");
}

TEST(FormatNumber, ShortestRoundTrip) {
  EXPECT_EQ(io::formatNumber(0.01), "0.01");
  EXPECT_EQ(io::formatNumber(120.0), "120");
  EXPECT_EQ(io::formatNumber(-30.0), "-30");
  EXPECT_EQ(io::formatNumber(1e-6), "1.0e-06");
  for (const double x : {0.1, 1.0 / 3.0, 6.02214076e23, -1e-300, 3.14159265358979, 5e-324}) {
    const std::string text = io::formatNumber(x);
    EXPECT_EQ(io::readNumber(scalar(text), Location{"t", "k", 1}), x) << text;
  }
}

TEST(QuoteString, ParsesBack) {
  for (const std::string text : {"plain", "with \"quotes\" and \\", "tab\tnewline\n", "colon: hash #", "",
                                 "true", "3"}) {
    const YamlValue v = io::parseYamlString("k: " + io::quoteString(text) + "\n", "t");
    EXPECT_EQ(v.find("k")->value.scalar, text);
    EXPECT_FALSE(v.find("k")->value.plain);
  }
}

TEST(CheckKeys, UnknownKeyNamesTheFullPathAndSuggests) {
  const YamlValue v = io::parseYamlString("texture:\n  imag: x.png\n", "s.yaml");
  const YamlValue& texture = v.find("texture")->value;
  const InputError e = errorOf([&] {
    io::checkKeys(texture, Location{"s.yaml", "quads[0].texture", 1}, {"image", "pattern", "cell_m"});
  });
  EXPECT_EQ(e.key(), "quads[0].texture.imag");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.message().find("did you mean `quads[0].texture.image`?"), std::string::npos);
}

}  // namespace
