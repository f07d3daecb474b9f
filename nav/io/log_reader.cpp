// Walk-log reader: footnav CSV v1 (log-format.md section 1) and the foreign
// layouts cli.md names (x-io NGIMU CSV, UCR imuMeas*.csv), converted to SI
// units and the footnav body frame on the way in.
#include "nav/io/file_util.hpp"
#include "nav/io/foreign_log_reader.hpp"
#include "nav/io/log_io.hpp"
#include "nav/io/stream_file.hpp"
#include "nav/io/text_util.hpp"
#include "nav/io/ximu3.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace footnav::io {

namespace {

using detail::parseDouble;
using detail::trim;

constexpr std::size_t kMaxWarnings = 20;
constexpr double kUcrRateHz = 60.0;  // UCR time_index counts 60 Hz samples (cli.md)

enum Field : int { kT, kAx, kAy, kAz, kGx, kGy, kGz, kMx, kMy, kMz, kSeq, kZeroVel, kFieldCount };
constexpr int kRequiredFields = kGz + 1;  // t, acc, gyr

/// Where each field sits in a row, and the factor that converts it to SI.
struct ColumnMap {
  std::array<int, kFieldCount> index{};
  std::array<double, kFieldCount> scale{};
  std::array<std::string, kFieldCount> name{};
  std::size_t columns = 0;

  ColumnMap() {
    index.fill(-1);
    scale.fill(1.0);
  }
  [[nodiscard]] bool has(int f) const { return index[static_cast<std::size_t>(f)] >= 0; }
};

struct NameSpec {
  const char* name;
  Field field;
  double scale;
};

constexpr std::array<NameSpec, 11> kFootnavNames = {{{"t", kT, 1.0},
                                                     {"ax", kAx, 1.0},
                                                     {"ay", kAy, 1.0},
                                                     {"az", kAz, 1.0},
                                                     {"gx", kGx, 1.0},
                                                     {"gy", kGy, 1.0},
                                                     {"gz", kGz, 1.0},
                                                     {"mx", kMx, 1.0},
                                                     {"my", kMy, 1.0},
                                                     {"mz", kMz, 1.0},
                                                     {"seq", kSeq, 1.0}}};

// x-io NGIMU: deg/s and g, body axes already z up (kept as they are).
constexpr std::array<NameSpec, 10> kXioNames = {{{"Time (s)", kT, 1.0},
                                                 {"Gyroscope X (deg/s)", kGx, kDegToRad},
                                                 {"Gyroscope Y (deg/s)", kGy, kDegToRad},
                                                 {"Gyroscope Z (deg/s)", kGz, kDegToRad},
                                                 {"Accelerometer X (g)", kAx, kStandardGravity},
                                                 {"Accelerometer Y (g)", kAy, kStandardGravity},
                                                 {"Accelerometer Z (g)", kAz, kStandardGravity},
                                                 {"Magnetometer X (uT)", kMx, 1.0},
                                                 {"Magnetometer Y (uT)", kMy, 1.0},
                                                 {"Magnetometer Z (uT)", kMz, 1.0}}};

// UCR: SI units, z up; time_index at 60 Hz.
constexpr std::array<NameSpec, 8> kUcrNames = {{{"time_index", kT, 1.0 / kUcrRateHz},
                                                {"acc_x", kAx, 1.0},
                                                {"acc_y", kAy, 1.0},
                                                {"acc_z", kAz, 1.0},
                                                {"gyro_x", kGx, 1.0},
                                                {"gyro_y", kGy, 1.0},
                                                {"gyro_z", kGz, 1.0},
                                                {"is_zero_vel", kZeroVel, 1.0}}};

template <std::size_t N>
[[nodiscard]] bool headerHas(const std::vector<std::string_view>& cells,
                             const std::array<NameSpec, N>& names, int field) {
  for (const auto& spec : names) {
    if (spec.field != field) continue;
    for (auto c : cells) {
      if (trim(c) == spec.name) return true;
    }
  }
  return false;
}

[[nodiscard]] LogFormat detectFormat(const std::vector<std::string_view>& cells,
                                     bool sawFootnavMagic) {
  if (sawFootnavMagic) return LogFormat::FootnavV1;
  if (headerHas(cells, kXioNames, kT)) return LogFormat::XioNgimu;
  if (headerHas(cells, kUcrNames, kT)) return LogFormat::Ucr;
  if (headerHas(cells, kFootnavNames, kT) && headerHas(cells, kFootnavNames, kAx)) {
    return LogFormat::FootnavV1;
  }
  return LogFormat::Auto;
}

template <std::size_t N>
void mapColumns(const std::vector<std::string_view>& cells, const std::array<NameSpec, N>& names,
                const std::string& file, std::size_t line, ColumnMap& map) {
  map.columns = cells.size();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto cell = trim(cells[i]);
    for (const auto& spec : names) {
      if (cell != spec.name) continue;
      const auto f = static_cast<std::size_t>(spec.field);
      if (map.index[f] >= 0) {
        throw InputError(file, line, "column '" + std::string(cell) + "' appears twice");
      }
      map.index[f] = static_cast<int>(i);
      map.scale[f] = spec.scale;
      map.name[f] = spec.name;
    }
  }
  for (int f = 0; f < kRequiredFields; ++f) {
    if (!map.has(f)) {
      const auto& spec = *std::find_if(names.begin(), names.end(),
                                       [f](const NameSpec& s) { return s.field == f; });
      throw InputError(file, line,
                       std::string("header lacks the required column '") + spec.name + "'");
    }
  }
  const int mags = int(map.has(kMx)) + int(map.has(kMy)) + int(map.has(kMz));
  if (mags != 0 && mags != 3) {
    throw InputError(file, line, "magnetometer columns must come as a set of three");
  }
}

