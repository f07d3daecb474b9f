#include "nav/io/text_util.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace footnav::io::detail {

std::string_view trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

bool parseDouble(std::string_view cell, double& out) {
  cell = trim(cell);
  if (cell.empty()) return false;
  if (cell.front() == '+') {
    cell.remove_prefix(1);
    if (cell.empty() || cell.front() == '-' || cell.front() == '+') return false;
  }
  const char* first = cell.data();
  const char* last = first + cell.size();
  const auto res = std::from_chars(first, last, out);
  return res.ec == std::errc() && res.ptr == last;
}

bool parseUint(std::string_view cell, std::uint64_t& out) {
  cell = trim(cell);
  if (cell.empty()) return false;
  const char* first = cell.data();
  const char* last = first + cell.size();
  const auto res = std::from_chars(first, last, out);
  return res.ec == std::errc() && res.ptr == last;
}

void splitCells(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const void* hit = std::memchr(line.data() + start, ',', line.size() - start);
    if (hit == nullptr) {
      out.push_back(line.substr(start));
      return;
    }
    const auto pos = static_cast<std::size_t>(static_cast<const char*>(hit) - line.data());
    out.push_back(line.substr(start, pos - start));
    start = pos + 1;
  }
}

void splitQuotedCells(std::string_view line, std::vector<std::string>& out) {
  out.clear();
  std::string cell;
  bool quoted = false;
  bool cellWasQuoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell.push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell.push_back(c);
      }
    } else if (c == '"' && trim(cell).empty()) {
      quoted = true;
      cellWasQuoted = true;
      cell.clear();
    } else if (c == ',') {
      out.push_back(cellWasQuoted ? cell : std::string(trim(cell)));
      cell.clear();
      cellWasQuoted = false;
    } else {
      cell.push_back(c);
    }
  }
  out.push_back(cellWasQuoted ? cell : std::string(trim(cell)));
}

LineReader::LineReader(std::string_view text) : m_text(text) {
  if (m_text.size() >= 3 && static_cast<unsigned char>(m_text[0]) == 0xEF &&
      static_cast<unsigned char>(m_text[1]) == 0xBB &&
      static_cast<unsigned char>(m_text[2]) == 0xBF) {
    m_pos = 3;
  }
}

bool LineReader::next(std::string_view& line) {
  if (m_pos >= m_text.size()) return false;
  const char* base = m_text.data();
  const void* hit = std::memchr(base + m_pos, '\n', m_text.size() - m_pos);
  std::size_t end =
      hit ? static_cast<std::size_t>(static_cast<const char*>(hit) - base) : m_text.size();
  line = m_text.substr(m_pos, end - m_pos);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  m_pos = hit ? end + 1 : m_text.size();
  ++m_line;
  return true;
}

namespace {

bool appendNonFinite(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return true;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return true;
  }
  return false;
}

}  // namespace

void appendGeneral(std::string& out, double v, int significant) {
  if (appendNonFinite(out, v)) return;
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general,
                                 significant);
  out.append(buf.data(), res.ptr);
}

void appendShortest(std::string& out, double v) {
  if (appendNonFinite(out, v)) return;
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), res.ptr);
}

void appendUint(std::string& out, std::uint64_t v) {
  std::array<char, 24> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), res.ptr);
}

void appendFixed(std::string& out, double v, int decimals) {
  if (appendNonFinite(out, v)) return;
  static constexpr std::array<std::uint64_t, 10> kPow10 = {
      1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  const double scale = static_cast<double>(kPow10[static_cast<std::size_t>(decimals)]);
  const double scaled = std::fabs(v) * scale;
  if (!(scaled < 9.0e15)) {
    std::array<char, 400> buf{};
    const auto res =
        std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
    out.append(buf.data(), res.ptr);
    return;
  }
  const auto units = static_cast<std::uint64_t>(std::llround(scaled));
  if (units != 0 && v < 0) out.push_back('-');
  const std::uint64_t p = kPow10[static_cast<std::size_t>(decimals)];
  appendUint(out, units / p);
  if (decimals == 0) return;
  out.push_back('.');
  std::array<char, 16> frac{};
  std::uint64_t f = units % p;
  for (int i = decimals - 1; i >= 0; --i) {
    frac[static_cast<std::size_t>(i)] = static_cast<char>('0' + f % 10);
    f /= 10;
  }
  out.append(frac.data(), static_cast<std::size_t>(decimals));
}

std::string oneLine(std::string_view s) {
  std::string r(s);
  for (char& c : r) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return r;
}

}  // namespace footnav::io::detail
