// FNB1 frames, text lines and the automatic choice between them
// (serial-protocol.md sections 1-3). Every decision depends only on the byte
// positions in the stream, never on how the bytes were chunked, so feeding a
// stream one byte at a time or all at once gives the same samples and counters.
#include "nav/io/stream_decoder.hpp"
#include "nav/io/text_util.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace footnav::io {

namespace {

constexpr std::uint8_t kSync0 = 0xA5;
constexpr std::uint8_t kSync1 = 0x5A;
constexpr std::size_t kFrameOverhead = 6;  // sync(2) type len ... crc(2)
constexpr std::uint8_t kTypeSample = 0x01;
constexpr std::uint8_t kTypeSampleNoMag = 0x02;
constexpr std::uint8_t kTypeInfo = 0x10;
constexpr std::uint8_t kTypeStatus = 0x11;
constexpr std::uint8_t kTypeStart = 0x20;
constexpr std::uint8_t kTypeStop = 0x21;
constexpr std::uint8_t kTypeInfoRequest = 0x22;
constexpr std::size_t kSamplePayload = 44;
constexpr std::size_t kSampleNoMagPayload = 32;
constexpr double kMaxAcc = 2000.0;  // m/s^2, serial-protocol.md section 1 (rejection)
constexpr double kMaxGyr = 100.0;   // rad/s
constexpr std::size_t kMaxTextLine = 1024;
constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
constexpr int kGoodUnitsToDecide = 8;

[[nodiscard]] std::uint32_t readU32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}
[[nodiscard]] std::uint16_t readU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
[[nodiscard]] double readF32(const std::uint8_t* p) {
  return static_cast<double>(std::bit_cast<float>(readU32(p)));
}
void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void putU16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void putF32(std::vector<std::uint8_t>& out, double v) {
  putU32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
}

/// The rejection rule of serial-protocol.md section 1.
[[nodiscard]] bool plausible(const ImuSample& s, bool magRequired) {
  if (!s.acc.allFinite() || !s.gyr.allFinite()) return false;
  if (magRequired && !s.mag.allFinite()) return false;
  if (s.acc.cwiseAbs().maxCoeff() > kMaxAcc) return false;
  return s.gyr.cwiseAbs().maxCoeff() <= kMaxGyr;
}

void setInfo(Metadata& info, std::string key, std::string value) {
  for (auto& [k, v] : info) {
    if (k == key) {
      v = std::move(value);
      return;
    }
  }
  info.emplace_back(std::move(key), std::move(value));
}

[[nodiscard]] double rateFrom(const Metadata& info) {
  double r = 0.0;
  const std::string v = metaValue(info, "rate_hz");
  if (!v.empty() && detail::parseDouble(v, r) && std::isfinite(r) && r > 0.0) return r;
  return 0.0;
}

/// What both sub-decoders share: counters, device info, delivered samples and
/// the stream position at which the auto-selection criterion was met.
struct SubDecoder {
  DecoderCounters counters;
  Metadata info;
  std::optional<ModuleStatus> status;
  std::vector<ImuSample> pending;
  std::uint64_t decidedAt = kNever;  ///< end offset of the 2nd consecutive good unit
  int consecutive = 0;
  int goodUnits = 0;

  /// Two consecutive good units decide (serial-protocol.md section 3); so
  /// does the kGoodUnitsToDecide-th good unit, so that a stream too damaged
  /// ever to show two in a row is not held back until the end.
  void noteGood(std::uint64_t start, std::uint64_t end, std::uint64_t& lastEnd) {
    consecutive = (lastEnd == start) ? consecutive + 1 : 1;
    lastEnd = end;
    ++goodUnits;
    if ((consecutive >= 2 || goodUnits >= kGoodUnitsToDecide) && decidedAt == kNever) {
      decidedAt = end;
    }
  }
  void skip(std::uint64_t n) {
    counters.bytesSkipped += n;
    counters.bytesOutsideGoodFrames += n;
  }
};

// ------------------------------------------------------------------ binary

/// Unwraps the 32-bit seq and t_us of FNB1 sample frames (serial-protocol.md 1).
class BinaryClock {
 public:
  enum class Verdict { Keep, Duplicate, NotIncreasing };