void addWarning(LogStats& stats, std::string msg) {
  if (stats.warnings.size() < kMaxWarnings) stats.warnings.push_back(std::move(msg));
}

[[nodiscard]] std::string where(const std::string& file, std::size_t line) {
  return file + ":" + std::to_string(line) + ": ";
}

/// What RowParser::parse returns for a row of nan inertial cells.
const std::string kMissingSample = "missing sample";

/// Parses one data row into `s`; returns an empty string or the reason it is bad.
class RowParser {
 public:
  RowParser(const ColumnMap& map) : m_map(map) {}

  [[nodiscard]] std::string parse(const std::vector<std::string_view>& cells, ImuSample& s,
                                  double& zeroVel) const {
    if (cells.size() < m_map.columns) {
      return "too few cells (" + std::to_string(cells.size()) + " of " +
             std::to_string(m_map.columns) + ")";
    }
    if (cells.size() > m_map.columns) {
      return "too many cells (" + std::to_string(cells.size()) + " of " +
             std::to_string(m_map.columns) + ")";
    }
    std::array<double, kRequiredFields> v{};
    // A row whose six inertial cells are all nan is a missing sample (a
    // dropout the logger wrote as a row): a gap, not a bad row.
    bool allNan = true;
    for (int f = kAx; f <= kGz && allNan; ++f) {
      double x = 0.0;
      allNan = parseDouble(cells[idx(f)], x) && std::isnan(x);
    }
    if (allNan) return kMissingSample;
    for (int f = 0; f < kRequiredFields; ++f) {
      std::string err = required(cells, f, v[static_cast<std::size_t>(f)]);
      if (!err.empty()) return err;
    }
    s.t = v[kT];
    s.acc = Vec3(v[kAx], v[kAy], v[kAz]);
    s.gyr = Vec3(v[kGx], v[kGy], v[kGz]);
    if (m_map.has(kMx)) {
      std::string err = magnetometer(cells, s.mag);
      if (!err.empty()) return err;
    } else {
      s.mag = Vec3::Constant(kNaN);
    }
    s.hasSeq = false;
    s.seq = 0;
    if (m_map.has(kSeq)) {
      const auto cell = trim(cells[idx(kSeq)]);
      if (!cell.empty()) {
        if (!detail::parseUint(cell, s.seq)) {
          return "column 'seq': '" + std::string(cell) + "' is not a sample counter";
        }
        s.hasSeq = true;
      }
    }
    zeroVel = kNaN;
    if (m_map.has(kZeroVel)) {
      double z = 0.0;
      if (parseDouble(cells[idx(kZeroVel)], z)) zeroVel = z;
    }
    return {};
  }

