// Conformance of StreamDecoder with serial-protocol.md and its vectors
// (tests/data/vectors): samples within 1e-6 relative, hostile.json counters,
// and identical results however the stream is chunked.
#include "nav/io/log_io.hpp"
#include "nav/io/stream_decoder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace footnav::io {
namespace {

const std::string kVectors = std::string(FOOTNAV_TEST_DATA) + "/vectors/";

std::vector<std::uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Decoded {
  std::vector<ImuSample> samples;
  DecoderCounters counters;
  Encoding encoding = Encoding::Auto;
  Metadata info;
};

/// Feeds `bytes` in chunks whose sizes come from `nextChunk`.
template <typename ChunkFn>
Decoded decodeChunked(const std::vector<std::uint8_t>& bytes, ChunkFn nextChunk,
                      Encoding forced = Encoding::Auto) {
  StreamDecoder dec(forced);
  Decoded d;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t n = std::min(bytes.size() - pos, std::max<std::size_t>(1, nextChunk()));
    dec.feed({bytes.data() + pos, n}, d.samples);
    pos += n;
  }
  dec.finish(d.samples);
  d.counters = dec.counters();
  d.encoding = dec.encoding();
  d.info = dec.deviceInfo();
  return d;
}

Decoded decodeAll(const std::vector<std::uint8_t>& bytes, Encoding forced = Encoding::Auto) {
  return decodeChunked(
      bytes, [&] { return bytes.size(); }, forced);
}

bool closeRel(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::max(std::fabs(a), std::fabs(b)));
}

void expectSameAsCsv(const std::vector<ImuSample>& got, const std::string& csvPath) {
  const WalkLog expected = readLog(csvPath);
  ASSERT_EQ(got.size(), expected.samples.size()) << csvPath;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const auto& g = got[i];
    const auto& e = expected.samples[i];
    ASSERT_TRUE(closeRel(g.t, e.t)) << csvPath << " row " << i << ": t " << g.t << " vs " << e.t;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(closeRel(g.acc[k], e.acc[k])) << csvPath << " row " << i << " acc" << k;
      ASSERT_TRUE(closeRel(g.gyr[k], e.gyr[k])) << csvPath << " row " << i << " gyr" << k;
      ASSERT_TRUE(closeRel(g.mag[k], e.mag[k])) << csvPath << " row " << i << " mag" << k;
    }
  }
}

void expectSame(const Decoded& a, const Decoded& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].t, b.samples[i].t) << i;
    ASSERT_EQ(a.samples[i].acc, b.samples[i].acc) << i;
    ASSERT_EQ(a.samples[i].seq, b.samples[i].seq) << i;
  }
  const auto& x = a.counters;
  const auto& y = b.counters;
  EXPECT_EQ(x.bytes, y.bytes);
  EXPECT_EQ(x.framesOk, y.framesOk);
  EXPECT_EQ(x.crcErrors, y.crcErrors);
  EXPECT_EQ(x.bytesSkipped, y.bytesSkipped);
  EXPECT_EQ(x.bytesOutsideGoodFrames, y.bytesOutsideGoodFrames);
  EXPECT_EQ(x.unknownFrames, y.unknownFrames);
  EXPECT_EQ(x.samples, y.samples);
  EXPECT_EQ(x.rejectedSamples, y.rejectedSamples);
  EXPECT_EQ(x.lostSamples, y.lostSamples);
  EXPECT_EQ(x.textLines, y.textLines);
  EXPECT_EQ(x.badTextLines, y.badTextLines);
  EXPECT_EQ(a.encoding, b.encoding);
}

