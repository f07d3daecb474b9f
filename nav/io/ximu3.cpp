// x-IMU3 stream (x-imu3-protocol.md sections 2-7). The receiver follows the
// section 6 algorithm step by step; every decision depends only on the bytes
// of one frame, so any chunking of the stream gives the same result.
#include "nav/io/ximu3.hpp"

#include "nav/io/text_util.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace footnav::io::ximu3 {

namespace {

/// Arguments of a numeric type: `n1` floats, or `n2` (API main's L/E: 3); text types: text.
struct TypeInfo {
  std::uint8_t n1 = 0;
  std::uint8_t n2 = 0;
  bool text = false;
  bool known = false;
};

[[nodiscard]] TypeInfo typeInfo(char type) {
  switch (type) {
    case 'I':
      return {6, 6, false, true};
    case 'M':
    case 'B':
    case 'A':
    case 'H':
      return {3, 3, false, true};
    case 'T':
    case 'Y':  // API main: sync
    case 'O':  // API main: button
      return {1, 1, false, true};
    case 'Q':
      return {4, 4, false, true};
    case 'R':
      return {9, 9, false, true};
    case 'L':
    case 'E':
      return {7, 3, false, true};  // v1.8.1 quaternion + acceleration; main: acceleration only
    case 'U':
      return {4, 4, true, true};  // v1.8.1: 4 floats; main: text
    case 'W':
      return {2, 2, false, true};
    case 'N':
    case 'F':
    case 'S':
    case 'C':  // API main: LTC timecode
      return {0, 0, true, true};
    default:
      return {};
  }
}

constexpr std::size_t kBinaryHeader = 9;  // ID + u64 timestamp
constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
constexpr int kRunToDecide = 2;
constexpr std::uint64_t kGoodToDecide = 8;
// The rejection rule of serial-protocol.md section 1 (2000 m/s^2, 100 rad/s),
// far beyond the x-IMU3's ranges (+-24 g, +-2000 deg/s): such values are damage.
constexpr double kMaxAcc = 2000.0;
constexpr double kMaxGyr = 100.0;
constexpr double kMaxJumpUs = 5e6;        // a forward step beyond this is a discontinuity
constexpr std::size_t kStepsForRate = 8;  // timestamp steps before a rate is given
constexpr std::size_t kMaxNotes = 16;

[[nodiscard]] std::uint64_t readU64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

[[nodiscard]] float readF32(const std::uint8_t* p) {
  const std::uint32_t u = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) |
                          (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
  return std::bit_cast<float>(u);
}

/// `-?digits(.digits)?`, parsed to the nearest float32.
[[nodiscard]] bool parseNumber(std::string_view s, float& out) {
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  const std::size_t intStart = i;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  if (i == intStart) return false;
  if (i < s.size() && s[i] == '.') {
    const std::size_t fracStart = ++i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    if (i == fracStart) return false;
  }
  if (i != s.size()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::fixed);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

[[nodiscard]] bool parseTimestamp(std::string_view s, std::uint64_t& out) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

void setInfo(Metadata& info, const std::string& key, std::string value) {
  for (auto& [k, v] : info) {
    if (k == key) {
      v = std::move(value);
      return;
    }
  }
  info.emplace_back(key, std::move(value));
}

/// Median of the first `n` of `steps` (n odd or even: the upper middle).
[[nodiscard]] double median(std::array<std::uint64_t, 15> steps, std::size_t n) {
  const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(steps.begin(), mid, steps.begin() + static_cast<std::ptrdiff_t>(n));
  return static_cast<double>(*mid);
}

void pushStep(std::array<std::uint64_t, 15>& steps, std::size_t& n, std::uint64_t step) {
  if (n < steps.size()) {
    steps[n++] = step;
  } else {
    std::rotate(steps.begin(), steps.begin() + 1, steps.end());
    steps.back() = step;
  }
}

[[nodiscard]] std::string jsonText(const nlohmann::json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace

bool isKnownType(char type) { return typeInfo(type).known; }

// ----------------------------------------------------------------- stuffing

std::vector<std::uint8_t> stuff(std::span<const std::uint8_t> body) {
  std::vector<std::uint8_t> out;
  out.reserve(body.size() + 4);
  for (std::uint8_t b : body) {
    if (b == kEnd) {
      out.push_back(kEsc);
      out.push_back(kEscEnd);
    } else if (b == kEsc) {
      out.push_back(kEsc);
      out.push_back(kEscEsc);
    } else {
      out.push_back(b);
    }
  }
  return out;
}

bool unstuff(std::span<const std::uint8_t> wire, std::vector<std::uint8_t>& body) {
  body.clear();
  body.reserve(wire.size());
  for (std::size_t i = 0; i < wire.size(); ++i) {
    const std::uint8_t b = wire[i];
    if (b != kEsc) {
      body.push_back(b);
      continue;
    }
    if (i + 1 >= wire.size()) return false;  // ESC just before the LF
    const std::uint8_t n = wire[++i];
    if (n == kEscEnd) {
      body.push_back(kEnd);
    } else if (n == kEscEsc) {
      body.push_back(kEsc);
    } else {
      return false;
    }
  }
  return true;
}

// ----------------------------------------------------------------- Receiver

void Receiver::feed(std::span<const std::uint8_t> bytes, std::vector<Message>& out) {
  for (std::uint8_t b : bytes) {
    ++m_c.bytes;
    if (b == kEnd) {
      if (m_discarding) {  // the end of an overrun stretch (counted when it began)
        m_discarding = false;
        m_c.badFrameBytes += m_discarded + 1;
        m_discarded = 0;
        m_run = 0;
        continue;
      }
      frame(out);
      m_buf.clear();
      continue;
    }
    if (m_discarding) {
      ++m_discarded;
      continue;
    }
    if (m_buf.size() == kFrameBuffer) {  // section 6 step 1: overrun
      ++m_c.frames;
      ++m_c.overrun;
      m_discarding = true;
      m_discarded = m_buf.size() + 1;
      m_buf.clear();
      continue;
    }
    m_buf.push_back(b);
  }
}

void Receiver::finish() {
  m_c.unterminatedTailBytes += m_buf.size();
  m_buf.clear();
  if (m_discarding) {
    m_c.badFrameBytes += m_discarded;
    m_discarding = false;
    m_discarded = 0;
  }
}

void Receiver::bad(std::uint64_t& counter) {
  ++counter;
  m_c.badFrameBytes += m_buf.size() + 1;
  m_run = 0;
}

void Receiver::frame(std::vector<Message>& out) {
  ++m_c.frames;
  if (!m_buf.empty() && m_buf.front() < 0x80 && m_buf.back() == '\r') {  // step 2
    m_buf.pop_back();
    ++m_c.crlfFrames;
  }
  classify(out);
}

void Receiver::classify(std::vector<Message>& out) {
  if (!m_buf.empty() && m_buf.front() == '{') {  // step 3: JSON
    const auto* p = reinterpret_cast<const char*>(m_buf.data());
    const nlohmann::json j = nlohmann::json::parse(p, p + m_buf.size(), nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.size() != 1) {
      bad(m_c.badJson);
      return;
    }
    ++m_c.commands;  // neutral for detection: a response neither makes nor breaks a run
    Message m;
    m.type = '{';
    m.text.assign(p, m_buf.size());
    out.push_back(std::move(m));
    return;
  }
  if (!m_buf.empty() && m_buf.front() == '^') {  // mux wrapper: another device's message
    ++m_c.otherKnown;
    return;
  }
  if (!unstuff(m_buf, m_body)) {  // step 4
    bad(m_c.badEscape);
    return;
  }
  if (m_body.empty()) {  // step 5
    bad(m_c.unknownId);
    return;
  }
  Message m;
  const std::uint8_t id = m_body.front();
  if (id >= 'A' && id <= 'Z') {
    m.type = static_cast<char>(id);
  } else if (id >= 0xC1 && id <= 0xDA) {
    m.type = static_cast<char>(id - 0x80);
    m.binary = true;
  }
  if (m.type == 0 || !isKnownType(m.type)) {
    bad(m_c.unknownId);
    return;
  }
  if (m.binary ? !binary(m) : !ascii(m)) {  // step 6 (they count their failure)
    return;
  }
  // Step 7.
  if (m.type == 'I') {
    ++m_c.inertial;
  } else if (m.type == 'M') {
    ++m_c.magnetometer;
  } else {
    ++m_c.otherKnown;
  }
  ++(m.binary ? m_c.binaryMessages : m_c.asciiMessages);
  ++m_good;
  ++m_run;
  if (m_decidedAt == kNever && (m_run >= kRunToDecide || m_good >= kGoodToDecide)) {
    m_decidedAt = m_c.bytes;
  }
  out.push_back(std::move(m));
}

bool Receiver::binary(Message& m) {
  const TypeInfo ti = typeInfo(m.type);
  const std::size_t n = m_body.size();
  if (n < kBinaryHeader) {
    bad(m_c.badLength);
    return false;
  }
  m.tUs = readU64(m_body.data() + 1);
  const std::uint8_t* args = m_body.data() + kBinaryHeader;
  const std::size_t argBytes = n - kBinaryHeader;
  const bool numeric1 = argBytes == 4u * ti.n1 && ti.n1 > 0;
  const bool numeric2 = argBytes == 4u * ti.n2 && ti.n2 > 0;
  if (numeric1 || numeric2) {
    m.count = numeric1 ? ti.n1 : ti.n2;
    for (std::size_t k = 0; k < m.count; ++k) m.v[k] = readF32(args + 4 * k);
    return true;
  }
  if (ti.text) {
    m.text.assign(reinterpret_cast<const char*>(args), argBytes);
    return true;
  }
  bad(m_c.badLength);
  return false;
}

bool Receiver::ascii(Message& m) {
  const TypeInfo ti = typeInfo(m.type);
  const auto fail = [&] {
    bad(m_c.asciiParseError);
    return false;
  };
  for (std::uint8_t b : m_body) {
    if (b >= 0x80) return fail();
  }
  const std::string_view s(reinterpret_cast<const char*>(m_body.data()), m_body.size());
  if (s.size() < 2 || s[1] != ',') return fail();
  const std::size_t c2 = s.find(',', 2);
  const std::string_view ts = s.substr(2, c2 == std::string_view::npos ? s.npos : c2 - 2);
  if (!parseTimestamp(ts, m.tUs)) return fail();
  const std::string_view rest =
      c2 == std::string_view::npos ? std::string_view{} : s.substr(c2 + 1);
  // Numeric: exactly n1 (or n2) fields after the timestamp.
  std::array<float, 9> v{};
  std::size_t count = 0;
  bool numeric = c2 != std::string_view::npos && ti.n1 > 0;
  if (numeric) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = rest.find(',', start);
      const std::string_view field =
          rest.substr(start, comma == std::string_view::npos ? rest.npos : comma - start);
      if (count == v.size() || !parseNumber(field, v[count])) {
        numeric = false;
        break;
      }
      ++count;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    numeric = numeric && (count == ti.n1 || count == ti.n2);
  }
  if (numeric) {
    m.v = v;
    m.count = static_cast<std::uint8_t>(count);
    return true;
  }
  if (ti.text && c2 != std::string_view::npos) {
    m.text.assign(rest);
    return true;
  }
  return fail();
}

// ------------------------------------------------------------------ Decoder

Decoder::Decoder(DecoderOptions opts) : m_opts(std::move(opts)) {
  m_info = {{"protocol", "x-imu3"}};
}

std::vector<Response> Decoder::takeResponses() {
  std::vector<Response> r;
  r.swap(m_responses);
  return r;
}

void Decoder::feed(std::span<const std::uint8_t> bytes, std::vector<ImuSample>& out) {
  m_msgs.clear();
  m_rx.feed(bytes, m_msgs);
  for (const Message& m : m_msgs) handle(m, out);
  syncCounters();
}

void Decoder::finish(std::vector<ImuSample>& out) {
  m_rx.finish();
  m_magStarted = true;
  release(out);
  syncCounters();
}

void Decoder::syncCounters() {
  const Counters& r = m_rx.counters();
  Counters c = m_c;
  // Receiver's part, the Decoder's own fields kept.
  c.bytes = r.bytes;
  c.frames = r.frames;
  c.inertial = r.inertial;
  c.magnetometer = r.magnetometer;
  c.otherKnown = r.otherKnown;
  c.commands = r.commands;
  c.badJson = r.badJson;
  c.unknownId = r.unknownId;
  c.badLength = r.badLength;
  c.badEscape = r.badEscape;
  c.asciiParseError = r.asciiParseError;
  c.overrun = r.overrun;
  c.unterminatedTailBytes = r.unterminatedTailBytes;
  c.badFrameBytes = r.badFrameBytes;
  c.asciiMessages = r.asciiMessages;
  c.binaryMessages = r.binaryMessages;
  c.crlfFrames = r.crlfFrames;
  m_c = c;
  const char* form = c.binaryMessages > 0 && c.asciiMessages > 0 ? "mixed"
                     : c.binaryMessages > 0                      ? "binary"
                     : c.asciiMessages > 0                       ? "ascii"
                                                                 : "";
  if (*form != 0 && metaValue(m_info, "form") != form) setInfo(m_info, "form", form);
}

void Decoder::handle(const Message& m, std::vector<ImuSample>& out) {
  switch (m.type) {
    case 'I':
      inertial(m, out);
      return;
    case 'M':
      magnetometer(m, out);
      return;
    case '{':
      response(m);
      return;
    case 'T':
      m_temperature = m.v[0];
      return;
    case 'B':
      m_battery = std::array<float, 3>{m.v[0], m.v[1], m.v[2]};
      return;
    case 'N':
    case 'F':
      m_notes.push_back(std::string(m.type == 'F' ? "error: " : "") + detail::oneLine(m.text));
      if (m_notes.size() > kMaxNotes) m_notes.pop_front();
      return;
    default:
      return;
  }
}

void Decoder::noteStep(std::uint64_t dtUs) {
  pushStep(m_steps, m_nSteps, dtUs);
  m_periodUs = median(m_steps, m_nSteps);
  if (m_nSteps >= kStepsForRate && m_periodUs > 0) {
    double rate = 1e6 / m_periodUs;
    // Snap to 400 Hz / divisor (section 5's divisors) within 3 %.
    for (int d : {1, 2, 4, 5, 8, 10, 16, 20, 25, 40, 50, 80, 100, 200, 400}) {
      const double nominal = 400.0 / d;
      if (std::abs(rate - nominal) <= 0.03 * nominal) {
        rate = nominal;
        break;
      }
    }
    m_rateHz = rate;
  }
}

void Decoder::inertial(const Message& m, std::vector<ImuSample>& out) {
  const Vec3 gyrDps(m.v[0], m.v[1], m.v[2]);
  const Vec3 accG(m.v[3], m.v[4], m.v[5]);
  const Vec3 gyr = m_opts.bodyFromDevice * (gyrDps * kDegToRad);
  const Vec3 acc = m_opts.bodyFromDevice * (accG * kStandardGravity);
  if (!gyr.allFinite() || !acc.allFinite() || gyr.cwiseAbs().maxCoeff() > kMaxGyr ||
      acc.cwiseAbs().maxCoeff() > kMaxAcc) {
    ++m_c.rejectedSamples;
    return;
  }
  // t from the 64-bit difference to an anchor (the first sample, or the last
  // discontinuity): exact to the microsecond, no rounding piles up.
  if (!m_haveI) {
    m_anchorUs = m.tUs;
    m_anchorT = 0.0;
  } else {
    if (m.tUs == m_lastIUs) {
      ++m_c.duplicateSamples;
      return;
    }
    const std::uint64_t dt = m.tUs - m_lastIUs;
    if (m.tUs < m_lastIUs || static_cast<double>(dt) > kMaxJumpUs) {
      // A restart or a synchronisation step: carry on one period later.
      ++m_c.timeDiscontinuities;
      m_anchorT = m_lastT + (m_periodUs > 0 ? m_periodUs : 2500.0) * 1e-6;
      m_anchorUs = m.tUs;
    } else {
      if (m_nSteps >= 3 && static_cast<double>(dt) > 1.5 * m_periodUs) {
        m_c.lostSamples += detail::lostInGap(static_cast<double>(dt), m_periodUs);
      }
      noteStep(dt);
    }
  }
  const double t = m_anchorT + static_cast<double>(m.tUs - m_anchorUs) * 1e-6;
  m_haveI = true;
  m_lastIUs = m.tUs;
  m_lastT = t;

  const double peak = accG.cwiseAbs().maxCoeff();
  m_c.peakAccG = std::max(m_c.peakAccG, peak);
  if (peak >= m_opts.clipFraction * m_opts.accelRangeG) ++m_c.clippedSamples;

  ImuSample s;
  s.t = t;
  s.gyr = gyr;
  s.acc = acc;
  if (!m_magStarted) {
    m_waiting.emplace_back(m.tUs, s);
    if (m_waiting.back().second.t - m_waiting.front().second.t > m_opts.magWaitS) {
      m_magStarted = true;  // no magnetometer: the samples go without
      release(out);
    }
    return;
  }
  if (m_haveM) {
    const double age = std::abs(static_cast<double>(static_cast<std::int64_t>(m.tUs - m_lastMUs)));
    if (age <= m_opts.magHoldS * 1e6) s.mag = m_mag;
  }
  ++m_c.samples;
  out.push_back(s);
}

void Decoder::magnetometer(const Message& m, std::vector<ImuSample>& out) {
  const Vec3 au(m.v[0], m.v[1], m.v[2]);
  if (!au.allFinite()) return;
  if (m_haveM && m.tUs > m_lastMUs) {
    const std::uint64_t dt = m.tUs - m_lastMUs;
    if (static_cast<double>(dt) <= kMaxJumpUs) {
      if (m_nMagSteps >= 3) {
        const double p = median(m_magSteps, m_nMagSteps);
        if (static_cast<double>(dt) > 1.5 * p) {
          m_c.lostMagnetometer += detail::lostInGap(static_cast<double>(dt), p);
        }
      }
      pushStep(m_magSteps, m_nMagSteps, dt);
    }
  }
  m_haveM = true;
  m_lastMUs = m.tUs;
  m_mag = m_opts.bodyFromDevice * (au * m_opts.uTPerAu);
  if (!m_magStarted) {
    m_magStarted = true;
    for (auto& w : m_waiting) w.second.mag = m_mag;
    release(out);
  }
}

void Decoder::release(std::vector<ImuSample>& out) {
  for (const auto& w : m_waiting) {
    ++m_c.samples;
    out.push_back(w.second);
  }
  m_waiting.clear();
}

void Decoder::response(const Message& m) {
  const nlohmann::json j = nlohmann::json::parse(m.text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.size() != 1) return;
  const auto it = j.begin();
  Response r;
  r.key = normaliseKey(it.key());
  const nlohmann::json& v = it.value();
  r.value = v.dump();
  if (v.is_object() && v.contains("error")) r.error = jsonText(v["error"]);
  if (r.error.empty()) {
    const auto put = [&](const char* key, const nlohmann::json& value) {
      setInfo(m_info, key, detail::oneLine(jsonText(value)));
    };
    if (r.key == "ping" && v.is_object()) {
      if (v.contains("name")) put("device_name", v["name"]);
      if (v.contains("sn")) put("serial_number", v["sn"]);
      if (v.contains("interface")) put("interface", v["interface"]);
    } else if (r.key == "devicename") {
      put("device_name", v);
    } else if (r.key == "serialnumber") {
      put("serial_number", v);
    } else if (r.key == "firmwareversion") {
      put("firmware_version", v);
    } else if (r.key == "hardwareversion") {
      put("hardware_version", v);
    } else if (r.key == "bootloaderversion") {
      put("bootloader_version", v);
    } else if (r.key == "inertialmessageratedivisor") {
      put("inertial_message_rate_divisor", v);
    } else if (r.key == "magnetometermessageratedivisor") {
      put("magnetometer_message_rate_divisor", v);
    } else if (r.key == "binarymodeenabled") {
      put("binary_mode_enabled", v);
    }
  }
  m_responses.push_back(std::move(r));
}

// ------------------------------------------------------------- detection

bool looksLikeStream(std::span<const std::uint8_t> bytes) {
  Receiver rx;
  std::vector<Message> msgs;
  rx.feed(bytes.first(std::min<std::size_t>(bytes.size(), 16384)), msgs);
  const Counters& c = rx.counters();
  const std::uint64_t good = c.inertial + c.magnetometer + c.otherKnown;
  const std::uint64_t damaged = c.damagedFrames();
  return (good >= 2 && good > damaged) || (good == 1 && damaged == 0);
}

WalkLog readStream(std::span<const std::uint8_t> bytes, const std::string& name,
                   const DecoderOptions& opts) {
  Decoder dec(opts);
  WalkLog log;
  log.format = LogFormat::XImu3;
  dec.feed(bytes, log.samples);
  dec.finish(log.samples);
  const Counters& c = dec.counters();
  if (log.samples.empty()) {
    throw InputError(name, 0,
                     "an x-IMU3 stream without inertial samples (" + std::to_string(c.frames) +
                         " frames, " + std::to_string(c.damagedFrames()) + " damaged)");
  }
  log.meta = dec.deviceInfo();
  log.meta.emplace_back("format", toString(LogFormat::XImu3));
  log.meta.emplace_back("source", name);
  log.hasMag = std::any_of(log.samples.begin(), log.samples.end(),
                           [](const ImuSample& s) { return s.hasMag(); });
  log.rateHz = dec.rateHz();
  if (!(log.rateHz > 0) && log.samples.size() > 1) {
    log.rateHz = double(log.samples.size() - 1) / (log.samples.back().t - log.samples.front().t);
  }
  LogStats& st = log.stats;
  st.rows = c.inertial;
  st.duplicateRows = c.duplicateSamples;
  st.skippedRows = c.duplicateSamples + c.rejectedSamples;
  st.lostSamples = c.lostSamples;
  st.clippedSamples = c.clippedSamples;
  const auto say = [&](std::string text) {
    if (st.warnings.size() < 20) st.warnings.push_back(name + ": " + std::move(text));
  };
  if (c.damagedFrames() > 0) {
    say("x-IMU3 stream: " + std::to_string(c.damagedFrames()) + " of " + std::to_string(c.frames) +
        " frames damaged and skipped (unknown_id " + std::to_string(c.unknownId) + ", bad_length " +
        std::to_string(c.badLength) + ", bad_escape " + std::to_string(c.badEscape) +
        ", ascii_parse_error " + std::to_string(c.asciiParseError) + ", bad_json " +
        std::to_string(c.badJson) + ", overrun " + std::to_string(c.overrun) + ")");
  }
  if (c.unterminatedTailBytes > 0) {
    say("ends inside a message (" + std::to_string(c.unterminatedTailBytes) +
        " bytes after the last LF, left out)");
  }
  if (c.lostSamples > 0) {
    st.gaps = 1;  // at least one; the decoder counts samples, not gaps
    say("about " + std::to_string(c.lostSamples) +
        " inertial samples missing in gaps of the device's timestamps");
  }
  if (c.rejectedSamples > 0) {
    say(std::to_string(c.rejectedSamples) + " inertial messages with impossible values skipped");
  }
  if (c.timeDiscontinuities > 0) {
    say(std::to_string(c.timeDiscontinuities) +
        " steps back or far forward in the device's clock (continued one sample later)");
  }
  if (c.clippedSamples > 0) {
    char peak[32];
    std::snprintf(peak, sizeof peak, "%.2f", c.peakAccG);
    say(std::to_string(c.clippedSamples) +
        " inertial samples with the accelerometer at its range (peak " + peak +
        " g): clipped impacts make the track drift");
  }
  return log;
}

// --------------------------------------------------------------- encoders

std::string normaliseKey(std::string_view key) {
  std::string k;
  for (char c : key) {
    if (c >= 'A' && c <= 'Z') {
      k.push_back(static_cast<char>(c - 'A' + 'a'));
    } else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) {
      k.push_back(c);
    }
  }
  return k;
}

std::string encodeAscii(char type, std::uint64_t tUs, std::span<const float> args) {
  std::string s;
  s.push_back(type);
  s.push_back(',');
  detail::appendUint(s, tUs);
  for (float a : args) {
    s.push_back(',');
    detail::appendFixed(s, static_cast<double>(a), 4);
  }
  s.push_back('\n');
  return s;
}

namespace {
std::vector<std::uint8_t> binaryBody(char type, std::uint64_t tUs) {
  std::vector<std::uint8_t> body;
  body.push_back(static_cast<std::uint8_t>(0x80 + static_cast<unsigned char>(type)));
  for (int i = 0; i < 8; ++i) body.push_back(static_cast<std::uint8_t>(tUs >> (8 * i)));
  return body;
}
std::vector<std::uint8_t> terminate(const std::vector<std::uint8_t>& body) {
  std::vector<std::uint8_t> wire = stuff(body);
  wire.push_back(kEnd);
  return wire;
}
}  // namespace

std::vector<std::uint8_t> encodeBinary(char type, std::uint64_t tUs, std::span<const float> args) {
  std::vector<std::uint8_t> body = binaryBody(type, tUs);
  for (float a : args) {
    const auto u = std::bit_cast<std::uint32_t>(a);
    for (int i = 0; i < 4; ++i) body.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
  }
  return terminate(body);
}

std::vector<std::uint8_t> encodeText(char type, std::uint64_t tUs, std::string_view text,
                                     bool binary) {
  if (binary) {
    std::vector<std::uint8_t> body = binaryBody(type, tUs);
    body.insert(body.end(), text.begin(), text.end());
    return terminate(body);
  }
  std::string s;
  s.push_back(type);
  s.push_back(',');
  detail::appendUint(s, tUs);
  s.push_back(',');
  for (char c : text) s.push_back(c >= 0x20 && c <= 0x7E ? c : '?');
  s.push_back('\n');
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

}  // namespace footnav::io::ximu3