 private:
  [[nodiscard]] std::size_t idx(int f) const {
    return static_cast<std::size_t>(m_map.index[static_cast<std::size_t>(f)]);
  }

  [[nodiscard]] std::string required(const std::vector<std::string_view>& cells, int f,
                                     double& out) const {
    const auto cell = cells[idx(f)];
    const auto& name = m_map.name[static_cast<std::size_t>(f)];
    if (!parseDouble(cell, out)) {
      if (trim(cell).empty()) return "column '" + name + "' is empty";
      return "column '" + name + "': '" + std::string(trim(cell)) + "' is not a number";
    }
    if (!std::isfinite(out)) {
      return "column '" + name + "': '" + std::string(trim(cell)) + "' is not a finite number";
    }
    out *= m_map.scale[static_cast<std::size_t>(f)];
    return {};
  }

  // Empty or nan cells mean "no reading" (log-format.md section 1).
  [[nodiscard]] std::string magnetometer(const std::vector<std::string_view>& cells,
                                         Vec3& mag) const {
    bool missing = false;
    for (int k = 0; k < 3; ++k) {
      const int f = kMx + k;
      const auto cell = trim(cells[idx(f)]);
      double v = kNaN;  // an empty cell stays nan
      if (!cell.empty() && !parseDouble(cell, v)) {
        return "column '" + m_map.name[static_cast<std::size_t>(f)] + "': '" + std::string(cell) +
               "' is not a number";
      }
      if (std::isinf(v)) {
        return "column '" + m_map.name[static_cast<std::size_t>(f)] + "': '" + std::string(cell) +
               "' is not a finite number";
      }
      if (std::isnan(v)) missing = true;
      mag[k] = v * m_map.scale[static_cast<std::size_t>(f)];
    }
    if (missing) mag = Vec3::Constant(kNaN);
    return {};
  }

  const ColumnMap& m_map;
};

[[nodiscard]] bool sameVec(const Vec3& a, const Vec3& b) {
  for (int i = 0; i < 3; ++i) {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  }
  return true;
}

[[nodiscard]] bool sameSample(const ImuSample& a, const ImuSample& b) {
  return a.t == b.t && a.acc == b.acc && a.gyr == b.gyr && sameVec(a.mag, b.mag) &&
         a.hasSeq == b.hasSeq && a.seq == b.seq;
}

[[nodiscard]] double medianInterval(std::span<const ImuSample> samples) {
  if (samples.size() < 2) return 0.0;
  std::vector<double> dts;
  dts.reserve(samples.size() - 1);
  for (std::size_t i = 1; i < samples.size(); ++i) dts.push_back(samples[i].t - samples[i - 1].t);
  const auto mid = dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2);
  std::nth_element(dts.begin(), mid, dts.end());
  return *mid;
}

/// Gaps larger than 1.5 sample periods are losses (log-format.md section 1):
/// counted from `seq` where both rows carry it, else estimated from the rate.
/// A recorded outage (`# gap:` line between rows, docs/link.md "Outages").
struct GapRecord {
  std::size_t before = 0;  ///< index of the sample the line precedes
  std::size_t lost = 0;    ///< its lost_samples
};

