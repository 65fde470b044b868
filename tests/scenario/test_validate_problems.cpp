// validate lists every problem of a file that the rest of it can still be read around, so
// that fixing a file takes one round: each key and each list entry is read on its own.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "walkmate/core/error.hpp"
#include "walkmate/scenario/scenario.hpp"

using namespace walkmate;

namespace {
const std::string kProblems = std::string(WALKMATE_SOURCE_DIR) + "/tests/data/scenarios/problems/";

// The index of the first message containing every one of parts, or -1.
int find_message(const std::vector<std::string>& messages, std::initializer_list<std::string> parts) {
  for (std::size_t i = 0; i < messages.size(); ++i) {
    bool all = true;
    for (const std::string& p : parts) all = all && messages[i].find(p) != std::string::npos;
    if (all) return static_cast<int>(i);
  }
  return -1;
}

std::string joined(const std::vector<std::string>& messages) {
  std::string all;
  for (const std::string& m : messages) all += m + "\n";
  return all;
}
}  // namespace

TEST(ScenarioProblems, EveryIndependentProblemOfAFileIsListedInTheFilesOrder) {
  const std::string file = kProblems + "many_problems.yaml";
  const std::vector<std::string> messages = validate_scenario(file);
  ASSERT_EQ(messages.size(), 6u) << joined(messages);
  const std::vector<int> order = {
      find_message(messages, {file + ":5:", "mode = 'asisted'", "expected one of: assisted"}),
      find_message(messages, {file + ":7:", "route[0].y = '.nan'", "finite"}),
      find_message(messages, {file + ":9:", "duration = '-3'", "must be in"}),
      find_message(messages, {file + ":10:", "user.profile = 'sprinter'", "steady"}),
      find_message(messages, {file + ":12:", "obstacles[0].size_y", "required"}),
      find_message(messages, {file + ":15:", "seeed", "unknown key", "did you mean 'seed'"}),
  };
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], static_cast<int>(i)) << joined(messages);
}

TEST(ScenarioProblems, TheReferencedMapIsCheckedAroundAProblemOfForm) {
  const std::string file = kProblems + "form_and_map_problems.yaml";
  const std::vector<std::string> messages = validate_scenario(file);
  ASSERT_EQ(messages.size(), 4u) << joined(messages);
  EXPECT_GE(find_message(messages, {file + ":11:", "expect.success = 'maybe'"}), 0) << joined(messages);
  EXPECT_GE(find_message(messages, {"start", "lies outside the map"}), 0) << joined(messages);
  EXPECT_GE(find_message(messages, {"route[0]", "lies outside the map"}), 0) << joined(messages);
  EXPECT_GE(find_message(messages, {"route[1]", "lies outside the map"}), 0) << joined(messages);
}

TEST(ScenarioProblems, AYamlSyntaxErrorIsTheFilesOneProblem) {
  const std::string file = kProblems + "syntax_error.yaml";
  const std::vector<std::string> messages = validate_scenario(file);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_NE(messages[0].find(file), std::string::npos);
  EXPECT_NE(messages[0].find("YAML syntax error"), std::string::npos);
}

TEST(ScenarioProblems, TheCollectingParserKeepsEachProblemsFieldsAndTheThrowingOneItsFirst) {
  const std::string text =
      "version: 2\nname: ''\nmap: m.yaml\nstart: {x: 0, y: 0}\nmode: follow\n"
      "route: [{x: 1, y: 0}, {x: 2}]\nfaults: [{sensor: lidar, from: 1, to: 2, kind: dropout},"
      " {sensor: bumpers, from: 5, to: 1, kind: stale}]\n";
  std::vector<InputError> problems;
  (void)parse_scenario(text, "inline.yaml", problems);
  ASSERT_EQ(problems.size(), 5u);
  EXPECT_EQ(problems[0].key(), "version");
  EXPECT_EQ(problems[0].value(), "2");
  EXPECT_EQ(problems[0].line(), 1);
  EXPECT_EQ(problems[1].key(), "name");
  EXPECT_EQ(problems[2].key(), "route[1].y");
  EXPECT_EQ(problems[3].key(), "faults[0].sensor");
  EXPECT_EQ(problems[3].value(), "lidar");
  EXPECT_EQ(problems[4].key(), "faults[1].to");
  for (const InputError& e : problems) EXPECT_EQ(e.file(), "inline.yaml");
  try {
    (void)parse_scenario(text, "inline.yaml");
    FAIL() << "a scenario with problems must throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "version");
  }
}

TEST(ScenarioProblems, TheThrowingParserReportsABadKeyBeforeAMissingRoute) {
  // The missing route is only known once every key is read (and points at line 1); the bad
  // mode, on line 5, is the problem a run reports.
  const std::string text = "version: 1\nname: b\nmap: m.yaml\nstart: {x: 0, y: 0}\nmode: fly\n";
  std::vector<InputError> problems;
  (void)parse_scenario(text, "b.yaml", problems);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].key(), "route");
  EXPECT_EQ(problems[1].key(), "mode");
  try {
    (void)parse_scenario(text, "b.yaml");
    FAIL() << "a scenario with problems must throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mode");
  }
}