  Verdict advance(std::uint32_t seq, std::uint32_t tUs, DecoderCounters& c) {
    if (!m_have) {
      m_have = true;
      m_seq64 = seq;
      m_t64 = tUs;
      m_lastSeq = seq;
      m_lastT = tUs;
      return Verdict::Keep;
    }
    const std::uint32_t dSeq = seq - m_lastSeq;
    const std::uint32_t dT = tUs - m_lastT;
    if (dSeq == 0) {
      ++c.duplicateSamples;
      return Verdict::Duplicate;
    }
    if (dSeq >= 0x80000000u) {  // the module restarted: continue one period later
      ++c.seqResets;
      m_seq64 += 1;
      m_t64 += m_period == kNever ? 1 : m_period;
    } else {
      c.lostSamples += dSeq - 1;
      m_seq64 += dSeq;
      if (dT == 0 || dT >= 0x80000000u) {
        m_lastSeq = seq;
        ++c.nonIncreasingTime;
        return Verdict::NotIncreasing;
      }
      m_t64 += dT;
      m_period = std::min(m_period, std::max<std::uint64_t>(1, dT / dSeq));
    }
    m_lastSeq = seq;
    m_lastT = tUs;
    return Verdict::Keep;
  }
  [[nodiscard]] std::uint64_t seq64() const { return m_seq64; }
  [[nodiscard]] std::uint64_t t64() const { return m_t64; }

 private:
  bool m_have = false;
  std::uint32_t m_lastSeq = 0;
  std::uint32_t m_lastT = 0;
  std::uint64_t m_seq64 = 0;
  std::uint64_t m_t64 = 0;
  std::uint64_t m_period = kNever;  ///< smallest clock step per sample seen, us
};

