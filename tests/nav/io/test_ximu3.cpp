// The x-IMU3 stream against the conformance vectors of x-imu3-protocol.md
// section 10 (tests/data/vectors/ximu3, made by an independent encoder):
// every message bit-exact under any chunking, the damaged stream's counters
// exactly as listed, the merge into footnav samples, and the encoders byte for
// byte against the vectors.
#include "nav/io/ximu3.hpp"

#include "nav/io/stream_decoder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace footnav::io::ximu3 {
namespace {

const std::string kDir = std::string(FOOTNAV_TEST_DATA) + "/vectors/ximu3/";
using Bytes = std::vector<std::uint8_t>;

Bytes readBytes(const std::string& name) {
  std::ifstream f(kDir + name, std::ios::binary);
  EXPECT_TRUE(f.good()) << name;
  return Bytes(std::istreambuf_iterator<char>(f), {});
}

float toF(const std::string& s) { return std::strtof(s.c_str(), nullptr); }

/// One expected data message: type, t_us, the float32 of each field.
struct Row {
  char type = 0;
  std::uint64_t tUs = 0;
  std::vector<float> v;
};

std::vector<Row> expectedCsv() {
  std::ifstream f(kDir + "expected.csv");
  std::string line;
  std::getline(f, line);  // header
  std::vector<Row> rows;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    while (cells.size() < 11) cells.emplace_back();
    Row r;
    r.type = cells[0][0];
    r.tUs = std::stoull(cells[1]);
    const std::size_t from = r.type == 'I' ? 2 : 8;
    const std::size_t to = r.type == 'I' ? 8 : 11;
    for (std::size_t i = from; i < to; ++i) r.v.push_back(toF(cells[i]));
    rows.push_back(r);
  }
  return rows;
}

nlohmann::json hostileJson() {
  std::ifstream f(kDir + "expected_hostile.json");
  return nlohmann::json::parse(f);
}

/// Feeds `bytes` in pieces of `chunk` (0 = all at once, -1 = random sizes).
struct Fed {
  std::vector<Message> msgs;
  Counters c;
};
Fed receive(const Bytes& bytes, int chunk, std::uint32_t seed = 7) {
  Receiver rx;
  Fed r;
  std::mt19937 rng(seed);
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::size_t n = bytes.size() - pos;
    if (chunk > 0) n = std::min<std::size_t>(n, static_cast<std::size_t>(chunk));
    if (chunk < 0)
      n = std::min<std::size_t>(n, std::uniform_int_distribution<std::size_t>(1, 300)(rng));
    rx.feed({bytes.data() + pos, n}, r.msgs);
    pos += n;
  }
  rx.finish();
  r.c = rx.counters();
  return r;
}

void expectBitExact(const Message& m, const Row& want, std::size_t i) {
  ASSERT_EQ(m.type, want.type) << "message " << i;
  ASSERT_EQ(m.tUs, want.tUs) << "message " << i;
  ASSERT_EQ(m.count, want.v.size()) << "message " << i;
  for (std::size_t k = 0; k < want.v.size(); ++k) {
    ASSERT_EQ(std::bit_cast<std::uint32_t>(m.v[k]), std::bit_cast<std::uint32_t>(want.v[k]))
        << "message " << i << " argument " << k << ": " << m.v[k] << " != " << want.v[k];
  }
}

void expectDecodesToCsv(const std::string& file, bool binary) {
  const Bytes bytes = readBytes(file);
  const std::vector<Row> want = expectedCsv();
  ASSERT_EQ(want.size(), 839u);
  for (int chunk : {0, 1, 2, 3, 7, 33, 34, 35, 4096, -1}) {
    SCOPED_TRACE(file + " in pieces of " + std::to_string(chunk));
    const Fed r = receive(bytes, chunk, static_cast<std::uint32_t>(chunk + 100));
    ASSERT_EQ(r.msgs.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      expectBitExact(r.msgs[i], want[i], i);
      ASSERT_EQ(r.msgs[i].binary, binary);
    }
    EXPECT_EQ(r.c.frames, 839u);
    EXPECT_EQ(r.c.inertial, 800u);
    EXPECT_EQ(r.c.magnetometer, 39u);
    EXPECT_EQ(r.c.damagedFrames(), 0u);
    EXPECT_EQ(r.c.unterminatedTailBytes, 0u);
    EXPECT_EQ(r.c.bytes, bytes.size());
  }
}