/// `# gap: from_s=..., to_s=..., lost_samples=N, ...` -> N; nullopt when
/// the comment is not a gap record.
[[nodiscard]] std::optional<std::size_t> gapRecordLost(std::string_view commentBody) {
  const auto text = trim(commentBody.substr(1));
  if (text.rfind("gap:", 0) != 0) return std::nullopt;
  std::size_t lost = 0;
  const auto key = text.find("lost_samples=");
  if (key != std::string_view::npos) {
    const auto digits = text.substr(key + 13);
    std::from_chars(digits.data(), digits.data() + digits.size(), lost);
  }
  return lost;
}

/// A forward jump of t across which the module's sequence counter runs on
/// (b.seq = a.seq + 1) and no outage was recorded: no sample is missing, so
/// no time passed in the module between the two; a host clock that was set,
/// a stamp that stalled. Read as one period (LogStats::clockJumps): the
/// navigation would otherwise take it for a gap and bridge it with the
/// walking speed. A recorded outage (`# gap:`) is left alone: a module that
/// pauses while unplugged keeps its seq, but the foot walked on.
void foldClockJumps(WalkLog& log, const std::vector<std::size_t>& lines, const std::string& name,
                    const std::vector<GapRecord>& recorded) {
  if (log.rateHz <= 0.0 || log.samples.size() < 2) return;
  const double period = 1.0 / log.rateHz;
  const double jump = std::max(0.1, 10.0 * period);
  auto rec = recorded.begin();
  double shift = 0.0;
  double prevRaw = log.samples.front().t;
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    ImuSample& b = log.samples[i];
    const ImuSample& a = log.samples[i - 1];
    const double raw = b.t;
    const double dt = raw - prevRaw;
    prevRaw = raw;
    while (rec != recorded.end() && rec->before < i) ++rec;
    const bool recordedHere = rec != recorded.end() && rec->before == i;
    if (a.hasSeq && b.hasSeq && b.seq == a.seq + 1 && dt > jump && !recordedHere) {
      shift += dt - period;
      if (log.stats.clockJumps++ < 5) {
        addWarning(log.stats, where(name, lines[i]) + "t jumps by " + std::to_string(dt) +
                                  " s while seq runs on (no sample lost): read as one period");
      }
    }
    b.t = raw - shift;
  }
}

void countGaps(WalkLog& log, const std::vector<std::size_t>& lines, const std::string& name,
               const std::vector<GapRecord>& recorded = {}) {
  if (log.rateHz <= 0.0) return;
  const double period = 1.0 / log.rateHz;
  auto rec = recorded.begin();
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    const auto& a = log.samples[i - 1];
    const auto& b = log.samples[i];
    std::size_t lost = 0;
    if (a.hasSeq && b.hasSeq && b.seq > a.seq) {
      lost = static_cast<std::size_t>(b.seq - a.seq - 1);
    } else {
      const double dt = b.t - a.t;
      if (dt > 1.5 * period) {
        lost = static_cast<std::size_t>(detail::lostInGap(dt, period));
      }
    }
    // A recorded outage: the module's seq may have paused with it, the record has the count.
    while (rec != recorded.end() && rec->before < i) ++rec;
    if (rec != recorded.end() && rec->before == i) lost = std::max(lost, rec->lost);
    if (lost == 0) continue;
    ++log.stats.gaps;
    log.stats.lostSamples += lost;
    if (log.stats.gaps <= 5) {
      addWarning(log.stats, where(name, lines[i]) + "gap of " + std::to_string(b.t - a.t) +
                                " s before this row (about " + std::to_string(lost) +
                                " samples lost)");
    }
  }
}

[[nodiscard]] std::string metaKey(std::string_view commentBody, std::string& value) {
  const auto colon = commentBody.find(':');
  if (colon == std::string_view::npos) {
    value.clear();
    return std::string(trim(commentBody));
  }
  value = std::string(trim(commentBody.substr(colon + 1)));
  return std::string(trim(commentBody.substr(0, colon)));
}

struct Header {
  LogFormat format = LogFormat::Auto;
  std::size_t line = 0;
  std::vector<std::string_view> cells;
};

