// OpenShoe / oblu packages and commands, byte for byte against frames built
// the way the firmware builds them:
//   hcarlsso/openshoe-framework src/external_interfaces/external_interface.c
//     assemble_output_data (0xAA package), send_ak (0xA0 acknowledgement);
//   src/external_interfaces/parsing_util.h calc_checksum / has_valid_checksum;
//   src/tables/control_tables.h (command and state IDs), system_states.c (sizes);
// and against the commands GT Silicon's host app sends
//   inertialelements/OpenDaRe .../BluetoothChatFragment.java ({0x34,0x00,0x34},
//   {0x32,0x00,0x32}, {0x22,0x00,0x22}, createAck).
#include "nav/io/openshoe.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace footnav::io::openshoe {
namespace {

using Bytes = std::vector<std::uint8_t>;

/// A transcription of assemble_output_data: the enabled states' memory in
/// ascending state-ID order after a 4-byte header, then the 16-bit sum of
/// header and payload, MSB first. `states` are the big-endian memory images.
Bytes firmwareAssemble(std::uint16_t pkgNumber, const std::vector<Bytes>& states) {
  std::uint8_t tx[512] = {};
  std::uint8_t* header = tx;
  std::uint8_t* write = tx + 4;
  for (const auto& st : states) {
    std::memcpy(write, st.data(), st.size());
    write += st.size();
  }
  header[0] = 0xAA;
  header[1] = static_cast<std::uint8_t>((pkgNumber & 0xFF00) >> 8);
  header[2] = static_cast<std::uint8_t>(pkgNumber & 0xFF);
  header[3] = static_cast<std::uint8_t>(write - (header + 4));
  std::uint16_t checksum = 0;
  for (const std::uint8_t* q = header; q <= write - 1; ++q) checksum += *q;
  *write++ = static_cast<std::uint8_t>(checksum >> 8);
  *write++ = static_cast<std::uint8_t>(checksum & 0xFF);
  return Bytes(tx, write);
}

// Big-endian IEEE-754 images written out by hand.
const Bytes kOne = {0x3F, 0x80, 0x00, 0x00};       // 1.0f
const Bytes kHalf = {0x3F, 0x00, 0x00, 0x00};      // 0.5f
const Bytes kMinusTwo = {0xC0, 0x00, 0x00, 0x00};  // -2.0f
const Bytes kQuarter = {0x3E, 0x80, 0x00, 0x00};   // 0.25f
const Bytes kG = {0x41, 0x1C, 0xE8, 0x0A};         // 9.80665f (0x411CE80A)
const Bytes kZero = {0x00, 0x00, 0x00, 0x00};

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

/// dx (vec4), dP (mat4sym, 10 floats), step_counter (u16): DX_SID 0x30,
/// DP_SID 0x31, STEP_COUNTER_SID 0x32.
Bytes swdrPackage(std::uint16_t number, std::uint16_t steps) {
  const Bytes dx = cat({kOne, kHalf, kZero, kQuarter});
  const Bytes dP = cat({kQuarter, kZero, kZero, kZero, kQuarter, kZero, kZero, kHalf, kZero, kOne});
  const Bytes counter = {static_cast<std::uint8_t>(steps >> 8),
                         static_cast<std::uint8_t>(steps & 0xFF)};
  return firmwareAssemble(number, {dx, dP, counter});
}

/// ts_u (u32) then u_k (f.x f.y f.z g.x g.y g.z): IMU_TS_SID 0x01, U_K_SID 0x13.
Bytes rawPackage(std::uint16_t number, std::uint32_t ts, const Bytes& fz) {
  const Bytes tsBytes = {static_cast<std::uint8_t>(ts >> 24), static_cast<std::uint8_t>(ts >> 16),
                         static_cast<std::uint8_t>(ts >> 8), static_cast<std::uint8_t>(ts)};
  const Bytes uk = cat({kHalf, kMinusTwo, fz, kZero, kQuarter, kOne});
  return firmwareAssemble(number, {tsBytes, uk});
}

struct Result {
  std::vector<ImuSample> samples;
  std::vector<StepDisplacement> steps;
  DecoderCounters counters;
  std::vector<std::uint16_t> acks;
  std::vector<std::uint8_t> acked;
};

Result decode(const Bytes& stream, std::size_t chunk, DecoderOptions opts = {}) {
  Decoder dec(opts);
  Result r;
  for (std::size_t pos = 0; pos < stream.size(); pos += chunk) {
    dec.feed({stream.data() + pos, std::min(chunk, stream.size() - pos)}, r.samples, r.steps);
  }
  dec.finish();
  r.counters = dec.counters();
  r.acks = dec.takePendingAcks();
  r.acked = dec.acknowledgedCommands();
  return r;
}

TEST(OpenShoeCommands, MatchTheFirmwareAndGtSiliconApps) {
  EXPECT_EQ(startStepwiseDrCommand(), (Bytes{0x34, 0x00, 0x34}));
  EXPECT_EQ(stopStepwiseDrCommand(), (Bytes{0x32, 0x00, 0x32, 0x22, 0x00, 0x22}));
  EXPECT_EQ(stopOutputCommand(), (Bytes{0x22, 0x00, 0x22}));
  // createAck: {0x01, P1, P2, (1+P1+P2) / 256, (1+P1+P2) % 256}
  EXPECT_EQ(ackCommand(0x0102), (Bytes{0x01, 0x01, 0x02, 0x00, 0x04}));
  EXPECT_EQ(ackCommand(0xFFFF), (Bytes{0x01, 0xFF, 0xFF, 0x01, 0xFF}));
  // NORMAL_IMU 0x40 with its one mode byte: divider field 1, lossy; and lossless.
  EXPECT_EQ(startRawImuCommand(1, false), (Bytes{0x40, 0x01, 0x00, 0x41}));
  EXPECT_EQ(startRawImuCommand(3, true), (Bytes{0x40, 0x13, 0x00, 0x53}));
  const std::uint8_t args[2] = {0x12, 0x34};
  EXPECT_EQ(buildCommand(0x20, args), (Bytes{0x20, 0x12, 0x34, 0x00, 0x66}));
}

TEST(OpenShoeBuilders, ProduceTheFirmwareBytes) {
  EXPECT_EQ(buildModuleAck(0x34), (Bytes{0xA0, 0x34, 0x00, 0xD4}));  // send_ak
  StepDisplacement step;
  step.dx = 1.0;
  step.dy = 0.5;
  step.dz = 0.0;
  step.dtheta = 0.25;
  step.covariance = {0.25, 0, 0, 0, 0.25, 0, 0, 0.5, 0, 1.0};
  step.stepCounter = 0x0203;
  const Bytes fw = swdrPackage(0x1234, 0x0203);
  EXPECT_EQ(fw.size(), 64u);  // what GT Silicon's app reads per package
  EXPECT_EQ(buildPackage(0x1234, stepwisePayload(step)), fw);
  ImuSample s;
  s.acc = Vec3(0.5, -2.0, 9.80665);
  s.gyr = Vec3(0.0, 0.25, 1.0);
  EXPECT_EQ(buildPackage(7, rawImuPayload(0xDEADBEEF, s)), rawPackage(7, 0xDEADBEEF, kG));
}

TEST(OpenShoeDecoder, StepwisePackage) {
  const Bytes stream = swdrPackage(0x0001, 1);
  const Result r = decode(stream, stream.size());
  ASSERT_EQ(r.steps.size(), 1u);
  const auto& st = r.steps[0];
  EXPECT_EQ(st.packageNumber, 1u);
  EXPECT_DOUBLE_EQ(st.dx, 1.0);
  EXPECT_DOUBLE_EQ(st.dy, 0.5);
  EXPECT_DOUBLE_EQ(st.dz, 0.0);
  EXPECT_DOUBLE_EQ(st.dtheta, 0.25);
  EXPECT_EQ(st.stepCounter, 1u);
  const Eigen::Matrix4d P = st.covarianceMatrix();
  EXPECT_DOUBLE_EQ(P(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(P(1, 1), 0.25);
  EXPECT_DOUBLE_EQ(P(2, 2), 0.5);
  EXPECT_DOUBLE_EQ(P(3, 3), 1.0);
  EXPECT_TRUE(P.isApprox(P.transpose()));
  EXPECT_EQ(r.acks, (std::vector<std::uint16_t>{1}));
  EXPECT_EQ(r.counters.packages, 1u);
  EXPECT_EQ(r.counters.bytesSkipped, 0u);
}

TEST(OpenShoeDecoder, LosslessRetransmissionsAreAckedButDeliveredOnce) {
  Bytes stream = buildModuleAck(kCmdStepwiseDeadReckoning);
  for (const Bytes& p :
       {swdrPackage(1, 1), swdrPackage(1, 1), swdrPackage(2, 2), swdrPackage(4, 3)}) {
    stream.insert(stream.end(), p.begin(), p.end());
  }
  const Result r = decode(stream, 5);
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.counters.duplicatePackages, 1u);
  EXPECT_EQ(r.counters.lostPackages, 1u);
  EXPECT_EQ(r.acks, (std::vector<std::uint16_t>{1, 1, 2, 4}));
  EXPECT_EQ(r.acked, (std::vector<std::uint8_t>{kCmdStepwiseDeadReckoning}));
  EXPECT_EQ(r.counters.acks, 1u);
}

TEST(OpenShoeDecoder, RawImuWithClockWrapGarbageAndBadChecksum) {
  Bytes stream = {0x00, 0xAA, 0x13};  // garbage with a false header
  const std::uint32_t ts0 = 0xFFFF0000u;
  const std::uint32_t tick = 64000000u / 1000u;  // 1 kHz at 64 MHz
  for (std::uint16_t i = 0; i < 10; ++i) {
    Bytes p = rawPackage(static_cast<std::uint16_t>(0xFFFA + i), ts0 + tick * i, kG);
    if (i == 4) p[10] ^= 0x01;  // corrupted on the way: checksum fails
    stream.insert(stream.end(), p.begin(), p.end());
  }
  const Result whole = decode(stream, stream.size());
  ASSERT_EQ(whole.samples.size(), 9u);
  EXPECT_EQ(whole.counters.checksumErrors, 2u);  // the false header and the corrupted one
  EXPECT_EQ(whole.counters.lostPackages, 1u);
  EXPECT_GE(whole.counters.bytesSkipped, 3u + 34u);
  const auto& s0 = whole.samples[0];
  EXPECT_DOUBLE_EQ(s0.t, 0.0);
  EXPECT_DOUBLE_EQ(s0.acc.x(), 0.5);
  EXPECT_DOUBLE_EQ(s0.acc.y(), -2.0);
  EXPECT_NEAR(s0.acc.z(), 9.80665, 1e-6);
  EXPECT_DOUBLE_EQ(s0.gyr.z(), 1.0);
  EXPECT_EQ(s0.seq, 0xFFFAu);
  EXPECT_NEAR(whole.samples.back().t, 0.009, 1e-12);  // across the ts and pkg# wraps
  EXPECT_EQ(whole.samples.back().seq, 0xFFFAu + 9u);
  // Identical whatever the chunking.
  std::mt19937 rng(5);
  for (std::size_t chunk : {1u, 3u, 7u, 64u}) {
    const Result r = decode(stream, chunk);
    ASSERT_EQ(r.samples.size(), whole.samples.size());
    for (std::size_t i = 0; i < r.samples.size(); ++i)
      EXPECT_EQ(r.samples[i].t, whole.samples[i].t);
    EXPECT_EQ(r.counters.bytesSkipped, whole.counters.bytesSkipped);
    EXPECT_EQ(r.counters.checksumErrors, whole.counters.checksumErrors);
  }
}

TEST(OpenShoeDecoder, OptionsAndRejection) {
  DecoderOptions opts;
  opts.axisSigns = Vec3(1, -1, -1);
  opts.timestampHz = 1e6;
  Bytes stream = rawPackage(1, 0, kG);
  const Bytes nanZ = {0x7F, 0xC0, 0x00, 0x00};
  for (const Bytes& p :
       {rawPackage(2, 1000, kG), rawPackage(3, 2000, nanZ), rawPackage(4, 2000, kG)}) {
    stream.insert(stream.end(), p.begin(), p.end());
  }
  const Result r = decode(stream, 11, opts);
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_EQ(r.counters.rejectedSamples, 2u);  // NaN, then a ts that did not advance
  EXPECT_NEAR(r.samples[0].acc.z(), -9.80665, 1e-6);
  EXPECT_DOUBLE_EQ(r.samples[1].t, 0.001);
  // A forced layout refuses packages of the other size.
  opts.layout = PayloadLayout::StepwiseDr;
  const Result s = decode(rawPackage(1, 0, kG), 64, opts);
  EXPECT_EQ(s.counters.unknownPayloads, 1u);
  EXPECT_TRUE(s.samples.empty());
}

TEST(OpenShoeDecoder, TruncatedTailCountedAtFinish) {
  Bytes stream = swdrPackage(1, 1);
  stream.resize(stream.size() - 10);
  const Result r = decode(stream, 8);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(r.counters.bytesSkipped, stream.size());
}

}  // namespace
}  // namespace footnav::io::openshoe
