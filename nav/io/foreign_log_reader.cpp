// Readers for the foreign walk layouts that have no one-row CSV header
// (log-format.md, docs/decisions.md "Foreign layouts"):
//   gaitmap   two header rows (`sensor`/`axis`), both feet side by side,
//             m/s^2 and deg/s, gaitmap's foot frame (x toes, y left, z up),
//             first column a sample index at 204.8 Hz or a time in s;
//   openshoe  OpenShoe's MicroStrain `data_inert.txt`: a preamble, then
//             whitespace-separated rows `0xcb ax ay az (g) gx gy gz (rad/s)
//             counter checksum nr filtered_ts unfiltered_ts pred_ts freq
//             mx my mz (Gauss)`, host time stamps in s;
//   raw6      no header and no time: `ax,ay,az,gx,gy,gz` (m/s^2, rad/s) at a
//             rate the caller gives (OpenShoe's ADIS logs are of this form).
// All three read a z-up body frame with +g on z at rest, footnav's own.
#include "nav/io/foreign_log_reader.hpp"

#include "nav/io/text_util.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace footnav::io::detail {
namespace {

/// gaitmap's documented rate for its example recordings (index columns).
constexpr double kGaitmapRateHz = 204.8;
constexpr double kGaussToMicroTesla = 100.0;
constexpr std::size_t kOpenShoeFields = 17;

[[nodiscard]] std::string where(const std::string& file, std::size_t line) {
  return file + ":" + std::to_string(line) + ": ";
}

/// The first `n` non-blank lines of a text (for sniffing).
[[nodiscard]] std::vector<std::string_view> firstLines(std::string_view text, std::size_t n) {
  std::vector<std::string_view> out;
  LineReader lines(text);
  std::string_view line;
  while (out.size() < n && lines.next(line)) {
    if (!trim(line).empty()) out.push_back(trim(line));
  }
  return out;
}

[[nodiscard]] bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// Splits at runs of blanks (the OpenShoe rows; a stray CR is a blank too).
void splitBlanks(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
}

[[nodiscard]] bool allNumbers(const std::vector<std::string_view>& cells) {
  double v = 0.0;
  return std::all_of(cells.begin(), cells.end(),
                     [&v](std::string_view c) { return parseDouble(c, v); });
}

void warn(LogStats& stats, std::string msg) {
  constexpr std::size_t kMaxWarnings = 20;
  if (stats.warnings.size() < kMaxWarnings) stats.warnings.push_back(std::move(msg));
}

/// A bad row: fatal unless the caller asked to skip (and count) bad rows.
void badRow(WalkLog& log, const ReadOptions& opts, const std::string& name, std::size_t line,
            const std::string& why) {
  if (!opts.skipBadRows) throw InputError(name, line, why);
  ++log.stats.badRows;
  ++log.stats.skippedRows;
  warn(log.stats, where(name, line) + why + " (row skipped)");
}

/// Appends `s` unless its time does not increase (counted like the CSV reader).
void keep(WalkLog& log, std::vector<std::size_t>& lines, std::size_t line, const ImuSample& s) {
  if (!log.samples.empty() && !(s.t > log.samples.back().t)) {
    ++log.stats.nonIncreasingRows;
    ++log.stats.skippedRows;
    return;
  }
  log.samples.push_back(s);
  lines.push_back(line);
}

// ------------------------------------------------------------------ gaitmap

void parseGaitmap(std::string_view text, const std::string& name, const ReadOptions& opts,
                  WalkLog& log, std::vector<std::size_t>& sampleLines) {
  LineReader lines(text);
  std::string_view line;
  std::vector<std::string_view> sensors;
  std::vector<std::string_view> axes;
  std::vector<std::string_view> cells;
  while (lines.next(line) && trim(line).empty()) {
  }
  splitCells(line, cells);
  sensors = cells;
  const std::size_t headerLine = lines.lineNumber();
  if (!lines.next(line)) throw InputError(name, headerLine, "gaitmap header lacks its axis row");
  splitCells(line, axes);
  if (axes.size() != sensors.size()) {
    throw InputError(name, lines.lineNumber(),
                     "gaitmap header rows differ in length (" + std::to_string(sensors.size()) +
                         " and " + std::to_string(axes.size()) + " cells)");
  }
  const std::string sensor = opts.foot == Foot::Left ? "left_sensor" : "right_sensor";
  static constexpr std::array<const char*, 6> kAxes = {"acc_x", "acc_y", "acc_z",
                                                       "gyr_x", "gyr_y", "gyr_z"};
  std::array<std::size_t, 6> col{};
  for (std::size_t a = 0; a < kAxes.size(); ++a) {
    bool found = false;
    for (std::size_t i = 1; i < sensors.size() && !found; ++i) {
      if (trim(sensors[i]) == sensor && trim(axes[i]) == kAxes[a]) {
        col[a] = i;
        found = true;
      }
    }
    if (!found) {
      throw InputError(
          name, headerLine,
          "gaitmap header lacks " + sensor + " " + kAxes[a] + " (--foot picks the " + "sensor)");
    }
  }
  // `sensor` in the first cell: a sample index (gaitmap's 204.8 Hz); an empty
  // first cell: a time column in s (the stair recordings).
  const bool indexColumn = trim(sensors[0]) == "sensor";
  const double tScale = indexColumn ? 1.0 / kGaitmapRateHz : 1.0;
  ImuSample s;
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    ++log.stats.rows;
    splitCells(line, cells);
    if (cells.size() != sensors.size()) {
      badRow(log, opts, name, lines.lineNumber(),
             "row has " + std::to_string(cells.size()) + " cells, header has " +
                 std::to_string(sensors.size()));
      continue;
    }
    std::array<double, 7> v{};
    bool ok = parseDouble(cells[0], v[0]) && std::isfinite(v[0]);
    for (std::size_t a = 0; a < 6 && ok; ++a)
      ok = parseDouble(cells[col[a]], v[a + 1]) && std::isfinite(v[a + 1]);
    if (!ok) {
      badRow(log, opts, name, lines.lineNumber(), "a cell is not a finite number");
      continue;
    }
    s.t = v[0] * tScale;
    s.acc = Vec3(v[1], v[2], v[3]);
    s.gyr = Vec3(v[4], v[5], v[6]) * kDegToRad;
    keep(log, sampleLines, lines.lineNumber(), s);
  }
  log.meta.emplace_back("foot", opts.foot == Foot::Left ? "left" : "right");
  if (indexColumn) {
    log.meta.emplace_back("rate_hz", "204.8");
  }
}

