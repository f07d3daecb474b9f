// detail::adviseHugePages / reserveHuge (nav/io/file_util): a hint to the
// kernel, so what is tested is that it changes nothing a caller can see: any
// pointer and size is accepted, and the memory holds what is written to it.
#include "nav/io/file_util.hpp"
#include "nav/types.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace footnav::io::detail {
namespace {

TEST(FileUtil, HugePageAdviceAcceptsAnyBlock) {
  adviseHugePages(nullptr, 0);
  adviseHugePages(nullptr, std::size_t{64} << 20);
  char small[64] = {};
  adviseHugePages(small, sizeof(small));
  // A large block that starts off a 2 MB boundary: only its whole huge pages
  // are advised; every byte stays usable.
  const std::size_t n = (std::size_t{9} << 20) + 12345;
  auto big = std::make_unique<char[]>(n + 1);
  adviseHugePages(big.get() + 1, n);
  for (std::size_t i = 0; i < n; i += 4093) big[i + 1] = static_cast<char>(i);
  for (std::size_t i = 0; i < n; i += 4093) EXPECT_EQ(big[i + 1], static_cast<char>(i));
}

TEST(FileUtil, ReserveHugeIsReserve) {
  std::vector<ImuSample> v;
  reserveHuge(v, 100'000);
  EXPECT_GE(v.capacity(), std::size_t{100'000});
  EXPECT_TRUE(v.empty());
  ImuSample s;
  for (int i = 0; i < 100'000; ++i) {
    s.t = i * 0.01;
    v.push_back(s);
  }
  EXPECT_DOUBLE_EQ(v[77'777].t, 777.77);
  std::vector<double> none;
  reserveHuge(none, 0);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace footnav::io::detail