TEST(XImu3Vectors, AsciiDecodesBitExactUnderAnyChunking) { expectDecodesToCsv("ascii.txt", false); }

TEST(XImu3Vectors, BinaryDecodesBitExactUnderAnyChunking) {
  expectDecodesToCsv("binary.bin", true);
}

TEST(XImu3Vectors, HostileCountsAndRecoveredMessagesAsListed) {
  const Bytes bytes = readBytes("hostile.bin");
  const nlohmann::json j = hostileJson();
  ASSERT_EQ(bytes.size(), j["bytes"].get<std::size_t>());
  const auto& want = j["counts"];
  for (int chunk : {0, 1, 2, 3, 7, 33, 34, 35, 4096, -1}) {
    SCOPED_TRACE("hostile.bin in pieces of " + std::to_string(chunk));
    const Fed r = receive(bytes, chunk, static_cast<std::uint32_t>(chunk + 200));
    EXPECT_EQ(r.c.frames, want["frames"].get<std::uint64_t>());
    EXPECT_EQ(r.c.inertial, want["inertial"].get<std::uint64_t>());
    EXPECT_EQ(r.c.magnetometer, want["magnetometer"].get<std::uint64_t>());
    EXPECT_EQ(r.c.otherKnown, want["other_known"].get<std::uint64_t>());
    EXPECT_EQ(r.c.commands, want["commands"].get<std::uint64_t>());
    EXPECT_EQ(r.c.badJson, want["bad_json"].get<std::uint64_t>());
    EXPECT_EQ(r.c.unknownId, want["unknown_id"].get<std::uint64_t>());
    EXPECT_EQ(r.c.badLength, want["bad_length"].get<std::uint64_t>());
    EXPECT_EQ(r.c.badEscape, want["bad_escape"].get<std::uint64_t>());
    EXPECT_EQ(r.c.asciiParseError, want["ascii_parse_error"].get<std::uint64_t>());
    EXPECT_EQ(r.c.overrun, want["overrun"].get<std::uint64_t>());
    EXPECT_EQ(r.c.unterminatedTailBytes, want["unterminated_tail_bytes"].get<std::uint64_t>());
    // The per-frame counters add up to the frames.
    EXPECT_EQ(r.c.frames, r.c.inertial + r.c.magnetometer + r.c.otherKnown + r.c.commands +
                              r.c.damagedFrames());
    // Damaged frames' bytes: the listing's non-sample frames minus the good ones.
    std::uint64_t badBytes = 0;
    for (const auto& f : j["frames"]) {
      const std::string res = f["result"];
      if (res != "commands" && res != "other_known") badBytes += f["length"].get<std::uint64_t>();
    }
    EXPECT_EQ(r.c.badFrameBytes, badBytes);

    // Samples, in order, bit-exact.
    std::vector<const Message*> samples;
    std::vector<const Message*> others;
    for (const Message& m : r.msgs)
      (m.type == 'I' || m.type == 'M' ? samples : others).push_back(&m);
    const auto& rec = j["recovered"];
    ASSERT_EQ(samples.size(), rec.size());
    for (std::size_t i = 0; i < rec.size(); ++i) {
      Row w;
      w.type = rec[i][0].get<std::string>()[0];
      w.tUs = rec[i][1].get<std::uint64_t>();
      for (std::size_t k = 2; k < rec[i].size(); ++k) w.v.push_back(toF(rec[i][k]));
      expectBitExact(*samples[i], w, i);
    }
    // Commands, temperature, battery and notifications, with their values.
    const auto& om = j["other_messages"];
    ASSERT_EQ(others.size(), om.size());
    for (std::size_t i = 0; i < om.size(); ++i) {
      const Message& m = *others[i];
      const std::string type = om[i]["type"];
      if (type == "command") {
        EXPECT_EQ(m.type, '{');
        EXPECT_EQ(m.text, om[i]["json"].get<std::string>());
        continue;
      }
      EXPECT_EQ(std::string(1, m.type), type);
      EXPECT_EQ(m.tUs, om[i]["t_us"].get<std::uint64_t>());
      if (om[i].contains("text")) {
        EXPECT_EQ(m.text, om[i]["text"].get<std::string>());
      }
      if (om[i].contains("values")) {
        ASSERT_EQ(m.count, om[i]["values"].size());
        for (std::size_t k = 0; k < m.count; ++k) EXPECT_EQ(m.v[k], toF(om[i]["values"][k]));
      }
    }
  }
}

