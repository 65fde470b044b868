// Strict YAML reading: every problem names the file, the key, the value and the line.
#include <gtest/gtest.h>

#include <string>

#include "core/yaml_fields.hpp"

using walkmate::InputError;
using walkmate::yaml::Fields;
using walkmate::yaml::load_string;

namespace {
std::string error_of(const std::string& text, void (*read)(const Fields&)) {
  try {
    const Fields f(load_string(text, "cfg.yaml"), "cfg.yaml");
    read(f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(YamlFields, ReadsTypedValues) {
  const Fields f(load_string("a: 1.5\nb: 3\nc: hello\nd: true\ne: [1, 2, 3]\nm: {x: 2}\n", "t.yaml"), "t.yaml");
  EXPECT_DOUBLE_EQ(f.number("a"), 1.5);
  EXPECT_EQ(f.integer("b"), 3);
  EXPECT_EQ(f.text("c"), "hello");
  EXPECT_TRUE(f.flag("d", false));
  EXPECT_EQ(f.numbers("e", 3).size(), 3u);
  const Fields m = f.map("m");
  EXPECT_DOUBLE_EQ(m.number("x"), 2.0);
  EXPECT_EQ(m.key_path("x"), "m.x");
  EXPECT_DOUBLE_EQ(f.number("absent", 7.0), 7.0);
  m.finish();
  f.finish();
}

TEST(YamlFields, NonNumbersAndNonFiniteValuesAreRejectedByName) {
  auto read_speed = [](const Fields& f) { f.number("speed"); };
  std::string e = error_of("speed: fast\n", read_speed);
  EXPECT_NE(e.find("cfg.yaml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("speed = 'fast'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  for (const char* v : {".nan", "nan", ".inf", "-.inf", "1e999"}) {
    e = error_of(std::string("speed: ") + v + "\n", read_speed);
    EXPECT_NE(e.find("must be a finite number"), std::string::npos) << v << ": " << e;
  }
}

TEST(YamlFields, RangesChoicesAndMissingKeys) {
  EXPECT_NE(error_of("x: 5\n", [](const Fields& f) { f.number_in("x", 0.0, 1.0); }).find("must be in [0, 1]"),
            std::string::npos);
  const std::string c = error_of("mode: walking\n", [](const Fields& f) { f.choice("mode", {"assisted", "follow"}); });
  EXPECT_NE(c.find("mode = 'walking'"), std::string::npos) << c;
  EXPECT_NE(c.find("assisted | follow"), std::string::npos) << c;
  const std::string m = error_of("a: 1\n", [](const Fields& f) { f.number("b"); });
  EXPECT_NE(m.find("b: is required but missing"), std::string::npos) << m;
  EXPECT_NE(error_of("n: 2.5\n", [](const Fields& f) { f.integer("n"); }).find("whole number"), std::string::npos);
  EXPECT_NE(error_of("v: [1, 2]\n", [](const Fields& f) { f.numbers("v", 3); }).find("list of 3 numbers"),
            std::string::npos);
}

TEST(YamlFields, UnknownKeysAreReportedWithAHint) {
  const std::string e = error_of("goal_tolerence: 0.5\n", [](const Fields& f) {
    f.number("goal_tolerance", 0.5);
    f.finish();
  });
  EXPECT_NE(e.find("goal_tolerence: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'goal_tolerance'"), std::string::npos) << e;
}

TEST(YamlFields, NestedListsCarryTheirPath) {
  const std::string e = error_of("route:\n  - {x: 1, y: 2}\n  - {x: 1, y: oops}\n", [](const Fields& f) {
    for (const Fields& p : f.maps("route")) p.number("y");
  });
  EXPECT_NE(e.find("route[1].y = 'oops'"), std::string::npos) << e;
  EXPECT_NE(e.find("cfg.yaml:3:"), std::string::npos) << e;
}

TEST(YamlFields, SyntaxErrorsNameTheFileAndLine) {
  try {
    load_string("a: [1, 2\nb: 3\n", "broken.yaml");
    FAIL() << "no error for an unclosed list";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "broken.yaml");
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos);
  }
  EXPECT_THROW(walkmate::yaml::load_file("/nonexistent/x.yaml"), InputError);
  EXPECT_THROW(Fields(load_string("- 1\n- 2\n", "list.yaml"), "list.yaml"), InputError);
  EXPECT_THROW(Fields(load_string("", "empty.yaml"), "empty.yaml"), InputError);
}
