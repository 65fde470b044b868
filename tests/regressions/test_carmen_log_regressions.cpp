// CARMEN logs: inputs the fuzzing of read_carmen_log() found.
#include <gtest/gtest.h>

#include <string>

#include "regressions/regression_files.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/perception/carmen_log.hpp"

namespace walkmate {
namespace {

// "FLASER 2 1.0 1e300 ...": a finite range beyond float's range was converted to float, which
// is undefined behaviour (UBSan float-cast-overflow). It is now an error naming the beam.
TEST(CarmenLogRegression, RangeBeyondFloatIsAnError) {
  const std::string path = regressions::data_path("carmen_log", "range_beyond_float.log");
  try {
    (void)read_carmen_log(path);
    FAIL() << "a range of 1e300 m was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "r_2");
    EXPECT_EQ(e.value(), "1e300");
    EXPECT_EQ(e.line(), 1);
  }
}

}  // namespace
}  // namespace walkmate