class BinaryDecoder : public SubDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes) {
    m_buf.insert(m_buf.end(), bytes.begin(), bytes.end());
    process();
    compact();
  }
  void finish() {
    skip(m_buf.size() - m_pos);
    m_offset += m_buf.size() - m_pos;
    m_buf.clear();
    m_pos = 0;
  }
  /// Every byte before this offset has been decided.
  [[nodiscard]] std::uint64_t frontier() const { return m_offset; }

 private:
  void consume(std::size_t n) {
    m_pos += n;
    m_offset += n;
  }
  void compact() {
    if (m_pos == 0) return;
    m_buf.erase(m_buf.begin(), m_buf.begin() + static_cast<std::ptrdiff_t>(m_pos));
    m_pos = 0;
  }
  /// Skips to the next 0xA5 0x5A; false when none is complete in the buffer.
  bool huntSync() {
    const std::size_t size = m_buf.size();
    std::size_t i = m_pos;
    while (i + 1 < size && !(m_buf[i] == kSync0 && m_buf[i + 1] == kSync1)) ++i;
    if (i + 1 >= size && !(i < size && m_buf[i] == kSync0)) i = size;  // keep a lone last 0xA5
    skip(i - m_pos);
    consume(i - m_pos);
    return m_pos + 1 < size;
  }
  void process() {
    while (huntSync()) {
      const std::size_t avail = m_buf.size() - m_pos;
      if (avail < 4) return;
      const std::size_t len = m_buf[m_pos + 3];
      if (avail < kFrameOverhead + len) return;
      const std::uint8_t* f = m_buf.data() + m_pos;
      const std::uint16_t crc = crc16CcittFalse({f + 2, len + 2});
      if (crc != readU16(f + 4 + len)) {
        ++counters.crcErrors;  // skip one byte past the sync and hunt again
        skip(1);
        consume(1);
        continue;
      }
      ++counters.framesOk;
      noteGood(m_offset, m_offset + kFrameOverhead + len, m_lastGoodEnd);
      handle(f[2], f + 4, len);
      consume(kFrameOverhead + len);
    }
  }
  void handle(std::uint8_t type, const std::uint8_t* p, std::size_t len) {
    switch (type) {
      case kTypeSample:
      case kTypeSampleNoMag: {
        const bool mag = type == kTypeSample;
        if (len != (mag ? kSamplePayload : kSampleNoMagPayload)) {
          ++counters.badLengthFrames;
          return;
        }
        sample(p, mag);
        return;
      }
      case kTypeInfo:
        deviceInfo(p, len);
        return;
      case kTypeStatus:
        if (len != 4) {
          ++counters.badLengthFrames;
          return;
        }
        moduleStatus(p);
        return;
      default:
        ++counters.unknownFrames;
        return;
    }
  }
  void sample(const std::uint8_t* p, bool mag) {
    const std::uint32_t seq = readU32(p);
    const std::uint32_t tUs = readU32(p + 4);
    if (m_clock.advance(seq, tUs, counters) != BinaryClock::Verdict::Keep) return;
    ImuSample s;
    s.acc = Vec3(readF32(p + 8), readF32(p + 12), readF32(p + 16));
    s.gyr = Vec3(readF32(p + 20), readF32(p + 24), readF32(p + 28));
    if (mag) s.mag = Vec3(readF32(p + 32), readF32(p + 36), readF32(p + 40));
    if (!plausible(s, mag)) {
      ++counters.rejectedSamples;
      return;
    }
    if (!m_haveOrigin) {
      m_haveOrigin = true;
      m_origin = m_clock.t64();
    }
    s.t = static_cast<double>(m_clock.t64() - m_origin) * 1e-6;
    if (!(s.t > m_lastT)) {  // only past 2^53 us, where doubles run out
      ++counters.nonIncreasingTime;
      return;
    }
    m_lastT = s.t;
    s.seq = m_clock.seq64();
    s.hasSeq = true;
    ++counters.samples;
    pending.push_back(s);
  }
  void deviceInfo(const std::uint8_t* p, std::size_t len) {
    const std::string_view text(reinterpret_cast<const char*>(p), len);
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find(';', start);
      if (end == std::string_view::npos) end = text.size();
      const auto pair = detail::trim(text.substr(start, end - start));
      if (!pair.empty()) {
        const auto eq = pair.find('=');
        const auto key = detail::trim(pair.substr(0, eq));
        const auto value =
            eq == std::string_view::npos ? std::string_view{} : detail::trim(pair.substr(eq + 1));
        setInfo(info, std::string(key), std::string(value));
      }
      start = end + 1;
    }
  }
  void moduleStatus(const std::uint8_t* p) {
    ModuleStatus st{readU16(p), readU16(p + 2)};
    ++counters.statusFrames;
    if (st.flags & 0x1) ++counters.moduleFaults;
    if (st.flags & 0x2) ++counters.moduleOverruns;
    status = st;
  }

  std::vector<std::uint8_t> m_buf;
  std::size_t m_pos = 0;
  std::uint64_t m_offset = 0;  ///< stream offset of m_buf[m_pos]
  std::uint64_t m_lastGoodEnd = kNever;
  BinaryClock m_clock;
  bool m_haveOrigin = false;
  std::uint64_t m_origin = 0;
  double m_lastT = -1.0;
};

// -------------------------------------------------------------------- text

enum TextField : int { kT, kAx, kAy, kAz, kGx, kGy, kGz, kMx, kMy, kMz, kTextFields };
constexpr std::array<const char*, kTextFields> kTextNames = {"t",  "ax", "ay", "az", "gx",
                                                             "gy", "gz", "mx", "my", "mz"};

class TextDecoder : public SubDecoder {
 public:
  TextDecoder() { defaultColumns(); }

  void feed(std::span<const std::uint8_t> bytes) {
    for (std::uint8_t b : bytes) {
      ++m_offset;
      if (b == '\n') {
        endLine(true);
        continue;
      }
      if (m_discarding) {
        skip(1);
        continue;
      }
      m_line.push_back(static_cast<char>(b));
      if (m_line.size() > kMaxTextLine) {  // no sane sample line is this long
        badLine(m_line.size());
        m_line.clear();
        m_discarding = true;
      }
    }
  }
  void finish() {
    if (!m_line.empty() || m_discarding) endLine(false);
  }
  /// Every line that could still select text ends after this offset.
  [[nodiscard]] std::uint64_t frontier() const {
    return m_discarding ? m_offset : m_offset - m_line.size();
  }
  [[nodiscard]] double rateHz() const { return m_rateHz; }

