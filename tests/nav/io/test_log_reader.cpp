// Log and truth readers on the real files in tests/data and on every bad-input
// rule of log-format.md section 1 (InputError with the right line, or counters
// with skipBadRows).
#include "nav/io/log_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace footnav::io {
namespace {

const std::string kData = FOOTNAV_TEST_DATA;

// ------------------------------------------------------------ real files

TEST(XioReader, ShortWalk) {
  const WalkLog log = readLog(kData + "/xio-gait-tracking/short_walk.csv");
  EXPECT_EQ(log.format, LogFormat::XioNgimu);
  EXPECT_EQ(log.stats.rows, 16539u);
  EXPECT_EQ(log.stats.duplicateRows, 205u);
  EXPECT_EQ(log.stats.skippedRows, 205u);
  EXPECT_EQ(log.samples.size(), 16539u - 205u);
  EXPECT_NEAR(log.rateHz, 398.3, 1.0);
  EXPECT_GT(log.stats.gaps, 0u);
  EXPECT_GT(log.stats.lostSamples, log.stats.gaps - 1);
  EXPECT_FALSE(log.hasMag);
  EXPECT_EQ(metaValue(log.meta, "format"), "xio");
  EXPECT_NE(metaValue(log.meta, "source").find("short_walk.csv"), std::string::npos);
  // At rest at the start: |a| about g, z up (+g on z), rates small, in rad/s.
  const auto& s0 = log.samples.front();
  EXPECT_NEAR(s0.acc.norm(), 9.8, 0.1);
  EXPECT_GT(s0.acc.z(), 7.0);
  EXPECT_NEAR(s0.gyr.y(), -0.7708032 * kDegToRad, 1e-12);
  EXPECT_NEAR(s0.acc.x(), -0.4937814 * kStandardGravity, 1e-12);
}

TEST(XioReader, LongWalk) {
  const WalkLog log = readLog(kData + "/xio-gait-tracking/long_walk.csv");
  EXPECT_EQ(log.stats.rows, 28132u);
  EXPECT_EQ(log.stats.duplicateRows, 252u);
  EXPECT_EQ(log.samples.size(), 28132u - 252u);
  EXPECT_NEAR(log.rateHz, 398.5, 1.0);
  EXPECT_NEAR(log.samples.front().acc.norm(), 9.8, 0.1);
}

TEST(UcrReader, LeftAndRight) {
  for (const char* f : {"imuMeasLeft.csv", "imuMeasRight.csv"}) {
    const WalkLog log = readLog(kData + "/ucr-constrained-zupt-fgo/" + f);
    EXPECT_EQ(log.format, LogFormat::Ucr) << f;
    EXPECT_EQ(log.samples.size(), 7201u) << f;
    EXPECT_EQ(log.stats.skippedRows, 0u) << f;
    EXPECT_EQ(log.stats.gaps, 0u) << f;
    EXPECT_NEAR(log.rateHz, 60.0, 1e-6) << f;
    EXPECT_DOUBLE_EQ(log.samples.back().t, 7200.0 / 60.0) << f;
    EXPECT_NEAR(log.samples.front().acc.norm(), 9.8, 0.2) << f;
    EXPECT_EQ(metaValue(log.meta, "format"), "ucr");
    EXPECT_FALSE(metaValue(log.meta, "ucr_zero_vel_fraction").empty());
  }
  const WalkLog left = readLog(kData + "/ucr-constrained-zupt-fgo/imuMeasLeft.csv");
  EXPECT_NEAR(std::stod(metaValue(left.meta, "ucr_zero_vel_fraction")), 0.4129, 1e-3);
}

TEST(UcrTruth, BothFeet) {
  const std::string path = kData + "/ucr-constrained-zupt-fgo/positionGt.csv";
  const auto left = readTruth(path, Foot::Left);
  const auto right = readTruth(path, Foot::Right);
  ASSERT_EQ(left.size(), 7201u);
  ASSERT_EQ(right.size(), 7201u);
  // The file's z-down capture frame is turned into ENU (x, -y, -z).
  EXPECT_DOUBLE_EQ(left[0].p.y(), 0.305050598);
  EXPECT_DOUBLE_EQ(right[0].p.y(), -0.016553087);
  EXPECT_DOUBLE_EQ(left[0].p.x(), 0.00559473);
  EXPECT_DOUBLE_EQ(left[0].p.z(), 0.07671904);
  EXPECT_DOUBLE_EQ(left[60].t, 1.0);
  EXPECT_TRUE(std::isnan(left[0].yawDeg));
}

TEST(LogReader, ForcedFormatOverridesDetection) {
  EXPECT_THROW((void)readLog(kData + "/ucr-constrained-zupt-fgo/imuMeasLeft.csv",
                             {LogFormat::XioNgimu, false}),
               InputError);
  const WalkLog log =
      readLog(kData + "/ucr-constrained-zupt-fgo/imuMeasLeft.csv", {LogFormat::Ucr, false});
  EXPECT_EQ(log.samples.size(), 7201u);
  EXPECT_EQ(logFormatFromString("xio"), LogFormat::XioNgimu);
  EXPECT_EQ(toString(LogFormat::FootnavV1), "footnav");
  EXPECT_THROW((void)logFormatFromString("matlab"), std::invalid_argument);
}

// ------------------------------------------------------------ footnav v1

const std::string kHead = "# footnav log v1\n# rate_hz: 100\nt,ax,ay,az,gx,gy,gz\n";

std::string row(double t) { return std::to_string(t) + ",0.1,0.2,9.8,0.01,0.02,0.03\n"; }

TEST(FootnavReader, MetadataColumnsAnyOrderUnknownIgnored) {
  const std::string text =
      "\xEF\xBB\xBF# footnav log v1\r\n# rate_hz: 100\r\n# device: model=FM9;fw=1.4.2\r\n"
      "# custom key: kept\r\n"
      "gz,gy,gx,az,ay,ax,t,extra,mz,my,mx,seq\r\n"
      "0.3,0.2,0.1,9.8,0.0,-0.1,0.00,foo,1,2,3,7\r\n"
      "0.3,0.2,0.1,9.8,0.0,-0.1,0.01,bar,,,,8\r\n"
      "0.3,0.2,0.1,9.8,0.0,-0.1,0.02,baz,nan,nan,nan,9";  // no final newline
  const WalkLog log = parseLog(text, "mem.csv");
  ASSERT_EQ(log.samples.size(), 3u);
  EXPECT_EQ(log.format, LogFormat::FootnavV1);
  EXPECT_DOUBLE_EQ(log.rateHz, 100.0);
  EXPECT_EQ(metaValue(log.meta, "device"), "model=FM9;fw=1.4.2");
  EXPECT_EQ(metaValue(log.meta, "custom key"), "kept");
  const auto& s = log.samples[0];
  EXPECT_DOUBLE_EQ(s.acc.x(), -0.1);
  EXPECT_DOUBLE_EQ(s.gyr.z(), 0.3);
  EXPECT_EQ(s.mag, Vec3(3, 2, 1));
  EXPECT_TRUE(s.hasSeq);
  EXPECT_EQ(s.seq, 7u);
  EXPECT_FALSE(log.samples[1].hasMag());
  EXPECT_FALSE(log.samples[2].hasMag());
  EXPECT_TRUE(log.hasMag);
}

TEST(FootnavReader, GapsAreLossesNotErrors) {
  std::string text = kHead;
  for (double t : {0.00, 0.01, 0.02, 0.05, 0.06, 0.30}) text += row(t);
  const WalkLog log = parseLog(text, "gap.csv");
  EXPECT_EQ(log.samples.size(), 6u);
  EXPECT_EQ(log.stats.gaps, 2u);
  EXPECT_EQ(log.stats.lostSamples, 2u + 23u);
  ASSERT_FALSE(log.stats.warnings.empty());
  EXPECT_EQ(log.stats.warnings[0].rfind("gap.csv:7: gap", 0), 0u) << log.stats.warnings[0];
}

TEST(FootnavReader, SeqCountsLossesWhenPresent) {
  const std::string text =
      "# footnav log v1\nt,ax,ay,az,gx,gy,gz,seq\n"
      "0,0,0,9.8,0,0,0,10\n0.01,0,0,9.8,0,0,0,11\n0.05,0,0,9.8,0,0,0,15\n";
  const WalkLog log = parseLog(text, "seq.csv");
  EXPECT_EQ(log.stats.lostSamples, 3u);
  EXPECT_EQ(log.stats.gaps, 1u);
}

TEST(FootnavReader, AClockJumpWithSeqRunningOnIsReadAsOnePeriod) {
  std::string text = "# footnav log v1\n# rate_hz: 100\nt,ax,ay,az,gx,gy,gz,seq\n";
  for (int i = 0; i < 20; ++i) {
    const double t = 0.01 * i + (i >= 10 ? 2.0 : 0.0);  // the clock jumps 2 s at row 10
    text += std::to_string(t) + ",0,0,9.8,0,0,0," + std::to_string(100 + i) + "\n";
  }
  const WalkLog log = parseLog(text, "jump.csv");
  EXPECT_EQ(log.stats.clockJumps, 1u);
  EXPECT_EQ(log.stats.gaps, 0u);
  EXPECT_NEAR(log.samples[10].t - log.samples[9].t, 0.01, 1e-9);
  EXPECT_NEAR(log.samples.back().t, 0.19, 1e-9);
  ASSERT_FALSE(log.stats.warnings.empty());
  EXPECT_EQ(log.stats.warnings[0].rfind("jump.csv:14: t jumps by", 0), 0u) << log.stats.warnings[0];
  // A recorded outage there: a module that paused keeps its seq, but time
  // passed; t stays as it is and the record's count is the gap.
  std::string paused = "# footnav log v1\n# rate_hz: 100\nt,ax,ay,az,gx,gy,gz,seq\n";
  for (int i = 0; i < 20; ++i) {
    if (i == 10) paused += "# gap: from_s=0.09, to_s=2.1, lost_samples=200, cause=unplugged\n";
    const double t = 0.01 * i + (i >= 10 ? 2.0 : 0.0);
    paused += std::to_string(t) + ",0,0,9.8,0,0,0," + std::to_string(100 + i) + "\n";
  }
  const WalkLog p = parseLog(paused, "paused.csv");
  EXPECT_EQ(p.stats.clockJumps, 0u);
  EXPECT_NEAR(p.samples[10].t - p.samples[9].t, 2.01, 1e-9);
  EXPECT_EQ(p.stats.gaps, 1u);
}

TEST(FootnavReader, NonIncreasingAndDuplicateRowsSkippedAndCounted) {
  std::string text = kHead + row(0.00) + row(0.01) + row(0.01) + row(0.005) + row(0.02);
  const WalkLog log = parseLog(text, "order.csv");
  EXPECT_EQ(log.samples.size(), 3u);
  EXPECT_EQ(log.stats.rows, 5u);
  EXPECT_EQ(log.stats.duplicateRows, 1u);
  EXPECT_EQ(log.stats.nonIncreasingRows, 1u);
  EXPECT_EQ(log.stats.skippedRows, 2u);
  EXPECT_EQ(log.stats.gaps, 0u);
  ASSERT_EQ(log.stats.warnings.size(), 2u);
  EXPECT_EQ(log.stats.warnings[0].rfind("order.csv:6:", 0), 0u) << log.stats.warnings[0];
  EXPECT_EQ(log.stats.warnings[1].rfind("order.csv:7:", 0), 0u) << log.stats.warnings[1];
}

TEST(FootnavReader, RateFromMedianWhenNotAnnounced) {
  std::string text = "# footnav log v1\nt,ax,ay,az,gx,gy,gz\n";
  for (int i = 0; i < 50; ++i) text += row(i * 0.005);
  const WalkLog log = parseLog(text, "m.csv");
  EXPECT_NEAR(log.rateHz, 200.0, 1e-6);
}

struct BadCase {
  const char* name;
  std::string row;
  const char* messagePart;
};

class BadRowTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadRowTest, ErrorNamesFileAndLineOrSkipsWithCount) {
  const BadCase& c = GetParam();
  const std::string text = kHead + row(0.0) + c.row + row(0.02);
  try {
    (void)parseLog(text, "walk.csv");
    FAIL() << c.name << ": no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "walk.csv");
    EXPECT_EQ(e.line(), 5u) << c.name;
    EXPECT_EQ(std::string(e.what()).rfind("walk.csv:5: ", 0), 0u) << e.what();
    EXPECT_NE(e.message().find(c.messagePart), std::string::npos) << c.name << ": " << e.what();
  }
  const WalkLog log = parseLog(text, "walk.csv", {LogFormat::Auto, true});
  EXPECT_EQ(log.samples.size(), 2u) << c.name;
  EXPECT_EQ(log.stats.badRows, 1u) << c.name;
  EXPECT_EQ(log.stats.skippedRows, 1u) << c.name;
  EXPECT_EQ(log.stats.rows, 3u) << c.name;
  ASSERT_FALSE(log.stats.warnings.empty());
  EXPECT_EQ(log.stats.warnings[0].rfind("walk.csv:5: ", 0), 0u) << log.stats.warnings[0];
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BadRowTest,
    ::testing::Values(
        BadCase{"NonNumber", "0.01,abc,0.2,9.8,0.01,0.02,0.03\n", "not a number"},
        BadCase{"TooFewCells", "0.01,0.1,0.2,9.8,0.01,0.02\n", "too few cells"},
        BadCase{"TooManyCells", "0.01,0.1,0.2,9.8,0.01,0.02,0.03,7\n", "too many cells"},
        BadCase{"Infinite", "0.01,0.1,inf,9.8,0.01,0.02,0.03\n", "not a finite"},
        BadCase{"NanRequired", "0.01,0.1,0.2,nan,0.01,0.02,0.03\n", "not a finite"},
        BadCase{"EmptyRequired", "0.01,0.1,,9.8,0.01,0.02,0.03\n", "is empty"},
        BadCase{"TrailingJunk", "0.01,0.1,0.2,9.8x,0.01,0.02,0.03\n", "not a number"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST(FootnavReader, BadMagnetometerAndSeqCells) {
  const std::string head = "# footnav log v1\nt,ax,ay,az,gx,gy,gz,mx,my,mz,seq\n";
  const std::string ok = "0,0,0,9.8,0,0,0,1,2,3,1\n";
  auto lineOf = [&](const std::string& bad) {
    try {
      (void)parseLog(head + ok + bad, "m.csv");
    } catch (const InputError& e) {
      return e.line();
    }
    return std::size_t{0};
  };
  EXPECT_EQ(lineOf("0.01,0,0,9.8,0,0,0,1,-inf,3,2\n"), 4u);
  EXPECT_EQ(lineOf("0.01,0,0,9.8,0,0,0,1,x,3,2\n"), 4u);
  EXPECT_EQ(lineOf("0.01,0,0,9.8,0,0,0,1,2,3,-2\n"), 4u);
  EXPECT_EQ(lineOf("0.01,0,0,9.8,0,0,0,1,2,3,2.5\n"), 4u);
  EXPECT_EQ(lineOf("0.01,0,0,9.8,0,0,0,1,2,3,\n"), 0u);  // empty seq: no counter
}

TEST(FootnavReader, HeaderProblems) {
  auto lineOf = [](const std::string& text) {
    try {
      (void)parseLog(text, "h.csv");
    } catch (const InputError& e) {
      return e.line();
    }
    return std::size_t{0};
  };
  EXPECT_EQ(lineOf(""), 0u + 0u);  // empty: error on line 0 ("no header row")
  EXPECT_THROW((void)parseLog("", "h.csv"), InputError);
  EXPECT_EQ(lineOf("# footnav log v1\n# rate_hz: 100\nt,ax,ay,az,gx,gy\n"), 3u);
  EXPECT_EQ(lineOf("# footnav log v2\nt,ax,ay,az,gx,gy,gz\n"), 1u);
  EXPECT_EQ(lineOf("time,foo,bar\n1,2,3\n"), 1u);
  EXPECT_EQ(lineOf("# footnav log v1\nt,ax,ax,ay,az,gx,gy,gz\n"), 2u);
  EXPECT_EQ(lineOf("# footnav log v1\nt,ax,ay,az,gx,gy,gz,mx,my\n"), 2u);
  // A header-only log is valid and empty.
  const WalkLog empty = parseLog("# footnav log v1\nt,ax,ay,az,gx,gy,gz\n", "e.csv");
  EXPECT_TRUE(empty.samples.empty());
  EXPECT_DOUBLE_EQ(empty.rateHz, 0.0);
}

TEST(FootnavReader, BadRateMetadataFallsBackToMedianWithWarning) {
  std::string text = "# footnav log v1\n# rate_hz: fast\nt,ax,ay,az,gx,gy,gz\n";
  for (int i = 0; i < 10; ++i) text += row(i * 0.01);
  const WalkLog log = parseLog(text, "r.csv");
  EXPECT_NEAR(log.rateHz, 100.0, 1e-6);
  ASSERT_FALSE(log.stats.warnings.empty());
  EXPECT_NE(log.stats.warnings[0].find("rate_hz"), std::string::npos);
}

TEST(FootnavReader, MissingFileIsInputError) {
  try {
    (void)readLog("/nonexistent/walk.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/walk.csv");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

// ----------------------------------------------------------------- truth

TEST(TruthReader, FootnavTruthWithOptionalYaw) {
  const auto t = parseTruth("t,x,y,z,yaw\n0,0,2.5,0,160.974394\n0.5,1,2,0,\n", "truth.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].yawDeg, 160.974394);
  EXPECT_TRUE(std::isnan(t[1].yawDeg));
  const auto noYaw = parseTruth("# from the simulator\nt,x,y,z\n0,1,2,3\n", "t.csv");
  ASSERT_EQ(noYaw.size(), 1u);
  EXPECT_EQ(noYaw[0].p, Vec3(1, 2, 3));
}

TEST(TruthReader, BadInputNamesLine) {
  auto lineOf = [](const std::string& text) {
    try {
      (void)parseTruth(text, "truth.csv");
    } catch (const InputError& e) {
      return e.line();
    }
    return std::size_t{0};
  };
  EXPECT_EQ(lineOf("t,x,y\n0,1,2\n"), 1u);
  EXPECT_EQ(lineOf("t,x,y,z\n0,1,2,3\n1,1,x,3\n"), 3u);
  EXPECT_EQ(lineOf("t,x,y,z\n0,1,2,3\n1,1,2\n"), 3u);
  EXPECT_EQ(lineOf("t,x,y,z\n0,1,2,3\n0,1,2,3\n"), 3u);
  EXPECT_EQ(lineOf("t,x,y,z\n0,1,inf,3\n"), 2u);
  EXPECT_THROW((void)parseTruth("", "truth.csv"), InputError);
}

// ----------------------------------------------------------- checkpoints

TEST(Checkpoints, ReadSpecExampleAndQuotedLabels) {
  const auto cps = parseCheckpoints(
      "x,y,label\n0,2.5,start\n-2.9,3.5,\n1.04,5.55\n0.1,2.6,\"end, door\"\n", "cp.csv");
  ASSERT_EQ(cps.size(), 4u);
  EXPECT_EQ(cps[0].label, "start");
  EXPECT_DOUBLE_EQ(cps[1].x, -2.9);
  EXPECT_EQ(cps[1].label, "");
  EXPECT_EQ(cps[2].label, "");
  EXPECT_EQ(cps[3].label, "end, door");
  const auto noHeader = parseCheckpoints("1,2\n3,4,b\n", "cp.csv");
  ASSERT_EQ(noHeader.size(), 2u);
  EXPECT_EQ(noHeader[1].label, "b");
}

TEST(Checkpoints, BadRowsNameLine) {
  try {
    (void)parseCheckpoints("x,y\n1,2\n3\n", "cp.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
  }
  try {
    (void)parseCheckpoints("x,y\n1,nan\n", "cp.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2u);
  }
}

}  // namespace
}  // namespace footnav::io