TEST(XImu3Stuffing, CasesOfTheVectorFile) {
  std::ifstream f(kDir + "stuffing.txt");
  std::string line;
  const auto hex = [](const std::string& s) {
    Bytes b;
    std::stringstream ss(s);
    std::string h;
    while (ss >> h) b.push_back(static_cast<std::uint8_t>(std::stoul(h, nullptr, 16)));
    return b;
  };
  int cases = 0;
  int invalid = 0;
  while (std::getline(f, line)) {
    std::vector<std::string> parts;
    std::stringstream ss(line);
    std::string p;
    while (std::getline(ss, p, '|')) parts.push_back(p);
    if (line.rfind("# invalid", 0) == 0) {
      for (std::size_t i = 1; i < parts.size(); ++i) {
        const Bytes wire = hex(parts[i]);
        Receiver rx;
        std::vector<Message> out;
        rx.feed(wire, out);
        EXPECT_EQ(rx.counters().badEscape, 1u) << parts[i];
        EXPECT_TRUE(out.empty());
        ++invalid;
      }
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    ASSERT_EQ(parts.size(), 3u) << line;
    const Bytes body = hex(parts[1]);
    Bytes wire = hex(parts[2]);
    ASSERT_EQ(wire.back(), kEnd);
    wire.pop_back();
    EXPECT_EQ(stuff(body), wire) << parts[0];
    Bytes back;
    EXPECT_TRUE(unstuff(wire, back)) << parts[0];
    EXPECT_EQ(back, body) << parts[0];
    ++cases;
  }
  EXPECT_EQ(cases, 8);
  EXPECT_EQ(invalid, 3);
}

TEST(XImu3Encoders, ReproduceTheVectorsByteForByte) {
  const std::vector<Row> rows = expectedCsv();
  std::string ascii;
  Bytes binary;
  for (const Row& r : rows) {
    ascii += encodeAscii(r.type, r.tUs, r.v);
    const Bytes b = encodeBinary(r.type, r.tUs, r.v);
    binary.insert(binary.end(), b.begin(), b.end());
  }
  const Bytes wantAscii = readBytes("ascii.txt");
  EXPECT_EQ(ascii, std::string(wantAscii.begin(), wantAscii.end()));
  EXPECT_EQ(binary, readBytes("binary.bin"));
}

// ------------------------------------------------------- samples (Decoder)

std::vector<ImuSample> decode(const Bytes& bytes, Decoder& d, int chunk = 0) {
  std::vector<ImuSample> out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t n =
        chunk > 0 ? std::min<std::size_t>(bytes.size() - pos, chunk) : bytes.size() - pos;
    d.feed({bytes.data() + pos, n}, out);
    pos += n;
  }
  d.finish(out);
  return out;
}

TEST(XImu3Decoder, SamplesInFootnavUnitsWithTheMagnetometerHeld) {
  const std::vector<Row> rows = expectedCsv();
  for (const char* file : {"ascii.txt", "binary.bin"}) {
    SCOPED_TRACE(file);
    Decoder d;
    const std::vector<ImuSample> s = decode(readBytes(file), d, 35);
    ASSERT_EQ(s.size(), 800u);
    EXPECT_EQ(d.counters().samples, 800u);
    EXPECT_EQ(d.counters().lostSamples, 0u);
    EXPECT_EQ(d.counters().lostMagnetometer, 0u);
    EXPECT_EQ(d.counters().clippedSamples, 0u);
    EXPECT_DOUBLE_EQ(d.rateHz(), 400.0);
    std::size_t k = 0;
    std::uint64_t t0 = 0;
    Vec3 mag = Vec3::Constant(kNaN);
    bool first = true;
    // The samples before the first magnetometer message take its reading.
    for (const Row& r : rows) {
      if (r.type == 'M') {
        mag = Vec3(r.v[0], r.v[1], r.v[2]) * 50.0;
        break;
      }
    }
    for (const Row& r : rows) {
      if (r.type == 'M') {
        mag = Vec3(r.v[0], r.v[1], r.v[2]) * 50.0;
        continue;
      }
      if (first) t0 = r.tUs;
      first = false;
      const ImuSample& x = s[k++];
      EXPECT_EQ(x.t, static_cast<double>(r.tUs - t0) * 1e-6);
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(x.gyr[a], static_cast<double>(r.v[a]) * kDegToRad);
        EXPECT_EQ(x.acc[a], static_cast<double>(r.v[3 + a]) * kStandardGravity);
        EXPECT_EQ(x.mag[a], mag[a]);
      }
    }
    // Still and flat at the start: +1 g up, footnav's z.
    EXPECT_NEAR(s[0].acc.z(), kStandardGravity, 0.05);
    EXPECT_EQ(metaValue(d.deviceInfo(), "protocol"), "x-imu3");
    EXPECT_EQ(metaValue(d.deviceInfo(), "form"), file[0] == 'a' ? "ascii" : "binary");
    // The timestamps cross 2^32 us without a jump.
    EXPECT_NEAR(s.back().t, 1.9975, 0.01);
  }
}

