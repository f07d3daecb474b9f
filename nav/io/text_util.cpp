#include "nav/io/text_util.hpp"

#include <algorithm>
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
    } else if (cellWasQuoted && (c == ' ' || c == '\t')) {
      // blanks between a closing quote and the comma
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

constexpr std::array<std::uint64_t, 20> kPow10 = {1ULL,
                                                  10ULL,
                                                  100ULL,
                                                  1000ULL,
                                                  10000ULL,
                                                  100000ULL,
                                                  1000000ULL,
                                                  10000000ULL,
                                                  100000000ULL,
                                                  1000000000ULL,
                                                  10000000000ULL,
                                                  100000000000ULL,
                                                  1000000000000ULL,
                                                  10000000000000ULL,
                                                  100000000000000ULL,
                                                  1000000000000000ULL,
                                                  10000000000000000ULL,
                                                  100000000000000000ULL,
                                                  1000000000000000000ULL,
                                                  10000000000000000000ULL};

char* writeNonFinite(char* p, double v) {
  const char* s = std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  const std::size_t n = std::strlen(s);
  std::copy_n(s, n, p);  // into the row buffer: no terminator wanted
  return p + n;
}

/// Exactly-rounded integer of `scaled` unless it lies too close to a tie for
/// double arithmetic to decide (then the caller takes the exact slow path).
bool roundSafely(double scaled, std::uint64_t& out) {
  const double fl = std::floor(scaled);
  const double frac = scaled - fl;
  if (std::fabs(frac - 0.5) < 1e-6) return false;
  out = static_cast<std::uint64_t>(fl) + (frac > 0.5 ? 1 : 0);
  return true;
}

char* writeDigits(char* p, std::uint64_t v, int width) {
  for (int i = width - 1; i >= 0; --i) {
    p[i] = static_cast<char>('0' + v % 10);
    v /= 10;
  }
  return p + width;
}

/// printf("%.{sig}g") for 1e-4 <= |v| < 10^sig with integer arithmetic;
/// false when the exact conversion must decide.
bool fastGeneral(char*& p, double v, int sig) {
  if (sig < 1 || sig > 15) return false;
  const double a = std::fabs(v);
  if (!(a >= 1e-4 && a < static_cast<double>(kPow10[static_cast<std::size_t>(sig)]))) {
    return false;
  }
  const std::uint64_t top = kPow10[static_cast<std::size_t>(sig)];
  const std::uint64_t bottom = kPow10[static_cast<std::size_t>(sig - 1)];
  int e = static_cast<int>(std::floor(std::log10(a)));
  std::uint64_t d = 0;
  bool done = false;
  for (int attempt = 0; attempt < 3 && !done; ++attempt) {
    const int k = sig - 1 - e;  // scale so that d has `sig` digits
    if (k > 19 || k < -19) return false;
    const double scaled = k >= 0 ? a * static_cast<double>(kPow10[static_cast<std::size_t>(k)])
                                 : a / static_cast<double>(kPow10[static_cast<std::size_t>(-k)]);
    if (!roundSafely(scaled, d)) return false;
    if (d >= top) {
      if (scaled < static_cast<double>(top)) {  // rounding carried into a new digit
        d = bottom;
        ++e;
        done = true;
      } else {
        ++e;  // log10 came out low
      }
    } else if (d < bottom) {
      --e;  // log10 came out high
    } else {
      done = true;
    }
  }
  if (!done || e >= sig || e < -4) return false;
  int nd = sig;  // strip trailing zeros as %g does
  while (nd > 1 && d % 10 == 0) {
    d /= 10;
    --nd;
  }
  if (v < 0) *p++ = '-';
  char digits[24];
  writeDigits(digits, d, nd);
  if (e >= 0) {
    const int intDigits = e + 1;
    for (int i = 0; i < intDigits; ++i) *p++ = i < nd ? digits[i] : '0';
    if (nd > intDigits) {
      *p++ = '.';
      for (int i = intDigits; i < nd; ++i) *p++ = digits[i];
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -e - 1; ++i) *p++ = '0';
    for (int i = 0; i < nd; ++i) *p++ = digits[i];
  }
  return true;
}

}  // namespace

char* writeUint(char* p, std::uint64_t v) { return std::to_chars(p, p + 24, v).ptr; }

char* writeGeneral(char* p, double v, int significant) {
  if (!std::isfinite(v)) return writeNonFinite(p, v);
  if (v == 0.0) {
    if (std::signbit(v)) *p++ = '-';
    *p++ = '0';
    return p;
  }
  char* q = p;
  if (fastGeneral(q, v, significant)) return q;
  return std::to_chars(p, p + kMaxNumberChars, v, std::chars_format::general, significant).ptr;
}

char* writeFixed(char* p, double v, int decimals) {
  if (!std::isfinite(v)) return writeNonFinite(p, v);
  decimals = std::clamp(decimals, 0, 9);
  const std::uint64_t pw = kPow10[static_cast<std::size_t>(decimals)];
  const double scaled = std::fabs(v) * static_cast<double>(pw);
  std::uint64_t units = 0;
  if (!(scaled < 9.0e15) || !roundSafely(scaled, units)) {
    return std::to_chars(p, p + kMaxNumberChars, v, std::chars_format::fixed, decimals).ptr;
  }
  if (units != 0 && v < 0) *p++ = '-';
  p = writeUint(p, units / pw);
  if (decimals == 0) return p;
  *p++ = '.';
  return writeDigits(p, units % pw, decimals);
}

void appendGeneral(std::string& out, double v, int significant) {
  char buf[kMaxNumberChars];
  out.append(buf, writeGeneral(buf, v, significant));
}

void appendShortest(std::string& out, double v) {
  char buf[kMaxNumberChars];
  if (!std::isfinite(v)) {
    out.append(buf, writeNonFinite(buf, v));
    return;
  }
  out.append(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
}

void appendUint(std::string& out, std::uint64_t v) {
  char buf[24];
  out.append(buf, writeUint(buf, v));
}

void appendFixed(std::string& out, double v, int decimals) {
  char buf[kMaxNumberChars];
  out.append(buf, writeFixed(buf, v, decimals));
}

std::uint64_t lostInGap(double dt, double period) {
  constexpr double kCap = 1099511627776.0;  // 2^40
  const double n = std::round(dt / period) - 1.0;
  if (!(n >= 1.0)) return 1;
  return static_cast<std::uint64_t>(std::min(n, kCap));
}

std::string oneLine(std::string_view s) {
  std::string r(s);
  for (char& c : r) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return r;
}

}  // namespace footnav::io::detail
