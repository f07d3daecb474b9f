// Errors, file access, the log writer, truth and checkpoints
// (log-format.md sections 1-3; cli.md for the UCR truth layout).
#include "nav/io/log_io.hpp"
#include "nav/io/file_util.hpp"
#include "nav/io/text_util.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <ostream>
#include <stdexcept>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace footnav::io {

namespace {

std::string formatWhat(const std::string& file, std::size_t line, const std::string& message) {
  if (line == 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ": " + message;
}

}  // namespace

InputError::InputError(std::string file, std::size_t line, const std::string& message)
    : std::runtime_error(formatWhat(file, line, message)),
      m_file(std::move(file)),
      m_line(line),
      m_message(message) {}

std::string toString(LogFormat f) {
  switch (f) {
    case LogFormat::Auto:
      return "auto";
    case LogFormat::FootnavV1:
      return "footnav";
    case LogFormat::XioNgimu:
      return "xio";
    case LogFormat::Ucr:
      return "ucr";
    case LogFormat::Gaitmap:
      return "gaitmap";
    case LogFormat::OpenShoe:
      return "openshoe";
    case LogFormat::Raw6:
      return "raw6";
    case LogFormat::XImu3:
      return "x-imu3";
    case LogFormat::Fnb1:
      return "fnb1";
    case LogFormat::Text:
      return "text";
    case LogFormat::OpenShoeStream:
      return "openshoe-stream";
  }
  return "auto";
}

LogFormat logFormatFromString(std::string_view s) {
  if (s == "auto") return LogFormat::Auto;
  if (s == "footnav") return LogFormat::FootnavV1;
  if (s == "xio") return LogFormat::XioNgimu;
  if (s == "ucr") return LogFormat::Ucr;
  if (s == "gaitmap") return LogFormat::Gaitmap;
  if (s == "openshoe") return LogFormat::OpenShoe;
  if (s == "raw6") return LogFormat::Raw6;
  if (s == "x-imu3" || s == "ximu3") return LogFormat::XImu3;
  if (s == "fnb1") return LogFormat::Fnb1;
  if (s == "text") return LogFormat::Text;
  if (s == "openshoe-stream") return LogFormat::OpenShoeStream;
  throw std::invalid_argument("unknown log format '" + std::string(s) +
                              "' (expected auto, footnav, xio, ucr, gaitmap, openshoe, raw6, "
                              "x-imu3, fnb1, text or openshoe-stream)");
}

namespace detail {

void adviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (p == nullptr || bytes < 2 * kHuge) return;
  // The whole 2 MB pages inside the block (madvise wants page-aligned ranges).
  const std::uintptr_t head = (kHuge - reinterpret_cast<std::uintptr_t>(p) % kHuge) % kHuge;
  if (bytes <= head) return;
  const std::size_t length = (bytes - head) & ~(kHuge - 1);
  if (length > 0) madvise(static_cast<char*>(p) + head, length, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw InputError(path, 0, "cannot read (not a regular file?)");
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  adviseHugePages(text.data(), text.capacity());
  text.resize(static_cast<std::size_t>(size));
  in.seekg(0, std::ios::beg);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (!in && !in.eof()) throw InputError(path, 0, "read failed");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

void writeChunk(std::ostream& os, std::string& buf, bool force) {
  constexpr std::size_t kChunk = 1 << 20;
  if (!force && buf.size() < kChunk) return;
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  buf.clear();
}

void writeFile(const std::string& path, const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  }
  body(out);
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
}

void appendMetaLine(std::string& out, const std::string& key, const std::string& value) {
  out += "# ";
  out += oneLine(key);
  out += ": ";
  out += oneLine(value);
  out += '\n';
}

}  // namespace detail

WalkLog readLog(const std::string& path, const ReadOptions& opts) {
  const std::string text = detail::readWholeFile(path);
  return parseLog(text, path, opts);
}

// ---------------------------------------------------------------- writeLog

namespace {

void appendLogRow(std::string& buf, const ImuSample& s, bool mag, bool seq) {
  char row[11 * detail::kMaxNumberChars];
  char* p = detail::writeGeneral(row, s.t);
  for (int i = 0; i < 3; ++i) {
    *p++ = ',';
    p = detail::writeGeneral(p, s.acc[i]);
  }
  for (int i = 0; i < 3; ++i) {
    *p++ = ',';
    p = detail::writeGeneral(p, s.gyr[i]);
  }
  if (mag) {
    const bool has = s.hasMag();  // empty cells = no reading (log-format.md section 1)
    for (int i = 0; i < 3; ++i) {
      *p++ = ',';
      if (has) p = detail::writeGeneral(p, s.mag[i]);
    }
  }
  if (seq) {
    *p++ = ',';
    if (s.hasSeq) p = detail::writeUint(p, s.seq);
  }
  *p++ = '\n';
  buf.append(row, p);
}

}  // namespace

void writeLog(std::ostream& os, const WalkLog& log) {
  const bool mag = log.hasMag || std::any_of(log.samples.begin(), log.samples.end(),
                                             [](const ImuSample& s) { return s.hasMag(); });
  const bool seq = std::any_of(log.samples.begin(), log.samples.end(),
                               [](const ImuSample& s) { return s.hasSeq; });
  std::string buf;
  buf.reserve((1 << 20) + 4096);
  buf += "# footnav log v1\n";
  bool rateWritten = false;
  for (const auto& [k, v] : log.meta) {
    if (k == "rate_hz") rateWritten = true;
    detail::appendMetaLine(buf, k, v);
  }
  if (!rateWritten && log.rateHz > 0.0) {
    std::string r;
    detail::appendGeneral(r, log.rateHz, 9);
    detail::appendMetaLine(buf, "rate_hz", r);
  }
  buf += "t,ax,ay,az,gx,gy,gz";
  if (mag) buf += ",mx,my,mz";
  if (seq) buf += ",seq";
  buf += '\n';
  for (const auto& s : log.samples) {
    appendLogRow(buf, s, mag, seq);
    detail::writeChunk(os, buf, false);
  }
  detail::writeChunk(os, buf, true);
}

void writeLogFile(const std::string& path, const WalkLog& log) {
  detail::writeFile(path, [&](std::ostream& os) { writeLog(os, log); });
}

// ------------------------------------------------------------------- truth

namespace {

struct TruthColumns {
  int t = -1, x = -1, y = -1, z = -1, yaw = -1;
  double tScale = 1.0;
  double pScale = 1.0;
  bool zDown = false;    // UCR positionGt.csv: a z-down frame (see below)
  bool axisRow = false;  // gaitmap motion capture: a second header row of axes
  std::size_t count = 0;
};

/// gaitmap motion capture (mocap_sample.csv): marker names over their
/// x, y, z columns, mm at 100 Hz, lab frame z up. The heel marker (FCC) of
/// `foot` is the truth (its README: the IMU sat on the lateral side).
[[nodiscard]] bool mapGaitmapMocap(const std::vector<std::string_view>& cells, Foot foot,
                                   TruthColumns& c) {
  const std::string heel = foot == Foot::Left ? "L_FCC" : "R_FCC";
  for (std::size_t i = 0; i + 2 < cells.size(); ++i) {
    if (detail::trim(cells[i]) != heel) continue;
    c.t = 0;
    c.x = static_cast<int>(i);
    c.y = static_cast<int>(i + 1);
    c.z = static_cast<int>(i + 2);
    c.tScale = 1.0 / 100.0;
    c.pScale = 1e-3;
    c.axisRow = true;
    c.count = cells.size();
    return true;
  }
  return false;
}

[[nodiscard]] TruthColumns mapTruthHeader(const std::vector<std::string_view>& cells, Foot foot,
                                          const std::string& name, std::size_t line) {
  TruthColumns c;
  c.count = cells.size();
  if (mapGaitmapMocap(cells, foot, c)) return c;
  const std::string side = foot == Foot::Left ? "left" : "right";
  bool ucr = false;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto n = detail::trim(cells[i]);
    const int idx = static_cast<int>(i);
    if (n == "t") c.t = idx;
    if (n == "time_index") {
      c.t = idx;
      ucr = true;
    }
    if (n == "x" || n == "pos_" + side + "_x") c.x = idx;
    if (n == "y" || n == "pos_" + side + "_y") c.y = idx;
    if (n == "z" || n == "pos_" + side + "_z") c.z = idx;
    if (n == "yaw") c.yaw = idx;
  }
  if (ucr) {
    c.tScale = 1.0 / 60.0;  // UCR time_index at 60 Hz (cli.md)
    // The UCR capture frame is z-down (the source's EKF runs z-down and
    // compares with it directly; with y kept, every turn of a z-up track is
    // mirrored). footnav's frame is ENU, z up: take (x, -y, -z). docs/decisions.md.
    c.zDown = true;
  }
  const std::array<std::pair<int, const char*>, 4> req = {
      {{c.t, "t"}, {c.x, "x"}, {c.y, "y"}, {c.z, "z"}}};
  for (const auto& [idx, what] : req) {
    if (idx < 0) {
      throw InputError(
          name, line,
          std::string("truth header lacks column '") + what + "'" +
              (ucr ? " (pos_" + side + "_" + what + " for the " + side + " foot)" : std::string()));
    }
  }
  return c;
}

[[nodiscard]] double truthCell(const std::vector<std::string_view>& cells, int idx,
                               const char* what, const std::string& name, std::size_t line) {
  double v = 0.0;
  const auto cell = detail::trim(cells[static_cast<std::size_t>(idx)]);
  if (!detail::parseDouble(cell, v) || !std::isfinite(v)) {
    throw InputError(
        name, line,
        std::string("column '") + what + "': '" + std::string(cell) + "' is not a finite number");
  }
  return v;
}

}  // namespace