/// Reads `#` lines up to the header row; returns the header (format decided).
[[nodiscard]] Header readHeader(detail::LineReader& lines, const std::string& name,
                                const ReadOptions& opts, Metadata& meta) {
  bool first = true;
  bool magic = false;
  std::string_view line;
  while (lines.next(line)) {
    const auto body = trim(line);
    if (body.empty()) continue;
    if (body.front() == '#') {
      const auto text = trim(body.substr(1));
      if (first && text.rfind("footnav log", 0) == 0) {
        if (text != "footnav log v1") {
          throw InputError(name, lines.lineNumber(),
                           "unsupported log version '" + std::string(text) + "' (this reads v1)");
        }
        magic = true;
      } else {
        std::string value;
        std::string key = metaKey(text, value);
        if (!key.empty()) meta.emplace_back(std::move(key), std::move(value));
      }
      first = false;
      continue;
    }
    Header h;
    h.line = lines.lineNumber();
    detail::splitCells(line, h.cells);
    h.format = opts.format == LogFormat::Auto ? detectFormat(h.cells, magic) : opts.format;
    if (h.format == LogFormat::Auto) {
      throw InputError(name, h.line,
                       "unrecognised header '" + std::string(body.substr(0, 80)) +
                           "' (expected footnav CSV v1, x-io NGIMU, UCR, gaitmap, OpenShoe or "
                           "six-number rows, or a foot module's byte stream: FNB1, text "
                           "protocol, OpenShoe, x-IMU3, FNRAW1)");
    }
    return h;
  }
  throw InputError(name, lines.lineNumber(), "no header row (empty log)");
}

void mapHeader(const Header& h, const std::string& name, ColumnMap& map) {
  switch (h.format) {
    case LogFormat::XioNgimu:
      mapColumns(h.cells, kXioNames, name, h.line, map);
      break;
    case LogFormat::Ucr:
      mapColumns(h.cells, kUcrNames, name, h.line, map);
      break;
    default:
      mapColumns(h.cells, kFootnavNames, name, h.line, map);
      break;
  }
}

void summarise(WalkLog& log, const std::string& name, std::size_t firstDup,
               std::size_t firstNonInc) {
  if (log.stats.duplicateRows > 0) {
    addWarning(log.stats, where(name, firstDup) + std::to_string(log.stats.duplicateRows) +
                              " exact duplicate rows skipped (first here)");
  }
  if (log.stats.nonIncreasingRows > 0) {
    addWarning(log.stats, where(name, firstNonInc) + std::to_string(log.stats.nonIncreasingRows) +
                              " rows whose t did not increase skipped (first here)");
  }
}

void finishMeta(WalkLog& log, const std::string& name, std::size_t zeroVelRows,
                std::size_t zeroVelOn) {
  if (log.format != LogFormat::FootnavV1) {
    log.meta.emplace_back("format", toString(log.format));
    log.meta.emplace_back("source", name);
  }
  if (log.format == LogFormat::Ucr && zeroVelRows > 0) {
    std::string v;
    detail::appendGeneral(v, static_cast<double>(zeroVelOn) / static_cast<double>(zeroVelRows), 6);
    log.meta.emplace_back("ucr_zero_vel_fraction", v);
  }
}

void decideRate(WalkLog& log, const std::string& name) {
  const std::string announced = metaValue(log.meta, "rate_hz");
  if (!announced.empty()) {
    double r = 0.0;
    if (parseDouble(announced, r) && std::isfinite(r) && r > 0.0) {
      log.rateHz = r;
      return;
    }
    addWarning(log.stats, name + ": metadata rate_hz '" + announced +
                              "' is not a positive number; using the median sample interval");
  }
  const double dt = medianInterval(log.samples);
  log.rateHz = dt > 0.0 ? 1.0 / dt : 0.0;
}

}  // namespace

double medianRateHz(std::span<const ImuSample> samples) {
  const double dt = medianInterval(samples);
  return dt > 0.0 ? 1.0 / dt : 0.0;
}