 private:
  void defaultColumns() {
    m_columns = {kT, kAx, kAy, kAz, kGx, kGy, kGz, kMx, kMy, kMz};
    m_headerColumns = 0;
  }
  void endLine(bool terminated) {
    const std::uint64_t lineBytes = m_line.size() + (terminated ? 1 : 0);
    const std::uint64_t start = m_offset - lineBytes;
    if (m_discarding) {
      m_discarding = false;
      if (terminated) skip(1);
      m_line.clear();
      return;
    }
    std::string_view line(m_line);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    handleLine(detail::trim(line), start, m_offset, lineBytes);
    m_line.clear();
  }
  void badLine(std::uint64_t lineBytes) {
    ++counters.badTextLines;
    skip(lineBytes);
    consecutive = 0;
    m_lastGoodEnd = kNever;
  }
  void handleLine(std::string_view line, std::uint64_t start, std::uint64_t end,
                  std::uint64_t lineBytes) {
    // Empty, metadata and header lines neither count nor break a run of good lines.
    const bool neutralRun = m_lastGoodEnd == start;
    if (line.empty() || line.front() == '#') {
      if (!line.empty()) metadata(line.substr(1));
      if (neutralRun) m_lastGoodEnd = end;
      return;
    }
    detail::splitCells(line, m_cells);
    double probe = 0.0;
    if (!detail::parseDouble(m_cells[0], probe) && header()) {
      if (neutralRun) m_lastGoodEnd = end;
      return;
    }
    ImuSample s;
    if (!parseSample(s)) {
      badLine(lineBytes);
      return;
    }
    ++counters.textLines;
    noteGood(start, end, m_lastGoodEnd);
    keep(s);
  }
  void metadata(std::string_view body) {
    const auto colon = body.find(':');
    const auto key = detail::trim(body.substr(0, colon));
    if (key.empty()) return;
    const auto value =
        colon == std::string_view::npos ? std::string_view{} : detail::trim(body.substr(colon + 1));
    setInfo(info, std::string(key), std::string(value));
    if (key == "rate_hz") m_rateHz = rateFrom(info);
  }
  /// A line of column names (optional, serial-protocol.md section 2).
  bool header() {
    std::vector<int> cols;
    for (auto c : m_cells) {
      const auto name = detail::trim(c);
      const auto it = std::find(kTextNames.begin(), kTextNames.end(), name);
      if (it == kTextNames.end()) return false;
      cols.push_back(static_cast<int>(it - kTextNames.begin()));
    }
    for (int f = kT; f <= kGz; ++f) {
      if (std::find(cols.begin(), cols.end(), f) == cols.end()) return false;
    }
    m_columns = cols;
    m_headerColumns = cols.size();
    return true;
  }
  bool parseSample(ImuSample& s) {
    const std::size_t n = m_cells.size();
    if (m_headerColumns ? n != m_headerColumns : (n != 7 && n != 10)) return false;
    std::array<double, kTextFields> v{};
    v.fill(kNaN);
    for (std::size_t i = 0; i < n; ++i) {
      const int f = m_columns[i];
      const auto cell = detail::trim(m_cells[i]);
      if (f >= kMx && cell.empty()) continue;  // empty magnetometer cell: no reading
      if (!detail::parseDouble(cell, v[static_cast<std::size_t>(f)])) return false;
    }
    s.t = v[kT];
    s.acc = Vec3(v[kAx], v[kAy], v[kAz]);
    s.gyr = Vec3(v[kGx], v[kGy], v[kGz]);
    s.mag = Vec3(v[kMx], v[kMy], v[kMz]);
    if (!s.mag.allFinite() && !s.mag.array().isInf().any()) s.mag = Vec3::Constant(kNaN);
    return true;
  }
  void keep(ImuSample& s) {
    if (!std::isfinite(s.t) || !plausible(s, false) || s.mag.array().isInf().any()) {
      ++counters.rejectedSamples;
      return;
    }
    const double origin = m_haveLast ? m_origin : s.t;
    const double rel = s.t - origin;  // may round onto the previous value far from the origin
    if (!std::isfinite(rel) || (m_haveLast && !(rel > m_lastRel))) {
      ++counters.nonIncreasingTime;
      return;
    }
    if (m_haveLast) countGap(rel - m_lastRel);
    m_origin = origin;
    m_haveLast = true;
    m_lastRel = rel;
    s.t = rel;
    ++counters.samples;
    pending.push_back(s);
  }
  /// Gaps in t (serial-protocol.md: "gaps in t (text)"): the announced rate,
  /// else the smallest interval seen so far, sets the period.
  void countGap(double dt) {
    m_minDt = std::min(m_minDt, dt);
    const double period = m_rateHz > 0.0 ? 1.0 / m_rateHz : m_minDt;
    if (dt > 1.5 * period) {
      counters.lostSamples += detail::lostInGap(dt, period);
    }
  }

