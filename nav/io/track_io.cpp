// Exported tracks (log-format.md section 4): `# key: value` comments, then
// t,x,y,z,vx,vy,vz,roll,pitch,yaw,zupt. Written with integer-based fixed
// formatting (to_chars underneath): micrometres, micrometres per second and
// 1e-4 degrees are far below what any filter resolves, and an hour at 100 Hz
// writes in a few tens of milliseconds (bench_io.cpp measures it).
#include "nav/io/file_util.hpp"
#include "nav/io/log_io.hpp"
#include "nav/io/text_util.hpp"

#include <array>
#include <cmath>
#include <ostream>

namespace footnav::io {

namespace {

constexpr int kPosDecimals = 6;
constexpr int kAngleDecimals = 4;
constexpr const char* kTrackHeader = "t,x,y,z,vx,vy,vz,roll,pitch,yaw,zupt";
constexpr std::array<const char*, 11> kTrackColumns = {"t",  "x",    "y",     "z",   "vx",  "vy",
                                                       "vz", "roll", "pitch", "yaw", "zupt"};

void appendRow(std::string& buf, const TrackRow& r) {
  char row[11 * detail::kMaxNumberChars];
  char* p = detail::writeFixed(row, r.t, kPosDecimals);
  for (int i = 0; i < 3; ++i) {
    *p++ = ',';
    p = detail::writeFixed(p, r.p[i], kPosDecimals);
  }
  for (int i = 0; i < 3; ++i) {
    *p++ = ',';
    p = detail::writeFixed(p, r.v[i], kPosDecimals);
  }
  for (int i = 0; i < 3; ++i) {
    *p++ = ',';
    p = detail::writeFixed(p, r.rpyDeg[i], kAngleDecimals);
  }
  *p++ = ',';
  *p++ = r.zupt ? '1' : '0';
  *p++ = '\n';
  buf.append(row, p);
}

}  // namespace

void writeTrack(std::ostream& os, const std::vector<TrackRow>& rows, const Metadata& comments) {
  std::string buf;
  buf.reserve((1 << 20) + 256);
  for (const auto& [k, v] : comments) detail::appendMetaLine(buf, k, v);
  buf += kTrackHeader;
  buf += '\n';
  for (const auto& r : rows) {
    appendRow(buf, r);
    detail::writeChunk(os, buf, false);
  }
  detail::writeChunk(os, buf, true);
}

void writeTrackFile(const std::string& path, const std::vector<TrackRow>& rows,
                    const Metadata& comments) {
  detail::writeFile(path, [&](std::ostream& os) { writeTrack(os, rows, comments); });
}

std::vector<TrackRow> readTrack(const std::string& path) {
  return parseTrack(detail::readWholeFile(path), path);
}

std::vector<TrackRow> parseTrack(std::string_view text, const std::string& path) {
  detail::LineReader lines(text);
  std::vector<std::string_view> cells;
  std::array<int, 11> col{};
  col.fill(-1);
  std::size_t columns = 0;
  bool haveHeader = false;
  std::vector<TrackRow> out;
  std::string_view line;
  while (lines.next(line)) {
    const auto body = detail::trim(line);
    if (body.empty() || body.front() == '#') continue;
    detail::splitCells(line, cells);
    const std::size_t ln = lines.lineNumber();
    if (!haveHeader) {
      columns = cells.size();
      for (std::size_t i = 0; i < cells.size(); ++i) {
        for (std::size_t k = 0; k < kTrackColumns.size(); ++k) {
          if (detail::trim(cells[i]) == kTrackColumns[k]) col[k] = static_cast<int>(i);
        }
      }
      for (std::size_t k = 0; k < kTrackColumns.size(); ++k) {
        if (col[k] < 0) {
          throw InputError(path, ln,
                           std::string("track header lacks column '") + kTrackColumns[k] + "'");
        }
      }
      haveHeader = true;
      continue;
    }
    if (cells.size() != columns) {
      throw InputError(path, ln,
                       "row has " + std::to_string(cells.size()) + " cells, header has " +
                           std::to_string(columns));
    }
    std::array<double, 11> v{};
    for (std::size_t k = 0; k < kTrackColumns.size(); ++k) {
      const auto cell = cells[static_cast<std::size_t>(col[k])];
      if (!detail::parseDouble(cell, v[k])) {
        throw InputError(path, ln,
                         std::string("column '") + kTrackColumns[k] + "': '" +
                             std::string(detail::trim(cell)) + "' is not a number");
      }
    }
    TrackRow r;
    r.t = v[0];
    r.p = Vec3(v[1], v[2], v[3]);
    r.v = Vec3(v[4], v[5], v[6]);
    r.rpyDeg = Vec3(v[7], v[8], v[9]);
    r.zupt = v[10] != 0.0;
    out.push_back(r);
  }
  if (!haveHeader) throw InputError(path, lines.lineNumber(), "no header row (empty track)");
  return out;
}

}  // namespace footnav::io