std::vector<TruthPoint> parseTruth(std::string_view text, const std::string& name, Foot foot) {
  detail::LineReader lines(text);
  std::vector<std::string_view> cells;
  std::string_view line;
  TruthColumns cols;
  bool haveHeader = false;
  std::vector<TruthPoint> out;
  while (lines.next(line)) {
    const auto body = detail::trim(line);
    if (body.empty() || body.front() == '#') continue;
    detail::splitCells(line, cells);
    const std::size_t ln = lines.lineNumber();
    if (!haveHeader) {
      cols = mapTruthHeader(cells, foot, name, ln);
      haveHeader = true;
      continue;
    }
    if (cols.axisRow) {  // gaitmap's second header row: x, y, z under each marker
      cols.axisRow = false;
      if (cells.size() != cols.count ||
          detail::trim(cells[static_cast<std::size_t>(cols.x)]) != "x")
        throw InputError(name, ln, "motion-capture header lacks its x, y, z row");
      continue;
    }
    if (cells.size() != cols.count) {
      throw InputError(name, ln,
                       "row has " + std::to_string(cells.size()) + " cells, header has " +
                           std::to_string(cols.count));
    }
    TruthPoint p;
    p.t = truthCell(cells, cols.t, "t", name, ln) * cols.tScale;
    p.p = Vec3(truthCell(cells, cols.x, "x", name, ln), truthCell(cells, cols.y, "y", name, ln),
               truthCell(cells, cols.z, "z", name, ln)) *
          cols.pScale;
    if (cols.zDown) {
      p.p.y() = -p.p.y();
      p.p.z() = -p.p.z();
    }
    if (cols.yaw >= 0) {
      const auto cell = detail::trim(cells[static_cast<std::size_t>(cols.yaw)]);
      double v = kNaN;
      if (!cell.empty() && (!detail::parseDouble(cell, v) || std::isinf(v))) {
        throw InputError(name, ln, "column 'yaw': '" + std::string(cell) + "' is not a number");
      }
      p.yawDeg = v;
    }
    if (!out.empty() && !(p.t > out.back().t)) {
      throw InputError(name, ln, "t does not increase (truth must be in time order)");
    }
    out.push_back(p);
  }
  if (!haveHeader) throw InputError(name, lines.lineNumber(), "no header row (empty truth file)");
  return out;
}