  std::string m_line;
  bool m_discarding = false;
  std::uint64_t m_offset = 0;
  std::uint64_t m_lastGoodEnd = kNever;
  std::vector<std::string_view> m_cells;
  std::vector<int> m_columns;
  std::size_t m_headerColumns = 0;
  double m_rateHz = 0.0;
  bool m_haveLast = false;
  double m_lastRel = 0.0;
  double m_origin = 0.0;
  double m_minDt = std::numeric_limits<double>::infinity();
};

/// The x-IMU3 receiver beside the FNB1 ones while hunting: the same decision
/// rule (two consecutive good units, by stream position).
struct XImu3Sub {
  explicit XImu3Sub(const ximu3::DecoderOptions& o) : opts(o), dec(o) {}
  void reset() {
    dec = ximu3::Decoder(opts);
    pending.clear();
  }
  [[nodiscard]] std::uint64_t decidedAt() const { return dec.receiver().decidedAt(); }
  [[nodiscard]] std::uint64_t frontier() const { return dec.receiver().frontier(); }
  [[nodiscard]] DecoderCounters shared() const {
    const ximu3::Counters& x = dec.counters();
    DecoderCounters c;
    c.bytes = x.bytes;
    c.framesOk = x.inertial + x.magnetometer + x.otherKnown + x.commands;
    c.crcErrors = x.badEscape + x.overrun;
    c.bytesSkipped = x.badFrameBytes;
    c.bytesOutsideGoodFrames = x.badFrameBytes + x.unterminatedTailBytes;
    c.unknownFrames = x.unknownId;
    c.samples = x.samples;
    c.rejectedSamples = x.rejectedSamples;
    c.lostSamples = x.lostSamples;
    c.textLines = x.asciiMessages;
    c.badTextLines = x.asciiParseError + x.badJson;
    c.badLengthFrames = x.badLength;
    c.duplicateSamples = x.duplicateSamples;
    c.seqResets = x.timeDiscontinuities;
    c.clippedSamples = x.clippedSamples;
    return c;
  }
  ximu3::DecoderOptions opts;
  ximu3::Decoder dec;
  std::vector<ImuSample> pending;
};

void mergeHunting(DecoderCounters& out, const DecoderCounters& bin, const DecoderCounters& txt) {
  const std::uint64_t bytes = out.bytes;
  out = bin;
  out.bytes = bytes;
  out.textLines = txt.textLines;
  out.badTextLines = txt.badTextLines;
}

}  // namespace

// ----------------------------------------------------------- StreamDecoder

struct StreamDecoder::Impl {
  Encoding forced = Encoding::Auto;
  Encoding mode = Encoding::Auto;
  BinaryDecoder bin;
  TextDecoder txt;
  XImu3Sub xi;
  DecoderCounters counters;
  Metadata emptyInfo;

  explicit Impl(const ximu3::DecoderOptions& o) : xi(o) {}

  [[nodiscard]] SubDecoder* active() {
    if (mode == Encoding::Binary) return &bin;
    if (mode == Encoding::Text) return &txt;
    return nullptr;
  }

  void deliver(std::vector<ImuSample>& out) {
    if (mode == Encoding::XImu3) {
      out.insert(out.end(), xi.pending.begin(), xi.pending.end());
      xi.pending.clear();
      counters = xi.shared();
      return;
    }
    SubDecoder* d = active();
    if (d == nullptr) {
      mergeHunting(counters, bin.counters, txt.counters);
      return;
    }
    out.insert(out.end(), d->pending.begin(), d->pending.end());
    d->pending.clear();
    const std::uint64_t bytes = counters.bytes;
    counters = d->counters;
    counters.bytes = bytes;
  }