// ------------------------------------------------------------------ OpenShoe

void parseOpenShoe(std::string_view text, const std::string& name, const ReadOptions& opts,
                   WalkLog& log, std::vector<std::size_t>& sampleLines) {
  LineReader lines(text);
  std::string_view line;
  std::vector<std::string_view> f;
  double t0 = kNaN;
  ImuSample s;
  std::size_t truncatedAt = 0;
  while (lines.next(line)) {
    const auto body = trim(line);
    if (body.rfind("0x", 0) != 0) continue;  // preamble, header, blank lines
    ++log.stats.rows;
    splitBlanks(body, f);
    if (f.size() != kOpenShoeFields) {
      // A recording cut off mid-row leaves its last row short: kept apart so
      // it can be skipped (and counted) whatever skipBadRows says.
      if (truncatedAt == 0 && f.size() < kOpenShoeFields) {
        truncatedAt = lines.lineNumber();
        continue;
      }
      badRow(log, opts, name, lines.lineNumber(),
             "row has " + std::to_string(f.size()) + " fields, OpenShoe rows have 17");
      continue;
    }
    if (truncatedAt != 0) {  // the short row was not the last: a bad row after all
      const std::size_t at = truncatedAt;
      truncatedAt = 0;
      badRow(log, opts, name, at, "row has too few fields, OpenShoe rows have 17");
    }
    std::array<double, 10> v{};  // acc 1-3, gyr 4-6, filtered ts 10, mag 14-16
    static constexpr std::array<std::size_t, 10> kIdx = {1, 2, 3, 4, 5, 6, 10, 14, 15, 16};
    bool ok = true;
    for (std::size_t i = 0; i < kIdx.size() && ok; ++i) {
      ok = parseDouble(f[kIdx[i]], v[i]);
      if (ok && i < 7) ok = std::isfinite(v[i]);
    }
    if (!ok) {
      badRow(log, opts, name, lines.lineNumber(), "a field is not a number");
      continue;
    }
    if (std::isnan(t0)) t0 = v[6];
    s.t = v[6] - t0;
    s.acc = Vec3(v[0], v[1], v[2]) * kStandardGravity;
    s.gyr = Vec3(v[3], v[4], v[5]);
    s.mag = Vec3(v[7], v[8], v[9]) * kGaussToMicroTesla;
    if (!s.mag.allFinite()) s.mag = Vec3::Constant(kNaN);  // "+nan": no reading
    keep(log, sampleLines, lines.lineNumber(), s);
  }
  if (truncatedAt != 0) {
    ++log.stats.badRows;
    ++log.stats.skippedRows;
    warn(log.stats,
         where(name, truncatedAt) + "last row is cut short (the recording ended mid-row); skipped");
  }
}

