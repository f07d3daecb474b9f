// Issue 13: every byte stream the link speaks opens as a file, told apart by
// content, and yields the samples the live receiver yields (the conformance
// vectors of serial-protocol.md).
#include "nav/io/log_io.hpp"
#include "nav/io/openshoe.hpp"
#include "nav/io/stream_file.hpp"

#include <gtest/gtest.h>

#include <string>

namespace footnav::io {
namespace {

const std::string kVectors = std::string(FOOTNAV_TEST_DATA) + "/vectors/";

void expectSameSamples(const WalkLog& got, const WalkLog& want) {
  ASSERT_EQ(got.samples.size(), want.samples.size());
  for (std::size_t i = 0; i < got.samples.size(); ++i) {
    EXPECT_NEAR(got.samples[i].t, want.samples[i].t, 1e-6) << i;
    EXPECT_LT((got.samples[i].acc - want.samples[i].acc).norm(), 1e-5) << i;
    EXPECT_LT((got.samples[i].gyr - want.samples[i].gyr).norm(), 1e-6) << i;
  }
}

TEST(StreamFile, AnFnb1StreamOpensAsAWalk) {
  const WalkLog log = readLog(kVectors + "basic.bin");
  EXPECT_EQ(log.format, LogFormat::Fnb1);
  EXPECT_DOUBLE_EQ(log.rateHz, 100.0);  // announced in the device-info frame
  EXPECT_TRUE(log.hasMag);
  expectSameSamples(log, readLog(kVectors + "basic.csv"));
}

TEST(StreamFile, AHostileFnb1StreamKeepsEveryGoodSampleAndCountsTheRest) {
  const WalkLog log = readLog(kVectors + "hostile.bin");
  EXPECT_EQ(log.format, LogFormat::Fnb1);
  expectSameSamples(log, readLog(kVectors + "hostile.csv"));
  EXPECT_GT(log.stats.lostSamples, 0u);
  EXPECT_FALSE(log.stats.warnings.empty());
}

TEST(StreamFile, ATextCaptureWithBrokenLinesOpensAsAWalk) {
  for (bool skip : {false, true}) {  // the same decision either way
    ReadOptions o;
    o.skipBadRows = skip;
    const WalkLog log = readLog(kVectors + "text.txt", o);
    EXPECT_EQ(log.format, LogFormat::Text);
    EXPECT_EQ(log.stats.badRows, 0u);        // the link's damage, not bad rows of a log
    EXPECT_EQ(log.stats.streamDamaged, 4u);  // the four broken lines
    expectSameSamples(log, readLog(kVectors + "text.csv"));
  }
}

TEST(StreamFile, AnOpenShoeStreamOpensAsAWalk) {
  std::vector<std::uint8_t> bytes;
  for (std::uint16_t n = 0; n < 50; ++n) {
    std::array<std::uint8_t, openshoe::kRawImuPayload> payload{};
    const std::uint32_t ts = 640000u * n;  // 100 Hz at 64 MHz
    payload[0] = std::uint8_t(ts >> 24);
    payload[1] = std::uint8_t(ts >> 16);
    payload[2] = std::uint8_t(ts >> 8);
    payload[3] = std::uint8_t(ts);
    const auto pkg = openshoe::buildPackage(n, payload);
    bytes.insert(bytes.end(), pkg.begin(), pkg.end());
  }
  EXPECT_EQ(sniffBinaryStream(bytes), StreamKind::OpenShoe);
  const WalkLog log = parseLog(
      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "os.bin");
  EXPECT_EQ(log.format, LogFormat::OpenShoeStream);
  ASSERT_EQ(log.samples.size(), 50u);
  EXPECT_NEAR(log.rateHz, 100.0, 1e-6);
}

TEST(StreamFile, BinaryGarbageGetsOneSentence) {
  std::string junk(4096, '\0');
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = char((i * 7919u) % 251u);
  try {
    (void)parseLog(junk, "junk.bin");
    FAIL() << "junk was read as a walk";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tried the FNB1, OpenShoe and x-IMU3"), std::string::npos)
        << e.what();
  }
}

TEST(StreamFile, ALogIsNeverTakenForAStream) {
  EXPECT_EQ(sniffBinaryStream(std::span<const std::uint8_t>()), StreamKind::None);
  const WalkLog log = readLog(kVectors + "basic.csv");
  EXPECT_EQ(log.format, LogFormat::FootnavV1);
}

}  // namespace
}  // namespace footnav::io
