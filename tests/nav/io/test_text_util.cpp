// The fast number formatting of the writers must print exactly what
// std::to_chars (printf "%.9g" / "%.6f") prints.
#include "nav/io/text_util.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>
#include <string>

namespace footnav::io::detail {
namespace {

std::string reference(double v, std::chars_format fmt, int precision) {
  char buf[512];
  return std::string(buf, std::to_chars(buf, buf + sizeof(buf), v, fmt, precision).ptr);
}

TEST(TextUtil, GeneralMatchesToCharsExactly) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp10(-8, 12);
  for (int i = 0; i < 200000; ++i) {
    double v = mant(rng) * std::pow(10.0, exp10(rng));
    if (i % 7 == 0) v = static_cast<double>(static_cast<float>(v));  // sensor-like values
    if (i % 11 == 0) v = std::round(v * 1000.0) / 1000.0;            // short decimals
    std::string got;
    appendGeneral(got, v, 9);
    ASSERT_EQ(got, reference(v, std::chars_format::general, 9)) << v;
  }
  for (double v : {0.0, 1.0, -1.0, 9.999999999, 99999999.95, 0.0001, 0.00009999999999, 1e9,
                   999999999.4, 999999999.6, 0.01, 100.0, 0.1 + 0.2, 123456789.0}) {
    std::string got;
    appendGeneral(got, v, 9);
    EXPECT_EQ(got, reference(v, std::chars_format::general, 9)) << v;
  }
  std::string nan;
  appendGeneral(nan, std::nan(""), 9);
  EXPECT_EQ(nan, "nan");
}

TEST(TextUtil, FixedMatchesToCharsAwayFromTies) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp10(-8, 9);
  for (int i = 0; i < 200000; ++i) {
    const double v = mant(rng) * std::pow(10.0, exp10(rng));
    for (int dec : {4, 6}) {
      std::string got;
      appendFixed(got, v, dec);
      std::string want = reference(v, std::chars_format::fixed, dec);
      if (want.find_first_not_of("-0.") == std::string::npos) want = want.substr(want[0] == '-');
      ASSERT_EQ(got, want) << v << " " << dec;
    }
  }
  std::string big;
  appendFixed(big, 1e300, 2);
  EXPECT_EQ(big.size(), 304u);
}

TEST(TextUtil, ParseAndSplit) {
  double v = 0.0;
  EXPECT_TRUE(parseDouble(" +1.5 ", v));
  EXPECT_DOUBLE_EQ(v, 1.5);
  EXPECT_FALSE(parseDouble("+-1", v));
  EXPECT_FALSE(parseDouble("1.5x", v));
  EXPECT_FALSE(parseDouble("", v));
  EXPECT_TRUE(parseDouble("nan", v));
  EXPECT_TRUE(std::isnan(v));
  std::uint64_t u = 0;
  EXPECT_TRUE(parseUint("18446744073709551615", u));
  EXPECT_FALSE(parseUint("18446744073709551616", u));
  std::vector<std::string_view> cells;
  splitCells("a,,b,", cells);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[2], "b");
  std::vector<std::string> q;
  splitQuotedCells(R"(1, "x,""y""" ,z)", q);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[1], "x,\"y\"");
}

}  // namespace
}  // namespace footnav::io::detail