// ------------------------------------------------------------------ raw6

void parseRaw6(std::string_view text, const std::string& name, const ReadOptions& opts,
               WalkLog& log, std::vector<std::size_t>& sampleLines) {
  if (!(opts.rateHz > 0.0)) {
    throw InputError(name, 1,
                     "six numbers a row and no header: acc (m/s^2) and gyro (rad/s) without time "
                     "stamps; give the sample rate (footnav-cli --rate HZ)");
  }
  LineReader lines(text);
  std::string_view line;
  std::vector<std::string_view> cells;
  ImuSample s;
  std::size_t k = 0;
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    ++log.stats.rows;
    splitCells(line, cells);
    std::array<double, 6> v{};
    bool ok = cells.size() == 6;
    for (std::size_t i = 0; i < 6 && ok; ++i)
      ok = parseDouble(cells[i], v[i]) && std::isfinite(v[i]);
    // Each row is one sample period whether or not it parses: a bad row is
    // a lost sample, not a shift of the time base.
    const std::size_t index = k++;
    if (!ok) {
      badRow(log, opts, name, lines.lineNumber(),
             cells.size() == 6 ? "a cell is not a finite number"
                               : "row has " + std::to_string(cells.size()) + " cells, expected 6");
      continue;
    }
    s.t = static_cast<double>(index) / opts.rateHz;
    s.acc = Vec3(v[0], v[1], v[2]);
    s.gyr = Vec3(v[3], v[4], v[5]);
    keep(log, sampleLines, lines.lineNumber(), s);
  }
  std::string rate;
  appendShortest(rate, opts.rateHz);
  log.meta.emplace_back("rate_hz", rate);
}

}  // namespace

LogFormat sniffForeignLayout(std::string_view text) {
  const std::vector<std::string_view> head = firstLines(text, 6);
  if (head.empty()) return LogFormat::Auto;
  std::vector<std::string_view> cells;
  for (const auto l : head) {
    if (l == "Inertial data." || (l.rfind("Header:", 0) == 0 && l.find("a_x [g]") != l.npos))
      return LogFormat::OpenShoe;
  }
  splitCells(head[0], cells);
  const bool sensorRow = std::any_of(cells.begin(), cells.end(), [](std::string_view c) {
    return trim(c) == "left_sensor" || trim(c) == "right_sensor";
  });
  if (sensorRow && head.size() > 1 && head[1].find("acc_x") != std::string_view::npos)
    return LogFormat::Gaitmap;
  if (cells.size() == 6 && allNumbers(cells)) return LogFormat::Raw6;
  return LogFormat::Auto;
}

bool isForeignLayout(LogFormat f) {
  return f == LogFormat::Gaitmap || f == LogFormat::OpenShoe || f == LogFormat::Raw6;
}

void parseForeignLog(std::string_view text, const std::string& name, const ReadOptions& opts,
                     LogFormat format, WalkLog& log, std::vector<std::size_t>& sampleLines) {
  log.format = format;
  switch (format) {
    case LogFormat::Gaitmap:
      parseGaitmap(text, name, opts, log, sampleLines);
      break;
    case LogFormat::OpenShoe:
      parseOpenShoe(text, name, opts, log, sampleLines);
      break;
    case LogFormat::Raw6:
      parseRaw6(text, name, opts, log, sampleLines);
      break;
    default:
      throw InputError(name, 1, "not a foreign layout");
  }
  if (log.stats.nonIncreasingRows > 0) {
    warn(log.stats, name + ": " + std::to_string(log.stats.nonIncreasingRows) +
                        " rows whose t did not increase skipped");
  }
}

}  // namespace footnav::io::detail
