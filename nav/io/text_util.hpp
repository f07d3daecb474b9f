// Small, allocation-free helpers shared by the CSV readers and writers and
// the text-line decoder (log-format.md section 1, serial-protocol.md section 2).
// Internal to nav/io: parsing uses std::from_chars, formatting std::to_chars,
// so both are locale-independent and fast.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace footnav::io::detail {

/// Strips spaces and tabs at both ends.
[[nodiscard]] std::string_view trim(std::string_view s);

/// Parses a whole cell (surrounding blanks allowed) as a double. Accepts a
/// leading '+', and "nan"/"inf" (so callers can tell them apart from
/// non-numbers and reject them with the right message). False otherwise.
[[nodiscard]] bool parseDouble(std::string_view cell, double& out);

/// Parses a whole cell as an unsigned decimal integer.
[[nodiscard]] bool parseUint(std::string_view cell, std::uint64_t& out);

/// Splits at every ',' (no quoting). `out` is reused to avoid allocations.
void splitCells(std::string_view line, std::vector<std::string_view>& out);

/// Splits at ',' honouring RFC 4180 double quotes ("a,b" and "" escapes).
/// Cells are unquoted into `out`.
void splitQuotedCells(std::string_view line, std::vector<std::string>& out);

/// Iterates over the lines of a text: skips a UTF-8 byte-order mark at the
/// start, accepts LF and CRLF ends and a missing final newline.
class LineReader {
 public:
  explicit LineReader(std::string_view text);
  /// Next line without its terminator; false at the end.
  [[nodiscard]] bool next(std::string_view& line);
  /// 1-based number of the line last returned.
  [[nodiscard]] std::size_t lineNumber() const { return m_line; }

 private:
  std::string_view m_text;
  std::size_t m_pos = 0;
  std::size_t m_line = 0;
};

/// Appends `v` with `significant` significant digits (like printf "%.9g"),
/// "nan" for NaN, "inf"/"-inf" for infinities.
void appendGeneral(std::string& out, double v, int significant = 9);

/// Appends the shortest text that reads back to exactly `v`.
void appendShortest(std::string& out, double v);

/// Appends `v` in fixed notation with `decimals` (0..9) digits after the
/// point, rounding half away from zero; never prints "-0". Integer
/// arithmetic where the value fits, std::to_chars otherwise.
void appendFixed(std::string& out, double v, int decimals);

void appendUint(std::string& out, std::uint64_t v);

/// Raw-buffer forms of the above for the hot loops of the writers: each
/// writes at `p` (room for kMaxNumberChars) and returns the end.
inline constexpr std::size_t kMaxNumberChars = 400;
[[nodiscard]] char* writeGeneral(char* p, double v, int significant = 9);
[[nodiscard]] char* writeFixed(char* p, double v, int decimals);
[[nodiscard]] char* writeUint(char* p, std::uint64_t v);

/// Samples missing in a gap of `dt` at `period` (round(dt/period) - 1, at
/// least 1), capped at 2^40 so absurd gaps cannot overflow a counter.
[[nodiscard]] std::uint64_t lostInGap(double dt, double period);

/// A metadata value on one line (newlines would end the `#` comment).
[[nodiscard]] std::string oneLine(std::string_view s);

}  // namespace footnav::io::detail