TEST(Crc16, CheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc16CcittFalse({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0x29B1);
  EXPECT_EQ(crc16CcittFalse({}), 0xFFFF);
}

TEST(StreamVectors, BasicDecodesToCsv) {
  const auto bytes = readBytes(kVectors + "basic.bin");
  const Decoded d = decodeAll(bytes);
  EXPECT_EQ(d.encoding, Encoding::Binary);
  expectSameAsCsv(d.samples, kVectors + "basic.csv");
  EXPECT_EQ(d.counters.framesOk, 1001u);
  EXPECT_EQ(d.counters.crcErrors, 0u);
  EXPECT_EQ(d.counters.bytesOutsideGoodFrames, 0u);
  EXPECT_EQ(d.counters.lostSamples, 0u);
  EXPECT_EQ(d.counters.bytes, bytes.size());
  EXPECT_FALSE(d.info.empty());
  EXPECT_EQ(metaValue(d.info, "rate_hz"), "100");
}

TEST(StreamVectors, HostileMatchesCsvAndJson) {
  const auto bytes = readBytes(kVectors + "hostile.bin");
  const Decoded d = decodeAll(bytes);
  EXPECT_EQ(d.encoding, Encoding::Binary);
  expectSameAsCsv(d.samples, kVectors + "hostile.csv");
  std::ifstream js(kVectors + "hostile.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_EQ(d.counters.framesOk, j.at("frames_ok").get<std::uint64_t>());
  EXPECT_EQ(d.counters.samples, j.at("samples").get<std::uint64_t>());
  EXPECT_EQ(d.counters.unknownFrames, j.at("unknown_frames").get<std::uint64_t>());
  EXPECT_EQ(d.counters.rejectedSamples, j.at("rejected_samples").get<std::uint64_t>());
  EXPECT_EQ(d.counters.lostSamples, j.at("lost_samples").get<std::uint64_t>());
  EXPECT_EQ(d.counters.bytesOutsideGoodFrames,
            j.at("bytes_outside_good_frames").get<std::uint64_t>());
  EXPECT_GE(d.counters.crcErrors, j.at("corrupted_frames_injected").get<std::uint64_t>());
  EXPECT_EQ(d.samples.size(), d.counters.samples);
}

TEST(StreamVectors, TextDecodesToCsv) {
  const auto bytes = readBytes(kVectors + "text.txt");
  const Decoded d = decodeAll(bytes);
  EXPECT_EQ(d.encoding, Encoding::Text);
  expectSameAsCsv(d.samples, kVectors + "text.csv");
  EXPECT_EQ(d.counters.badTextLines, 4u);
  EXPECT_EQ(d.counters.textLines, d.samples.size());
  EXPECT_EQ(d.counters.lostSamples, 3u);  // the three broken sample lines
  EXPECT_EQ(metaValue(d.info, "rate_hz"), "100");
}

class ChunkingTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ChunkingTest, SameResultForAnyChunking) {
  const auto bytes = readBytes(kVectors + GetParam());
  const Decoded whole = decodeAll(bytes);
  const Decoded single = decodeChunked(bytes, [] { return std::size_t{1}; });
  expectSame(whole, single);
  std::mt19937 rng(1234);
  for (int round = 0; round < 3; ++round) {
    std::uniform_int_distribution<std::size_t> dist(1, round == 0 ? 7 : 300);
    const Decoded random = decodeChunked(bytes, [&] { return dist(rng); });
    expectSame(whole, random);
  }
}

INSTANTIATE_TEST_SUITE_P(Vectors, ChunkingTest,
                         ::testing::Values("basic.bin", "hostile.bin", "text.txt"));

TEST(StreamDecoder, ForcedEncodingsStillDecode) {
  const auto bin = readBytes(kVectors + "hostile.bin");
  const Decoded forced = decodeAll(bin, Encoding::Binary);
  const Decoded autod = decodeAll(bin);
  expectSame(forced, autod);
  const auto txt = readBytes(kVectors + "text.txt");
  const Decoded t = decodeAll(txt, Encoding::Text);
  expectSameAsCsv(t.samples, kVectors + "text.csv");
  // Binary forced on a text stream yields nothing but skipped bytes.
  const Decoded wrong = decodeAll(txt, Encoding::Binary);
  EXPECT_TRUE(wrong.samples.empty());
  EXPECT_EQ(wrong.counters.bytesSkipped, txt.size());
}

ImuSample makeSample(int i, bool mag) {
  ImuSample s;
  s.acc = Vec3(0.1 * i, -0.2, 9.81);
  s.gyr = Vec3(0.01, 0.02 * i, -0.03);
  if (mag) s.mag = Vec3(20.0, -5.0, -44.5 + i);
  return s;
}

TEST(StreamDecoder, EncodeDecodeRoundTripWithWraps) {
  std::vector<std::uint8_t> stream;
  Metadata info = {{"model", "FM9"}, {"fw", "1.4.2"}, {"rate_hz", "200"}};
  auto f = encodeInfoFrame(info);
  stream.insert(stream.end(), f.begin(), f.end());
  const std::uint32_t seq0 = 0xFFFFFFF0u;  // seq and t_us both wrap inside the stream
  const std::uint32_t t0 = 0xFFFFF000u;
  for (int i = 0; i < 40; ++i) {
    if (i == 20) continue;  // one lost frame
    f = encodeSampleFrame(seq0 + static_cast<std::uint32_t>(i),
                          t0 + 5000u * static_cast<std::uint32_t>(i), makeSample(i, i % 2 == 0));
    stream.insert(stream.end(), f.begin(), f.end());
  }
  f = encodeStatusFrame({0x3, 3300});
  stream.insert(stream.end(), f.begin(), f.end());
  const Decoded d = decodeAll(stream);
  ASSERT_EQ(d.samples.size(), 39u);
  EXPECT_EQ(d.counters.lostSamples, 1u);
  EXPECT_EQ(d.counters.framesOk, 41u);
  EXPECT_EQ(d.counters.statusFrames, 1u);
  EXPECT_EQ(d.counters.moduleFaults, 1u);
  EXPECT_EQ(d.counters.moduleOverruns, 1u);
  EXPECT_EQ(d.info, info);
  for (std::size_t k = 0; k < d.samples.size(); ++k) {
    const int i = k < 20 ? static_cast<int>(k) : static_cast<int>(k) + 1;
    const auto& s = d.samples[k];
    EXPECT_NEAR(s.t, 0.005 * i, 1e-12);
    EXPECT_EQ(s.seq, std::uint64_t{seq0} + static_cast<std::uint64_t>(i));
    EXPECT_TRUE(s.hasSeq);
    EXPECT_NEAR(s.acc.x(), 0.1 * i, 1e-5);
    EXPECT_EQ(s.hasMag(), i % 2 == 0);
  }
  StreamDecoder dec;
  std::vector<ImuSample> out;
  dec.feed(stream, out);
  ASSERT_TRUE(dec.status().has_value());
  EXPECT_EQ(dec.status()->supplyMv, 3300);
  EXPECT_DOUBLE_EQ(dec.announcedRateHz(), 200.0);
}

TEST(StreamDecoder, RejectsImplausibleAndSkipsUnknown) {
  std::vector<std::uint8_t> stream;
  auto add = [&](const std::vector<std::uint8_t>& f) {
    stream.insert(stream.end(), f.begin(), f.end());
  };
  ImuSample bad = makeSample(0, false);
  add(encodeSampleFrame(1, 1000, makeSample(0, false)));
  bad.acc.x() = 2500.0;
  add(encodeSampleFrame(2, 2000, bad));
  bad = makeSample(0, false);
  bad.gyr.z() = -101.0;
  add(encodeSampleFrame(3, 3000, bad));
  bad = makeSample(0, false);
  bad.acc.y() = std::numeric_limits<double>::infinity();
  add(encodeSampleFrame(4, 4000, bad));
  const std::vector<std::uint8_t> unknown = {1, 2, 3};
  add(encodeFrame(0x7E, unknown));
  add(encodeStopCommand());  // host-to-module type seen on the wrong side: unknown
  add(encodeSampleFrame(5, 5000, makeSample(5, false)));
  const Decoded d = decodeAll(stream);
  ASSERT_EQ(d.samples.size(), 2u);
  EXPECT_EQ(d.counters.rejectedSamples, 3u);
  EXPECT_EQ(d.counters.unknownFrames, 2u);
  EXPECT_EQ(d.counters.lostSamples, 0u);
  // t is relative to the first kept sample, on the module clock.
  EXPECT_NEAR(d.samples[1].t, 0.004, 1e-12);
}

TEST(StreamDecoder, BadCrcNeverDropsFollowingGoodFrame) {
  std::vector<std::uint8_t> stream;
  auto good1 = encodeSampleFrame(1, 0, makeSample(1, true));
  auto broken = encodeSampleFrame(2, 10000, makeSample(2, true));
  broken[10] ^= 0xFF;
  auto good3 = encodeSampleFrame(3, 20000, makeSample(3, true));
  // A false sync whose len would swallow the next good frame.
  const std::vector<std::uint8_t> falseSync = {0xA5, 0x5A, 0x01, 0xFF};
  for (const auto* f : {&good1, &broken}) stream.insert(stream.end(), f->begin(), f->end());
  stream.insert(stream.end(), falseSync.begin(), falseSync.end());
  stream.insert(stream.end(), good3.begin(), good3.end());
  for (int i = 0; i < 300; ++i) stream.push_back(0x00);
  const Decoded d = decodeAll(stream);
  ASSERT_EQ(d.samples.size(), 2u);
  EXPECT_EQ(d.samples[1].seq, 3u);
  EXPECT_EQ(d.counters.crcErrors, 2u);
  EXPECT_EQ(d.counters.lostSamples, 1u);
  EXPECT_EQ(d.counters.bytesOutsideGoodFrames, broken.size() + falseSync.size() + 300);
}

TEST(StreamDecoder, DamagedStreamIsNotHeldBackUntilTheEnd) {
  // Every good frame is followed by a corrupted one: never two good in a row.
  std::vector<std::uint8_t> stream;
  for (std::uint32_t i = 0; i < 20; ++i) {
    auto good = encodeSampleFrame(2 * i, 10000 * 2 * i, makeSample(1, false));
    auto bad = encodeSampleFrame(2 * i + 1, 10000 * (2 * i + 1), makeSample(1, false));
    bad[12] ^= 0x40;
    stream.insert(stream.end(), good.begin(), good.end());
    stream.insert(stream.end(), bad.begin(), bad.end());
  }
  StreamDecoder dec;
  std::vector<ImuSample> out;
  dec.feed(stream, out);
  EXPECT_EQ(dec.encoding(), Encoding::Binary);  // decided by the 8th good frame
  EXPECT_EQ(out.size(), 20u);
  EXPECT_EQ(dec.counters().lostSamples, 19u);
  EXPECT_EQ(dec.counters().crcErrors, 20u);
}

TEST(StreamDecoder, RepeatedSeqStalledClockAndModuleRestart) {
  std::vector<std::uint8_t> stream;
  auto add = [&](std::uint32_t seq, std::uint32_t tUs) {
    const auto f = encodeSampleFrame(seq, tUs, makeSample(1, false));
    stream.insert(stream.end(), f.begin(), f.end());
  };
  add(100, 1000000);
  add(101, 1010000);
  add(101, 1010000);  // repeated frame: dropped
  add(102, 1010000);  // clock did not advance: dropped, seq seen
  add(103, 1030000);
  add(0, 500);  // module restarted: continues one period later
  add(1, 10500);
  const Decoded d = decodeAll(stream);
  ASSERT_EQ(d.samples.size(), 5u);
  EXPECT_EQ(d.counters.duplicateSamples, 1u);
  EXPECT_EQ(d.counters.nonIncreasingTime, 1u);
  EXPECT_EQ(d.counters.seqResets, 1u);
  EXPECT_EQ(d.counters.lostSamples, 0u);
  EXPECT_NEAR(d.samples[2].t, 0.03, 1e-12);
  EXPECT_NEAR(d.samples[3].t, 0.04, 1e-12);
  EXPECT_NEAR(d.samples[4].t, 0.05, 1e-12);
  for (std::size_t i = 1; i < d.samples.size(); ++i) {
    EXPECT_GT(d.samples[i].seq, d.samples[i - 1].seq);
  }
}

TEST(StreamDecoder, TruncatedFrameAtEndIsCounted) {
  auto f = encodeSampleFrame(1, 0, makeSample(1, true));
  auto g = encodeSampleFrame(2, 10000, makeSample(2, true));
  std::vector<std::uint8_t> stream(f);
  stream.insert(stream.end(), g.begin(), g.begin() + 20);
  const Decoded d = decodeAll(stream);
  EXPECT_EQ(d.samples.size(), 1u);
  EXPECT_EQ(d.counters.bytesOutsideGoodFrames, 20u);
  EXPECT_EQ(d.encoding, Encoding::Binary);  // decided at the end from one good frame
}

TEST(StreamDecoder, TextWithHeaderCrlfAndNoFinalNewline) {
  std::string text = "garbage\x01\x02\r\n# rate_hz: 50\r\nt,ax,ay,az,gx,gy,gz\r\n";
  for (int i = 0; i < 5; ++i) {
    ImuSample s = makeSample(i, false);
    s.t = 10.0 + 0.02 * i;
    if (i == 3) continue;  // a lost line
    text += encodeTextLine(s);
  }
  text += "10.1,1,2,3,4,5,6";  // unterminated but complete
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  const Decoded d = decodeAll(bytes);
  EXPECT_EQ(d.encoding, Encoding::Text);
  ASSERT_EQ(d.samples.size(), 5u);
  EXPECT_DOUBLE_EQ(d.samples[0].t, 0.0);
  EXPECT_NEAR(d.samples[4].t, 0.1, 1e-12);
  EXPECT_EQ(d.counters.badTextLines, 1u);
  EXPECT_EQ(d.counters.lostSamples, 1u);
  EXPECT_EQ(d.counters.bytesSkipped, 11u);
  EXPECT_FALSE(d.samples[0].hasMag());
}

TEST(StreamDecoder, EncoderRejectsOversizedPayload) {
  const std::vector<std::uint8_t> big(256, 0);
  EXPECT_THROW((void)encodeFrame(0x10, big), std::invalid_argument);
  EXPECT_THROW((void)encodingFromString("serial"), std::invalid_argument);
  EXPECT_EQ(encodingFromString("text"), Encoding::Text);
  EXPECT_EQ(toString(Encoding::Binary), "binary");
}

}  // namespace
}  // namespace footnav::io