TEST(XImu3Decoder, HostileStreamLosesOnlyWhatIsListed) {
  const nlohmann::json j = hostileJson();
  for (int chunk : {0, 1, 34}) {
    Decoder d;
    const std::vector<ImuSample> s = decode(readBytes("hostile.bin"), d, chunk);
    EXPECT_EQ(s.size(), 789u);
    // Gaps in the timestamps: the lost inertial samples but the last (the
    // stream ends inside it: unterminated tail), the lost magnetometer one.
    EXPECT_EQ(d.counters().lostSamples, j["lost"]["inertial"].size() - 1);
    EXPECT_EQ(d.counters().lostMagnetometer, j["lost"]["magnetometer"].size());
    EXPECT_EQ(d.counters().frames, 845u);
    EXPECT_EQ(metaValue(d.deviceInfo(), "serial_number"), "0123ABCD");
    EXPECT_EQ(metaValue(d.deviceInfo(), "device_name"), "x-IMU3");
    EXPECT_EQ(metaValue(d.deviceInfo(), "interface"), "USB");
    EXPECT_EQ(metaValue(d.deviceInfo(), "inertial_message_rate_divisor"), "1");
    EXPECT_EQ(metaValue(d.deviceInfo(), "form"), "mixed");
    const auto responses = d.takeResponses();
    ASSERT_EQ(responses.size(), 2u);
    EXPECT_EQ(responses[0].key, "inertialmessageratedivisor");
    EXPECT_EQ(responses[0].value, "1");
    EXPECT_EQ(responses[1].key, "ping");
    ASSERT_TRUE(d.temperatureC());
    EXPECT_FLOAT_EQ(*d.temperatureC(), 31.25f);
    ASSERT_TRUE(d.battery());
    EXPECT_FLOAT_EQ((*d.battery())[0], 87.5f);
    ASSERT_EQ(d.notifications().size(), 2u);
    EXPECT_EQ(d.notifications()[0], "Note: left foot, step 3");
    double last = -1;
    for (const ImuSample& x : s) {
      EXPECT_GT(x.t, last);
      last = x.t;
      EXPECT_TRUE(x.hasMag());
    }
  }
}

