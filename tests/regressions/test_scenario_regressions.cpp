// Scenario files (spec v1): inputs the fuzzing of parse_scenario() found.
#include <gtest/gtest.h>

#include <string>

#include "regressions/regression_files.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate {
namespace {

InputError parse_error(const std::string& reproducer) {
  const std::string path = regressions::data_path("scenario", reproducer);
  try {
    (void)parse_scenario(regressions::read_bytes(path), path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << reproducer << " was accepted";
  return InputError("", "", "", "");
}

// version: 4294967297 was narrowed to int before the check, became 1 and was accepted.
TEST(ScenarioRegression, VersionIsCheckedBeforeNarrowing) {
  const InputError e = parse_error("version_wraps_to_1.yaml");
  EXPECT_EQ(e.key(), "version");
  EXPECT_EQ(e.value(), "4294967297");
}

// crowd.exclude: [76, 1e300]: casting 1e300 to long long was undefined behaviour (UBSan).
TEST(ScenarioRegression, CrowdExcludeIdBeyondLongLongIsAnError) {
  const InputError e = parse_error("crowd_exclude_1e300.yaml");
  EXPECT_NE(e.key().find("exclude"), std::string::npos) << e.what();
  EXPECT_NE(e.file().find("crowd_exclude_1e300.yaml"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace walkmate