namespace {

/// The one sentence for a file that is none of what footnav reads.
WalkLog parseLogText(std::string_view text, const std::string& name, const ReadOptions& opts);

/// True unless the file names a log layout: `# footnav log v1` first, or an
/// x-io or UCR header row (those are read, and fail, as logs).
bool mayBeTextStream(std::string_view text) {
  detail::LineReader lines(text);
  std::string_view line;
  bool first = true;
  while (lines.next(line)) {
    const auto body = trim(line);
    if (body.empty()) continue;
    if (body.front() == '#') {
      if (first && trim(body.substr(1)).rfind("footnav log", 0) == 0) return false;
      first = false;
      continue;
    }
    std::vector<std::string_view> cells;
    detail::splitCells(line, cells);
    const LogFormat f = detectFormat(cells, false);
    return f == LogFormat::Auto || f == LogFormat::FootnavV1;
  }
  return false;
}

[[noreturn]] void notAWalk(std::string_view text, const std::string& name, const InputError& why) {
  const auto printable =
      std::all_of(text.begin(), text.begin() + std::min<std::size_t>(text.size(), 256), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 || c == '\n' || c == '\r' || c == '\t';
      });
  if (printable) throw why;  // a text file: the reader's own line and reason say it best
  throw InputError(name, 0,
                   "binary data that is no walk footnav reads (tried the FNB1, OpenShoe and "
                   "x-IMU3 byte streams and the FNRAW1 capture; the text layouts are footnav CSV "
                   "v1, x-io NGIMU, UCR, gaitmap, OpenShoe, raw6 and the text protocol)");
}

}  // namespace

WalkLog parseLog(std::string_view text, const std::string& name, const ReadOptions& opts) {
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()),
                                            text.size());
  if (opts.format == LogFormat::XImu3 ||
      (opts.format == LogFormat::Auto && ximu3::looksLikeStream(bytes))) {
    return ximu3::readStream(bytes, name);  // by content, whatever the file is called
  }
  // Byte streams as a serial terminal captures them (issue 13), by content.
  if (opts.format == LogFormat::Fnb1) return decodeStreamFile(bytes, name, StreamKind::Fnb1);
  if (opts.format == LogFormat::Text) return decodeStreamFile(bytes, name, StreamKind::Text);
  if (opts.format == LogFormat::OpenShoeStream)
    return decodeStreamFile(bytes, name, StreamKind::OpenShoe);
  if (opts.format == LogFormat::Auto) {
    if (const StreamKind k = sniffBinaryStream(bytes); k != StreamKind::None)
      return decodeStreamFile(bytes, name, k);
  }
  if (opts.format == LogFormat::Auto && detail::sniffForeignLayout(text) == LogFormat::Auto &&
      mayBeTextStream(text)) {
    // No `# footnav log v1`: a text-protocol capture when the log reader
    // refuses it and the text receiver takes it (its broken lines counted).
    // Decided the same with or without skipBadRows (the window skips, `process`
    // does not): a file is a capture by what it holds, not by how it is read.
    ReadOptions strict = opts;
    strict.skipBadRows = false;
    try {
      return parseLogText(text, name, strict);
    } catch (const InputError& e) {
      if (looksLikeTextStream(bytes)) {
        WalkLog log = decodeStreamFile(bytes, name, StreamKind::Text);
        log.stats.warnings.insert(
            log.stats.warnings.begin(),
            name + ": read as a text-protocol capture (serial-protocol.md 2): " + e.message());
        return log;
      }
      if (!opts.skipBadRows) notAWalk(text, name, e);
    }
  }
  return parseLogText(text, name, opts);
}

