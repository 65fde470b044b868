// CARMEN log reading: the real Radish logs and malformed lines.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "walkmate/core/error.hpp"
#include "walkmate/perception/carmen_log.hpp"

namespace walkmate {
namespace {

TEST(CarmenLog, ReadsTheIntelLabLog) {
  const CarmenLog log = read_carmen_log(WALKMATE_MAPS_DIR "/laser/intel_lab_corrected.log");
  ASSERT_EQ(log.scans.size(), 910u);  // SOURCES.md
  EXPECT_GT(log.ignored_lines, 14541u);  // ODOM lines and more
  for (const CarmenScan& s : log.scans) ASSERT_EQ(s.ranges.size(), 180u);
  EXPECT_NEAR(log.scans.front().stamp, 32.9068, 1e-4);
  int backwards = 0;
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    if (i > 0 && log.scans[i].stamp < log.scans[i - 1].stamp) ++backwards;
    xmin = std::min(xmin, log.scans[i].pose.x); xmax = std::max(xmax, log.scans[i].pose.x);
    ymin = std::min(ymin, log.scans[i].pose.y); ymax = std::max(ymax, log.scans[i].pose.y);
  }
  EXPECT_EQ(backwards, 4);
  EXPECT_NEAR(xmin, -9.2, 0.1);
  EXPECT_NEAR(xmax, 16.6, 0.1);
  EXPECT_NEAR(ymin, -22.1, 0.1);
  EXPECT_NEAR(ymax, 3.9, 0.1);
}

TEST(CarmenLog, ReadsTheFr079LogAndItsBeamGeometry) {
  const CarmenLog log = read_carmen_log(WALKMATE_MAPS_DIR "/laser/fr079_corrected.log");
  ASSERT_EQ(log.scans.size(), 4791u);
  EXPECT_EQ(log.scans[0].ranges.size(), 360u);
  EXPECT_FLOAT_EQ(log.scans[0].ranges[0], 1.65f);
  const ScanView v = carmen_scan_view(log.scans[0], 0.3);
  EXPECT_EQ(v.count, 360);
  EXPECT_DOUBLE_EQ(v.angle_min, -kPi / 2);
  EXPECT_DOUBLE_EQ(v.angle_increment, kPi / 360);
  EXPECT_FALSE(v.carve_no_return);
  std::size_t no_return = 0, total = 0;
  for (const CarmenScan& s : log.scans) {
    for (float r : s.ranges) no_return += static_cast<double>(r) >= kCarmenNoReturnM ? 1 : 0;
    total += s.ranges.size();
  }
  // SOURCES.md: 2.1 % of fr079 beams read no return.
  EXPECT_NEAR(static_cast<double>(no_return) / static_cast<double>(total), 0.021, 0.003);
}

class CarmenMalformed : public ::testing::Test {
 protected:
  // Writes the text and returns the InputError it raises.
  InputError error_of(const std::string& text) {
    const std::string path = ::testing::TempDir() + "/walkmate_carmen_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".log";
    std::ofstream(path) << text;
    try {
      read_carmen_log(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError(path, "", "", "none");
  }
};

const char* kGood = "FLASER 3 1.0 2.0 3.0 0.5 0.6 0.1 0.5 0.6 0.1 12.5 host 12.6\n";

TEST_F(CarmenMalformed, BadRangeNamesLineAndField) {
  const InputError e = error_of(std::string("# comment\nODOM 0 0 0 0 0 0 0 h 0\n") + kGood +
                                "FLASER 3 1.0 x2 3.0 0.5 0.6 0.1 0.5 0.6 0.1 12.5 host 12.6\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "r_2");
  EXPECT_EQ(e.value(), "x2");
}

TEST_F(CarmenMalformed, WrongFieldCount) {
  const InputError e = error_of(std::string(kGood) + "FLASER 3 1.0 2.0 0.5 0.6 0.1 0.5 0.6 0.1 12.5 host 12.6\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("needs 14 fields"), std::string::npos) << e.what();
}

TEST_F(CarmenMalformed, BadPoseField) {
  const InputError e = error_of("FLASER 3 1.0 2.0 3.0 0.5 0.6 nan 0.5 0.6 0.1 12.5 host 12.6\n");
  EXPECT_EQ(e.key(), "theta");
  EXPECT_EQ(e.line(), 1);
}

TEST_F(CarmenMalformed, NegativeRange) {
  const InputError e = error_of("FLASER 3 1.0 -2.0 3.0 0.5 0.6 0.1 0.5 0.6 0.1 12.5 host 12.6\n");
  EXPECT_EQ(e.key(), "r_2");
}

TEST_F(CarmenMalformed, BadBeamCount) {
  EXPECT_EQ(error_of("FLASER 2.5 1.0 2.0 0.5 0.6 0.1 0.5 0.6 0.1 12.5 host 12.6\n").key(), "n");
  EXPECT_EQ(error_of("FLASER\n").key(), "n");
}

TEST_F(CarmenMalformed, BadTimestamp) {
  EXPECT_EQ(error_of("FLASER 3 1.0 2.0 3.0 0.5 0.6 0.1 0.5 0.6 0.1 t12 host 12.6\n").key(), "ipc_timestamp");
}

TEST_F(CarmenMalformed, NoFlaserRecords) {
  const InputError e = error_of("# only comments\nPARAM a 1 nohost 0\nNEFF 30\n");
  EXPECT_EQ(e.key(), "FLASER");
}

TEST(CarmenLogErrors, MissingFile) {
  EXPECT_THROW(read_carmen_log("/nonexistent/x.log"), InputError);
}

}  // namespace
}  // namespace walkmate