  /// serial-protocol.md section 3: whichever encoding first shows two
  /// consecutive good units (by stream position) wins; the x-IMU3 stream
  /// (x-imu3-protocol.md) is a third candidate under the same rule.
  void decide(bool final) {
    struct Candidate {
      Encoding e;
      std::uint64_t decidedAt;
      std::uint64_t frontier;
    };
    const std::array<Candidate, 3> c = {{{Encoding::Binary, bin.decidedAt, bin.frontier()},
                                         {Encoding::Text, txt.decidedAt, txt.frontier()},
                                         {Encoding::XImu3, xi.decidedAt(), xi.frontier()}}};
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i].decidedAt == kNever) continue;
      bool first = true;  // no other can still have decided before it
      for (std::size_t k = 0; k < c.size() && first; ++k) {
        if (k == i) continue;
        first = c[k].decidedAt != kNever ? (c[i].decidedAt < c[k].decidedAt ||
                                            (c[i].decidedAt == c[k].decidedAt && i < k))
                                         : c[i].decidedAt <= c[k].frontier;
      }
      if (first) {
        choose(c[i].e);
        return;
      }
    }
    if (final) {
      if (bin.counters.framesOk > 0) {
        choose(Encoding::Binary);
      } else if (txt.counters.textLines > 0) {
        choose(Encoding::Text);
      } else if (xi.dec.counters().inertial > 0) {
        choose(Encoding::XImu3);
      }
    }
  }
  void choose(Encoding e) {
    mode = e;
    // The losers' partial state is dropped; their view of the bytes is not needed.
    if (e != Encoding::Text) txt = TextDecoder();
    if (e != Encoding::Binary) bin = BinaryDecoder();
    if (e != Encoding::XImu3) xi.reset();
  }

  void feed(std::span<const std::uint8_t> bytes, std::vector<ImuSample>& out) {
    counters.bytes += bytes.size();
    if (mode == Encoding::Auto || mode == Encoding::Binary) bin.feed(bytes);
    if (mode == Encoding::Auto || mode == Encoding::Text) txt.feed(bytes);
    if (mode == Encoding::Auto || mode == Encoding::XImu3) xi.dec.feed(bytes, xi.pending);
    if (mode == Encoding::Auto) decide(false);
    deliver(out);
  }
  void finish(std::vector<ImuSample>& out) {
    if (mode == Encoding::Auto || mode == Encoding::Binary) bin.finish();
    if (mode == Encoding::Auto || mode == Encoding::Text) txt.finish();
    if (mode == Encoding::Auto || mode == Encoding::XImu3) xi.dec.finish(xi.pending);
    if (mode == Encoding::Auto) decide(true);
    deliver(out);
  }
};

StreamDecoder::StreamDecoder(Encoding forced, const ximu3::DecoderOptions& xImu3)
    : m_impl(std::make_shared<Impl>(xImu3)) {
  m_impl->forced = forced;
  m_impl->mode = forced;
}

void StreamDecoder::feed(std::span<const std::uint8_t> bytes, std::vector<ImuSample>& out) {
  m_impl->feed(bytes, out);
}

void StreamDecoder::finish(std::vector<ImuSample>& out) { m_impl->finish(out); }

Encoding StreamDecoder::encoding() const { return m_impl->mode; }

const DecoderCounters& StreamDecoder::counters() const { return m_impl->counters; }

const ximu3::Decoder* StreamDecoder::xImu3() const {
  return m_impl->mode == Encoding::XImu3 ? &m_impl->xi.dec : nullptr;
}

ximu3::Decoder* StreamDecoder::xImu3() {
  return m_impl->mode == Encoding::XImu3 ? &m_impl->xi.dec : nullptr;
}

const Metadata& StreamDecoder::deviceInfo() const {
  if (m_impl->mode == Encoding::XImu3) return m_impl->xi.dec.deviceInfo();
  if (m_impl->mode == Encoding::Text) return m_impl->txt.info;
  return m_impl->bin.info;
}

std::optional<ModuleStatus> StreamDecoder::status() const { return m_impl->bin.status; }

double StreamDecoder::announcedRateHz() const {
  if (m_impl->mode == Encoding::XImu3) return m_impl->xi.dec.rateHz();
  if (m_impl->mode == Encoding::Text) return m_impl->txt.rateHz();
  return rateFrom(m_impl->bin.info);
}

// ---------------------------------------------------------------- helpers

