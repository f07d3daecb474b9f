// Writers read back by the readers (log-format.md sections 1-4).
#include "nav/io/log_io.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace footnav::io {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("footnav_io_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

WalkLog sampleLog(bool mag) {
  WalkLog log;
  log.meta = {{"rate_hz", "100"}, {"device", "model=FM9;fw=1.4.2"}, {"note", "two\nlines"}};
  log.rateHz = 100.0;
  for (int i = 0; i < 20; ++i) {
    ImuSample s;
    s.t = i * 0.01;
    s.acc = Vec3(0.123456789123 * i, -0.2, 9.81);
    s.gyr = Vec3(1e-7 * i, 0.5, -0.05);
    if (mag && i % 3 != 0) s.mag = Vec3(20.0 + i, -5, -44.5);
    s.seq = 1000 + static_cast<std::uint64_t>(i);
    s.hasSeq = i != 4;
    log.samples.push_back(s);
  }
  log.hasMag = mag;
  return log;
}

TEST(WriteLog, RoundTripsWithNineSignificantDigits) {
  const WalkLog log = sampleLog(true);
  std::ostringstream os;
  writeLog(os, log);
  const std::string text = os.str();
  EXPECT_EQ(text.rfind("# footnav log v1\n# rate_hz: 100\n", 0), 0u);
  EXPECT_NE(text.find("# note: two lines\n"), std::string::npos);
  EXPECT_NE(text.find("t,ax,ay,az,gx,gy,gz,mx,my,mz,seq\n"), std::string::npos);
  const WalkLog back = parseLog(text, "back.csv");
  ASSERT_EQ(back.samples.size(), log.samples.size());
  EXPECT_DOUBLE_EQ(back.rateHz, 100.0);
  EXPECT_EQ(metaValue(back.meta, "device"), "model=FM9;fw=1.4.2");
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const auto& a = log.samples[i];
    const auto& b = back.samples[i];
    EXPECT_NEAR(b.acc.x(), a.acc.x(), 1e-8 * std::max(1.0, std::fabs(a.acc.x())));
    EXPECT_NEAR(b.gyr.x(), a.gyr.x(), 1e-15);
    EXPECT_EQ(b.hasMag(), a.hasMag()) << i;
    EXPECT_EQ(b.hasSeq, a.hasSeq) << i;
    if (a.hasSeq) {
      EXPECT_EQ(b.seq, a.seq);
    }
  }
  EXPECT_NE(text.find("\n0.08,0.987654313,"), std::string::npos);  // 0.123456789123 * 8, %.9g
}

TEST(WriteLog, NoMagnetometerColumnsWithoutReadings) {
  WalkLog log = sampleLog(false);
  for (auto& s : log.samples) s.hasSeq = false;
  log.meta.clear();
  std::ostringstream os;
  writeLog(os, log);
  EXPECT_NE(os.str().find("# rate_hz: 100\nt,ax,ay,az,gx,gy,gz\n"), std::string::npos);
}

TEST(WriteLog, FileRoundTripAndUnwritablePath) {
  const std::string path = tempPath("log.csv");
  writeLogFile(path, sampleLog(true));
  EXPECT_EQ(readLog(path).samples.size(), 20u);
  std::filesystem::remove(path);
  EXPECT_THROW(writeLogFile("/nonexistent-dir/x.csv", sampleLog(true)), std::runtime_error);
}

TEST(Tracks, WriteAndReadBack) {
  std::vector<TrackRow> rows;
  for (int i = 0; i < 100; ++i) {
    TrackRow r;
    r.t = i * 0.01;
    r.p = Vec3(1.0000004 * i, -2.5e-7, -0.0000004);
    r.v = Vec3(0.1, -0.2, 1e9);
    r.rpyDeg = Vec3(-179.99996, 0.5, 45.123456);
    r.zupt = i % 2 == 0;
    rows.push_back(r);
  }
  const std::string path = tempPath("track.csv");
  writeTrackFile(path, rows, {{"log", "walk.csv"}, {"filter", "oekf"}});
  const auto back = readTrack(path);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(back[i].t, rows[i].t, 5e-7);
    EXPECT_NEAR(back[i].p.x(), rows[i].p.x(), 5e-7);
    EXPECT_NEAR(back[i].v.z(), rows[i].v.z(), 5e-7);
    EXPECT_NEAR(back[i].rpyDeg.x(), rows[i].rpyDeg.x(), 5e-5);
    EXPECT_NEAR(back[i].rpyDeg.z(), rows[i].rpyDeg.z(), 5e-5);
    EXPECT_EQ(back[i].zupt, rows[i].zupt);
  }
  std::ostringstream os;
  writeTrack(os, {rows[3]}, {{"log", "walk.csv"}});
  EXPECT_EQ(os.str(),
            "# log: walk.csv\nt,x,y,z,vx,vy,vz,roll,pitch,yaw,zupt\n"
            "0.030000,3.000001,0.000000,0.000000,0.100000,-0.200000,1000000000.000000,"
            "-180.0000,0.5000,45.1235,0\n");
  std::filesystem::remove(path);
}

TEST(Tracks, ParseFromMemoryAnyColumnOrder) {
  const auto rows = parseTrack(
      "# c: d\nzupt,t,x,y,z,vx,vy,vz,roll,pitch,yaw,extra\n1,0.5,1,2,3,4,5,6,7,8,9,x\n", "mem.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].zupt);
  EXPECT_DOUBLE_EQ(rows[0].t, 0.5);
  EXPECT_EQ(rows[0].rpyDeg, Vec3(7, 8, 9));
  EXPECT_THROW((void)parseTrack("t,x,y\n", "mem.csv"), InputError);
}

TEST(Tracks, BadTrackNamesLine) {
  const std::string path = tempPath("bad_track.csv");
  {
    std::ofstream out(path);
    out << "# "
           "c\nt,x,y,z,vx,vy,vz,roll,pitch,yaw,zupt\n0,0,0,0,0,0,0,0,0,0,1\n0,0,0,0,0,x,0,0,0,0,"
           "1\n";
  }
  try {
    (void)readTrack(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4u);
  }
  std::filesystem::remove(path);
}

TEST(Truth, WriteAndReadBack) {
  std::vector<TruthPoint> truth = {{0.0, Vec3(0, 2.5, 0), 160.974394},
                                   {0.5, Vec3(1, 2, 0.1), kNaN}};
  std::ostringstream os;
  writeTruth(os, truth);
  EXPECT_EQ(os.str(), "t,x,y,z,yaw\n0,0,2.5,0,160.974394\n0.5,1,2,0.1,\n");
  const auto back = parseTruth(os.str(), "t.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(std::isnan(back[1].yawDeg));
  truth[0].yawDeg = kNaN;
  std::ostringstream os2;
  writeTruth(os2, truth);
  EXPECT_EQ(os2.str().rfind("t,x,y,z\n", 0), 0u);
}

TEST(Checkpoints, WriteAndReadBack) {
  const std::vector<Checkpoint> cps = {{0, 2.5, "start"}, {-2.9, 3.5, ""}, {0.1, 2.6, "a, \"b\""}};
  std::ostringstream os;
  writeCheckpoints(os, cps);
  EXPECT_EQ(os.str(), "x,y,label\n0,2.5,start\n-2.9,3.5,\n0.1,2.6,\"a, \"\"b\"\"\"\n");
  const auto back = parseCheckpoints(os.str(), "cp.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[2].label, "a, \"b\"");
  EXPECT_DOUBLE_EQ(back[1].x, -2.9);
}

}  // namespace
}  // namespace footnav::io