namespace {

WalkLog parseLogText(std::string_view text, const std::string& name, const ReadOptions& opts) {
  WalkLog log;
  const LogFormat foreign =
      opts.format == LogFormat::Auto ? detail::sniffForeignLayout(text) : opts.format;
  if (detail::isForeignLayout(foreign)) {
    std::vector<std::size_t> sampleLines;
    detail::parseForeignLog(text, name, opts, foreign, log, sampleLines);
    log.hasMag = std::any_of(log.samples.begin(), log.samples.end(),
                             [](const ImuSample& x) { return x.hasMag(); });
    finishMeta(log, name, 0, 0);
    decideRate(log, name);
    countGaps(log, sampleLines, name);
    return log;
  }
  detail::LineReader lines(text);
  const Header header = readHeader(lines, name, opts, log.meta);
  log.format = header.format;
  ColumnMap map;
  mapHeader(header, name, map);
  const RowParser parser(map);

  // One sample a line, but never more than the shortest possible rows could hold
  // (a file of blank lines must not reserve gigabytes).
  constexpr std::size_t kShortestRow = 14;  // "0,0,0,0,0,0,0\n"
  const auto expected =
      std::min(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1,
               text.size() / kShortestRow + 1);
  detail::reserveHuge(log.samples, expected);
  std::vector<std::size_t> sampleLines;
  detail::reserveHuge(sampleLines, expected);
  std::vector<std::string_view> cells;
  cells.reserve(map.columns + 2);
  std::size_t firstDup = 0, firstNonInc = 0, firstMissing = 0, zeroVelRows = 0, zeroVelOn = 0;
  ImuSample s;
  std::string_view line;
  std::vector<GapRecord> recordedGaps;
  while (lines.next(line)) {
    const auto body = trim(line);
    if (body.empty()) continue;
    if (body.front() == '#') {
      if (const auto lost = gapRecordLost(body)) {
        recordedGaps.push_back({log.samples.size(), *lost});
        ++log.stats.recordedGaps;
      }
      continue;
    }
    ++log.stats.rows;
    detail::splitCells(line, cells);
    double zeroVel = kNaN;
    std::string err = parser.parse(cells, s, zeroVel);
    if (err == kMissingSample) {
      if (log.stats.missingRows++ == 0) firstMissing = lines.lineNumber();
      ++log.stats.skippedRows;
      continue;
    }
    if (!err.empty()) {
      if (!opts.skipBadRows) throw InputError(name, lines.lineNumber(), err);
      ++log.stats.badRows;
      ++log.stats.skippedRows;
      addWarning(log.stats, where(name, lines.lineNumber()) + err + " (row skipped)");
      continue;
    }
    if (!log.samples.empty()) {
      const ImuSample& prev = log.samples.back();
      if (sameSample(prev, s)) {
        if (log.stats.duplicateRows++ == 0) firstDup = lines.lineNumber();
        ++log.stats.skippedRows;
        continue;
      }
      if (!(s.t > prev.t)) {
        if (log.stats.nonIncreasingRows++ == 0) firstNonInc = lines.lineNumber();
        ++log.stats.skippedRows;
        continue;
      }
    }
    if (!std::isnan(zeroVel)) {
      ++zeroVelRows;
      if (zeroVel != 0.0) ++zeroVelOn;
    }
    log.samples.push_back(s);
    sampleLines.push_back(lines.lineNumber());
  }
  if (log.samples.capacity() > 2 * log.samples.size() + 1024) log.samples.shrink_to_fit();
  summarise(log, name, firstDup, firstNonInc);
  if (log.stats.missingRows > 0) {
    addWarning(log.stats, where(name, firstMissing) + std::to_string(log.stats.missingRows) +
                              " rows with nan inertial cells skipped as missing samples (first "
                              "here); the navigation treats them as a gap");
  }
  log.hasMag = std::any_of(log.samples.begin(), log.samples.end(),
                           [](const ImuSample& x) { return x.hasMag(); });
  finishMeta(log, name, zeroVelRows, zeroVelOn);
  decideRate(log, name);
  foldClockJumps(log, sampleLines, name, recordedGaps);
  countGaps(log, sampleLines, name, recordedGaps);
  return log;
}

}  // namespace

void foldClockJumps(WalkLog& log) {
  std::vector<std::size_t> rows(log.samples.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i + 1;
  foldClockJumps(log, rows, "log", {});
}

}  // namespace footnav::io
