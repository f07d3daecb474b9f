// parseTruth (both feet) and parseCheckpoints on arbitrary text: only
// InputError may escape; truth comes back finite and in time order, and
// checkpoints survive a write/read round trip.
#include "fuzz_check.hpp"
#include "nav/io/log_io.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

namespace io = footnav::io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (auto foot : {io::Foot::Left, io::Foot::Right}) {
    try {
      const auto truth = io::parseTruth(text, "truth.csv", foot);
      double last = -INFINITY;
      for (const auto& p : truth) {
        FUZZ_CHECK(std::isfinite(p.t) && p.t > last && p.p.allFinite());
        last = p.t;
      }
      std::ostringstream os;
      io::writeTruth(os, truth);
      FUZZ_CHECK(io::parseTruth(os.str(), "back.csv").size() == truth.size());
    } catch (const io::InputError&) {
    }
  }
  try {
    const auto cps = io::parseCheckpoints(text, "cp.csv");
    std::ostringstream os;
    io::writeCheckpoints(os, cps);
    const auto back = io::parseCheckpoints(os.str(), "back.csv");
    FUZZ_CHECK(back.size() == cps.size());
    for (std::size_t i = 0; i < cps.size(); ++i) {
      FUZZ_CHECK(back[i].x == cps[i].x && back[i].y == cps[i].y);
    }
  } catch (const io::InputError&) {
  }
  return 0;
}