Bytes inertialStream(const std::vector<std::pair<std::uint64_t, std::array<float, 6>>>& msgs) {
  Bytes out;
  for (const auto& [t, v] : msgs) {
    const Bytes b = encodeBinary('I', t, v);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

TEST(XImu3Decoder, CountsClippingAtTheAccelerometerRange) {
  std::vector<std::pair<std::uint64_t, std::array<float, 6>>> msgs;
  for (int i = 0; i < 200; ++i) {
    const float az = i == 100 ? 23.9993f : i == 101 ? -24.0f : i == 102 ? 16.0f : 1.0f;
    msgs.push_back({1000000u + 2500u * static_cast<std::uint64_t>(i), {0, 0, 0, 0, 0, az}});
  }
  const Bytes bytes = inertialStream(msgs);
  Decoder current;
  EXPECT_EQ(decode(bytes, current).size(), 200u);
  EXPECT_EQ(current.counters().clippedSamples, 2u);
  EXPECT_FLOAT_EQ(static_cast<float>(current.counters().peakAccG), 24.0f);
  DecoderOptions pre2020;
  pre2020.accelRangeG = 16.0;
  Decoder old(pre2020);
  (void)decode(bytes, old);
  EXPECT_EQ(old.counters().clippedSamples, 3u);
}

TEST(XImu3Decoder, DuplicatesGapsAndDiscontinuities) {
  std::vector<std::pair<std::uint64_t, std::array<float, 6>>> msgs;
  std::uint64_t t = 5000000;
  for (int i = 0; i < 300; ++i) {
    if (i == 50) t += 2500 * 3;   // 3 lost
    if (i == 100) t -= 1000000;   // backward: a restart
    if (i == 150) t += 60000000;  // a minute forward: a discontinuity
    msgs.push_back({t, {0, 0, 0, 0, 0, 1}});
    if (i == 200) msgs.push_back({t, {0, 0, 0, 0, 0, 1}});  // repeated
    t += 2500;
  }
  Decoder d;
  const std::vector<ImuSample> s = decode(inertialStream(msgs), d);
  ASSERT_EQ(s.size(), 300u);
  EXPECT_EQ(d.counters().lostSamples, 3u);
  EXPECT_EQ(d.counters().duplicateSamples, 1u);
  EXPECT_EQ(d.counters().timeDiscontinuities, 2u);
  for (std::size_t i = 1; i < s.size(); ++i) {
    EXPECT_GT(s[i].t, s[i - 1].t);
    EXPECT_LT(s[i].t - s[i - 1].t, 0.011) << i;
  }
  // No magnetometer: the samples wait 0.25 s for one, then go without.
  EXPECT_FALSE(s[0].hasMag());
}

TEST(XImu3Receiver, CrLfTextFramesAndMixedForms) {
  std::string text = "I,1000000,0.0000,0.0000,0.0000,0.0000,0.0000,1.0000\r\n";
  text += "{\"firmware_version\":\"v1.2.3\"}\r\n";
  text += "N,1000100,Hello, world\r\n";
  text += "U,1000200,text status\n";           // API main: text U
  text += "L,1000300,0.1000,0.2000,0.3000\n";  // API main: 3-float L
  text += "Y,1000400,1.0000\n";
  text += "I,1000500,0.0000,0.0000\n";  // too few fields
  text += "I,-1000500,0,0,0,0,0,1\n";   // signed timestamp
  text += "I,1000600,0,0,0,0,0,nan\n";  // not a decimal
  text += "K,1000700,1.0\n";            // unassigned letter
  text += "{\"a\":1,\"b\":2}\n";        // two keys
  Bytes bytes(text.begin(), text.end());
  const float one[6] = {0, 0, 0, 0, 0, 1};
  const Bytes b = encodeBinary('I', 1002500, one);
  bytes.insert(bytes.end(), b.begin(), b.end());
  const Bytes n = encodeText('N', 1002600, "a\nb", true);  // an LF inside: escaped
  bytes.insert(bytes.end(), n.begin(), n.end());
  const Fed r = receive(bytes, 1);
  EXPECT_EQ(r.c.crlfFrames, 3u);
  EXPECT_EQ(r.c.inertial, 2u);
  EXPECT_EQ(r.c.commands, 1u);
  EXPECT_EQ(r.c.otherKnown, 5u);
  EXPECT_EQ(r.c.asciiParseError, 3u);
  EXPECT_EQ(r.c.unknownId, 1u);
  EXPECT_EQ(r.c.badJson, 1u);
  ASSERT_EQ(r.msgs.size(), 8u);
  EXPECT_EQ(r.msgs[2].text, "Hello, world");
  EXPECT_EQ(r.msgs[3].text, "text status");
  EXPECT_EQ(r.msgs[4].count, 3);
  EXPECT_EQ(r.msgs[7].text, "a\nb");
  EXPECT_TRUE(r.msgs[6].binary);
  EXPECT_FALSE(r.msgs[0].binary);
}

TEST(XImu3Receiver, OverrunDiscardsThroughTheNextLf) {
  Bytes bytes(5000, 'x');
  bytes.push_back(kEnd);
  const std::string good = "I,1,0,0,0,0,0,1\n";
  bytes.insert(bytes.end(), good.begin(), good.end());
  const Fed r = receive(bytes, 4096);
  EXPECT_EQ(r.c.overrun, 1u);
  EXPECT_EQ(r.c.frames, 2u);
  EXPECT_EQ(r.c.inertial, 1u);
  EXPECT_EQ(r.c.badFrameBytes, 5001u);
}

TEST(XImu3Detection, VectorsLookLikeAStreamAndLogsDoNot) {
  EXPECT_TRUE(looksLikeStream(readBytes("ascii.txt")));
  EXPECT_TRUE(looksLikeStream(readBytes("binary.bin")));
  EXPECT_TRUE(looksLikeStream(readBytes("hostile.bin")));
  for (const std::string log :
       {"# footnav log v1\n# rate_hz: "
        "100\nt,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n",
        "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X "
        "(g),Accelerometer Y (g),Accelerometer Z (g)\n0,0,0,0,0,0,1\n0.0025,0,0,0,0,0,1\n"}) {
    EXPECT_FALSE(looksLikeStream(Bytes(log.begin(), log.end())));
  }
}

TEST(XImu3Detection, TheLinkDecoderChoosesXImu3UnderAnyChunking) {
  for (const char* file : {"ascii.txt", "binary.bin", "hostile.bin"}) {
    const Bytes bytes = readBytes(file);
    Decoder ref;
    const std::vector<ImuSample> want = decode(bytes, ref);
    for (Encoding forced : {Encoding::Auto, Encoding::XImu3}) {
      for (int chunk : {1, 7, 35, 0}) {
        SCOPED_TRACE(std::string(file) + " " + toString(forced) + " " + std::to_string(chunk));
        StreamDecoder dec(forced);
        std::vector<ImuSample> got;
        std::size_t pos = 0;
        while (pos < bytes.size()) {
          const std::size_t n =
              chunk > 0 ? std::min<std::size_t>(bytes.size() - pos, chunk) : bytes.size() - pos;
          dec.feed({bytes.data() + pos, n}, got);
          pos += n;
        }
        dec.finish(got);
        EXPECT_EQ(dec.encoding(), Encoding::XImu3);
        ASSERT_NE(dec.xImu3(), nullptr);
        ASSERT_EQ(got.size(), want.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
          ASSERT_EQ(got[i].t, want[i].t);
          ASSERT_EQ(got[i].acc, want[i].acc);
        }
        EXPECT_EQ(dec.counters().samples, want.size());
        EXPECT_EQ(dec.counters().lostSamples, ref.counters().lostSamples);
        EXPECT_EQ(dec.counters().unknownFrames, ref.counters().unknownId);
        EXPECT_EQ(metaValue(dec.deviceInfo(), "protocol"), "x-imu3");
        EXPECT_DOUBLE_EQ(dec.announcedRateHz(), 400.0);
      }
    }
  }
  EXPECT_EQ(encodingFromString("x-imu3"), Encoding::XImu3);
}

TEST(XImu3Files, RecordedStreamsReadAsWalkLogsByContent) {
  for (const char* file : {"ascii.txt", "binary.bin"}) {
    const WalkLog log = readLog(kDir + file);
    EXPECT_EQ(log.format, LogFormat::XImu3);
    EXPECT_EQ(log.samples.size(), 800u);
    EXPECT_DOUBLE_EQ(log.rateHz, 400.0);
    EXPECT_TRUE(log.hasMag);
    EXPECT_TRUE(log.stats.warnings.empty());
    EXPECT_EQ(metaValue(log.meta, "format"), "x-imu3");
  }
  const WalkLog hostile = readLog(kDir + "hostile.bin");
  EXPECT_EQ(hostile.samples.size(), 789u);
  EXPECT_EQ(hostile.stats.lostSamples, 10u);
  EXPECT_EQ(metaValue(hostile.meta, "serial_number"), "0123ABCD");
  ASSERT_GE(hostile.stats.warnings.size(), 2u);
  EXPECT_NE(hostile.stats.warnings[0].find("12 of 845 frames damaged"), std::string::npos)
      << hostile.stats.warnings[0];
  EXPECT_EQ(logFormatFromString("x-imu3"), LogFormat::XImu3);
  // Forced on a stream without inertial messages: a sentence, not a crash.
  EXPECT_THROW((void)parseLog("{\"ping\":null}\n", "x.bin", {LogFormat::XImu3, false}), InputError);
}

}  // namespace
}  // namespace footnav::io::ximu3