std::vector<TruthPoint> readTruth(const std::string& path, Foot foot) {
  return parseTruth(detail::readWholeFile(path), path, foot);
}

void writeTruth(std::ostream& os, const std::vector<TruthPoint>& truth) {
  const bool yaw = std::any_of(truth.begin(), truth.end(),
                               [](const TruthPoint& p) { return std::isfinite(p.yawDeg); });
  std::string buf = yaw ? "t,x,y,z,yaw\n" : "t,x,y,z\n";
  for (const auto& p : truth) {
    detail::appendGeneral(buf, p.t);
    for (int i = 0; i < 3; ++i) {
      buf += ',';
      detail::appendGeneral(buf, p.p[i]);
    }
    if (yaw) {
      buf += ',';
      if (std::isfinite(p.yawDeg)) detail::appendGeneral(buf, p.yawDeg);
    }
    buf += '\n';
    detail::writeChunk(os, buf, false);
  }
  detail::writeChunk(os, buf, true);
}

void writeTruthFile(const std::string& path, const std::vector<TruthPoint>& truth) {
  detail::writeFile(path, [&](std::ostream& os) { writeTruth(os, truth); });
}

// ------------------------------------------------------------- checkpoints

std::vector<Checkpoint> parseCheckpoints(std::string_view text, const std::string& name) {
  detail::LineReader lines(text);
  std::vector<std::string> cells;
  std::string_view line;
  int xi = 0, yi = 1, li = 2;
  bool first = true;
  std::vector<Checkpoint> out;
  while (lines.next(line)) {
    const auto body = detail::trim(line);
    if (body.empty() || body.front() == '#') continue;
    detail::splitQuotedCells(line, cells);
    const std::size_t ln = lines.lineNumber();
    double probe = 0.0;
    if (first && !detail::parseDouble(cells[0], probe)) {  // a header row
      xi = yi = li = -1;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "x") xi = static_cast<int>(i);
        if (cells[i] == "y") yi = static_cast<int>(i);
        if (cells[i] == "label") li = static_cast<int>(i);
      }
      if (xi < 0 || yi < 0) throw InputError(name, ln, "checkpoint header lacks 'x' or 'y'");
      first = false;
      continue;
    }
    first = false;
    const auto need = static_cast<std::size_t>(std::max(xi, yi)) + 1;
    if (cells.size() < need) {
      throw InputError(name, ln, "too few cells (a checkpoint needs x,y[,label])");
    }
    Checkpoint c;
    const std::array<std::pair<int, double*>, 2> xy = {{{xi, &c.x}, {yi, &c.y}}};
    for (const auto& [idx, dst] : xy) {
      const auto& cell = cells[static_cast<std::size_t>(idx)];
      if (!detail::parseDouble(cell, *dst) || !std::isfinite(*dst)) {
        throw InputError(name, ln, "'" + cell + "' is not a finite coordinate");
      }
    }
    if (li >= 0 && static_cast<std::size_t>(li) < cells.size()) {
      c.label = cells[static_cast<std::size_t>(li)];
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Checkpoint> readCheckpoints(const std::string& path) {
  return parseCheckpoints(detail::readWholeFile(path), path);
}

void writeCheckpoints(std::ostream& os, const std::vector<Checkpoint>& cps) {
  std::string buf = "x,y,label\n";
  for (const auto& c : cps) {
    detail::appendShortest(buf, c.x);
    buf += ',';
    detail::appendShortest(buf, c.y);
    buf += ',';
    const std::string label = detail::oneLine(c.label);
    if (label.find_first_of(",\"") != std::string::npos || label != detail::trim(label)) {
      buf += '"';
      for (char ch : label) {
        if (ch == '"') buf += '"';
        buf += ch;
      }
      buf += '"';
    } else {
      buf += label;
    }
    buf += '\n';
  }
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

}  // namespace footnav::io
