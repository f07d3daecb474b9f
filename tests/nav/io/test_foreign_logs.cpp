// The layouts without a one-row CSV header (nav/io/foreign_log_reader.cpp):
// gaitmap, OpenShoe data_inert.txt and raw6, and gaitmap motion capture as
// truth; on small texts written here and on the real files in tests/data.
#include "nav/io/log_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace footnav::io {
namespace {

std::string data(const std::string& rel) { return std::string(FOOTNAV_TEST_DATA) + "/" + rel; }

const char* kGaitmap =
    "sensor,left_sensor,right_sensor,left_sensor,right_sensor,left_sensor,right_sensor,"
    "left_sensor,right_sensor,left_sensor,right_sensor,left_sensor,right_sensor\n"
    "axis,acc_x,acc_x,acc_y,acc_y,acc_z,acc_z,gyr_x,gyr_x,gyr_y,gyr_y,gyr_z,gyr_z\n"
    "0,1,2,3,4,9.5,9.6,10,20,30,40,50,60\n"
    "1,1.5,2.5,3.5,4.5,9.7,9.8,11,21,31,41,51,61\n";

TEST(ForeignLogs, GaitmapPicksTheFootAndConverts) {
  ReadOptions left;
  const WalkLog l = parseLog(kGaitmap, "g.csv", left);
  EXPECT_EQ(l.format, LogFormat::Gaitmap);
  ASSERT_EQ(l.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(l.samples[0].acc.x(), 1.0);
  EXPECT_DOUBLE_EQ(l.samples[0].acc.z(), 9.5);
  EXPECT_NEAR(l.samples[0].gyr.z(), 50.0 * kDegToRad, 1e-12);  // deg/s in
  EXPECT_NEAR(l.samples[1].t, 1.0 / 204.8, 1e-12);             // index at 204.8 Hz
  EXPECT_DOUBLE_EQ(l.rateHz, 204.8);
  ReadOptions right;
  right.foot = Foot::Right;
  const WalkLog r = parseLog(kGaitmap, "g.csv", right);
  EXPECT_DOUBLE_EQ(r.samples[1].acc.y(), 4.5);
  EXPECT_NEAR(r.samples[1].gyr.x(), 21.0 * kDegToRad, 1e-12);
  EXPECT_EQ(metaValue(r.meta, "foot"), "right");
}

TEST(ForeignLogs, GaitmapBadRowFailsUnlessSkipped) {
  const std::string text = std::string(kGaitmap) + "2,1,2,3\n";
  EXPECT_THROW((void)parseLog(text, "g.csv"), InputError);
  ReadOptions skip;
  skip.skipBadRows = true;
  const WalkLog l = parseLog(text, "g.csv", skip);
  EXPECT_EQ(l.samples.size(), 2u);
  EXPECT_EQ(l.stats.badRows, 1u);
}

const char* kOpenShoe =
    "\r\nInertial data.\r\n\r\n"
    "Header:      a_x [g]:      a_y [g]:      a_z [g]: ar_x [rad/s]: ar_y [rad/s]: ar_z [rad/s]:"
    "      Counter: Checksum:     Nr:   Filtered ts[s]: Unfiltered ts[s]:      Pred. ts[s]: "
    "Freq. [Hz]:      m_x [G]:      m_y [G]:      m_z [G]:\r\n"
    "   0xcb   -0.1   +0.2   +1.0   +0.01   -0.02   +0.03     1    0x15fd       1 "
    "1274434048.500000 1274434048.5 1274434048.5  250.0   -0.12   -0.01   -0.46 \r\n"
    "   0xcb   -0.1   +0.2   +1.0   +0.01   -0.02   +0.03     2    0x15fd       2 "
    "1274434048.504000 1274434048.5 1274434048.5  250.0   +nan   +nan   +nan \r\r\n"
    "   0xcb   -0.1   +0.2   +1.0   +0.01   -0.02   +0.03     3    0x15fd       3 "
    "1274434048.508000 1274434048.5 1274434048.5  250.0   -0.12   -0.01   -0.46 \r\n"
    "   0xcb   -0.1   +0.2   +1.0   +0.01   -0.02\r\n";

TEST(ForeignLogs, OpenShoeUnitsTimeAndCutLastRow) {
  const WalkLog l = parseLog(kOpenShoe, "data_inert.txt");
  EXPECT_EQ(l.format, LogFormat::OpenShoe);
  ASSERT_EQ(l.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(l.samples[0].t, 0.0);
  EXPECT_NEAR(l.samples[2].t, 0.008, 1e-6);
  EXPECT_NEAR(l.samples[0].acc.z(), kStandardGravity, 1e-12);  // g in
  EXPECT_DOUBLE_EQ(l.samples[0].gyr.z(), 0.03);
  EXPECT_NEAR(l.samples[0].mag.z(), -46.0, 1e-9);  // Gauss -> uT
  EXPECT_FALSE(l.samples[1].hasMag());             // +nan: no reading
  EXPECT_TRUE(l.hasMag);
  EXPECT_EQ(l.stats.badRows, 1u);      // the row cut short at the end, counted
  EXPECT_NEAR(l.rateHz, 250.0, 0.01);  // host time stamps: 4 ms to within 1 us
}

TEST(ForeignLogs, Raw6NeedsARate) {
  const std::string text = "0.1,0.2,9.8,0.01,0.02,0.03\n0.1,0.2,9.8,0.01,0.02,0.03\n";
  try {
    (void)parseLog(text, "raw.txt");
    FAIL() << "a file without time stamps must not get a guessed rate";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--rate"), std::string::npos) << e.what();
  }
  ReadOptions o;
  o.rateHz = 820.0;
  const WalkLog l = parseLog(text, "raw.txt", o);
  EXPECT_EQ(l.format, LogFormat::Raw6);
  ASSERT_EQ(l.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(l.samples[1].t, 1.0 / 820.0);
  EXPECT_DOUBLE_EQ(l.rateHz, 820.0);
}

TEST(ForeignLogs, NanRowsAreMissingSamplesNotBadRows) {
  const std::string text =
      "# footnav log v1\nt,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.01,nan,nan,nan,nan,nan,nan\n"
      "0.02,0,0,9.8,0,0,0\n";
  const WalkLog l = parseLog(text, "n.csv");
  EXPECT_EQ(l.samples.size(), 2u);
  EXPECT_EQ(l.stats.missingRows, 1u);
  EXPECT_EQ(l.stats.badRows, 0u);
  // Some nan cells, not all: a bad row as before.
  EXPECT_THROW((void)parseLog("t,ax,ay,az,gx,gy,gz\n0,nan,0,9.8,0,0,0\n", "b.csv"), InputError);
}

TEST(ForeignLogs, RealFilesRead) {
  ReadOptions right;
  right.foot = Foot::Right;
  const WalkLog g = readLog(data("madlab-gaitmap-example/imu_sample.csv"), right);
  EXPECT_EQ(g.samples.size(), 7928u);
  EXPECT_NEAR(g.samples.back().t, 7927 / 204.8, 1e-9);
  const WalkLog up = readLog(data("madlab-gaitmap-example/imu_sample_healthy_stair_up.csv"));
  EXPECT_EQ(up.samples.size(), 5130u);
  EXPECT_NEAR(up.rateHz, 204.8, 1e-6);
  const WalkLog o =
      readLog(data("openshoe-microstrain-250hz/Measurement_100521_31/data_inert.txt"));
  EXPECT_EQ(o.samples.size(), 16785u);
  EXPECT_EQ(o.stats.badRows, 1u);  // its last line is cut short (README)
  ReadOptions raw;
  raw.rateHz = 820.0;
  const WalkLog c = readLog(data("openshoe-c-adis-820hz/OpenShoeDataSet.txt"), raw);
  EXPECT_EQ(c.samples.size(), 51055u);
  const auto truth = readTruth(data("madlab-gaitmap-example/mocap_sample.csv"), Foot::Left);
  ASSERT_EQ(truth.size(), 3870u);
  EXPECT_NEAR(truth[1].t, 0.01, 1e-12);
  EXPECT_NEAR(truth[0].p.x(), 33.25077734375, 1e-9);  // L_FCC, mm -> m
}

}  // namespace
}  // namespace footnav::io