std::string toString(Encoding e) {
  switch (e) {
    case Encoding::Auto:
      return "auto";
    case Encoding::Binary:
      return "binary";
    case Encoding::Text:
      return "text";
    case Encoding::XImu3:
      return "x-imu3";
  }
  return "auto";
}

Encoding encodingFromString(const std::string& s) {
  if (s == "auto") return Encoding::Auto;
  if (s == "binary") return Encoding::Binary;
  if (s == "text") return Encoding::Text;
  if (s == "x-imu3" || s == "ximu3") return Encoding::XImu3;
  throw std::invalid_argument("unknown encoding '" + s +
                              "' (expected auto, binary, text or x-imu3)");
}

std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes) {
  static const auto kTable = [] {
    std::array<std::uint16_t, 256> t{};
    for (std::size_t i = 0; i < 256; ++i) {
      auto c = static_cast<std::uint16_t>(i << 8);
      for (int k = 0; k < 8; ++k) {
        c = static_cast<std::uint16_t>((c & 0x8000) ? (c << 1) ^ 0x1021 : c << 1);
      }
      t[i] = c;
    }
    return t;
  }();
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[((crc >> 8) ^ b) & 0xFF]);
  }
  return crc;
}

std::vector<std::uint8_t> encodeFrame(std::uint8_t type, std::span<const std::uint8_t> payload) {
  if (payload.size() > 255) {
    throw std::invalid_argument("FNB1 payload of " + std::to_string(payload.size()) +
                                " bytes exceeds 255");
  }
  std::vector<std::uint8_t> f;
  f.reserve(kFrameOverhead + payload.size());
  f.push_back(kSync0);
  f.push_back(kSync1);
  f.push_back(type);
  f.push_back(static_cast<std::uint8_t>(payload.size()));
  f.insert(f.end(), payload.begin(), payload.end());
  putU16(f, crc16CcittFalse({f.data() + 2, payload.size() + 2}));
  return f;
}

std::vector<std::uint8_t> encodeSampleFrame(std::uint32_t seq, std::uint32_t tUs,
                                            const ImuSample& s) {
  std::vector<std::uint8_t> p;
  p.reserve(kSamplePayload);
  putU32(p, seq);
  putU32(p, tUs);
  for (int i = 0; i < 3; ++i) putF32(p, s.acc[i]);
  for (int i = 0; i < 3; ++i) putF32(p, s.gyr[i]);
  if (s.hasMag()) {
    for (int i = 0; i < 3; ++i) putF32(p, s.mag[i]);
  }
  return encodeFrame(s.hasMag() ? kTypeSample : kTypeSampleNoMag, p);
}

std::vector<std::uint8_t> encodeInfoFrame(const Metadata& info) {
  std::string text;
  for (const auto& [k, v] : info) {
    if (!text.empty()) text += ';';
    text += k + "=" + v;
  }
  const auto* p = reinterpret_cast<const std::uint8_t*>(text.data());
  return encodeFrame(kTypeInfo, {p, text.size()});
}

std::vector<std::uint8_t> encodeStatusFrame(const ModuleStatus& st) {
  std::vector<std::uint8_t> p;
  putU16(p, st.flags);
  putU16(p, st.supplyMv);
  return encodeFrame(kTypeStatus, p);
}

std::vector<std::uint8_t> encodeStartCommand(std::uint16_t rateHz) {
  std::vector<std::uint8_t> p;
  putU16(p, rateHz);
  return encodeFrame(kTypeStart, p);
}

std::vector<std::uint8_t> encodeStopCommand() { return encodeFrame(kTypeStop, {}); }

std::vector<std::uint8_t> encodeInfoRequest() { return encodeFrame(kTypeInfoRequest, {}); }

std::string encodeTextLine(const ImuSample& s) {
  std::string line;
  detail::appendGeneral(line, s.t);
  for (int i = 0; i < 3; ++i) {
    line += ',';
    detail::appendGeneral(line, s.acc[i]);
  }
  for (int i = 0; i < 3; ++i) {
    line += ',';
    detail::appendGeneral(line, s.gyr[i]);
  }
  if (s.hasMag()) {
    for (int i = 0; i < 3; ++i) {
      line += ',';
      detail::appendGeneral(line, s.mag[i]);
    }
  }
  line += '\n';
  return line;
}

}  // namespace footnav::io
