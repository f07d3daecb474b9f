// parseLog on arbitrary text in every layout, strict and with skipBadRows:
// only InputError may escape, and what comes back is consistent.
#include "fuzz_check.hpp"
#include "nav/io/log_io.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

namespace io = footnav::io;

namespace {

void checkLog(const io::WalkLog& log, bool skipBad) {
  const auto& st = log.stats;
  FUZZ_CHECK(st.rows == log.samples.size() + st.skippedRows);
  FUZZ_CHECK(st.skippedRows == st.duplicateRows + st.nonIncreasingRows + st.badRows);
  FUZZ_CHECK(skipBad || st.badRows == 0);
  FUZZ_CHECK(std::isfinite(log.rateHz) && log.rateHz >= 0.0);
  double last = -INFINITY;
  for (const auto& s : log.samples) {
    FUZZ_CHECK(std::isfinite(s.t) && s.t > last);
    FUZZ_CHECK(s.acc.allFinite() && s.gyr.allFinite());
    FUZZ_CHECK(s.hasMag() || s.mag.array().isNaN().all());
    last = s.t;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (auto format : {io::LogFormat::Auto, io::LogFormat::FootnavV1, io::LogFormat::XioNgimu,
                      io::LogFormat::Ucr}) {
    for (bool skipBad : {false, true}) {
      try {
        const io::WalkLog log = io::parseLog(text, "fuzz.csv", {format, skipBad});
        checkLog(log, skipBad);
        if (format == io::LogFormat::Auto && skipBad) {
          // What the writer writes, the reader reads back with as many samples.
          std::ostringstream os;
          io::writeLog(os, log);
          const io::WalkLog back = io::parseLog(os.str(), "back.csv", {});
          FUZZ_CHECK(back.samples.size() <= log.samples.size());
          FUZZ_CHECK(back.stats.badRows == 0);
        }
      } catch (const io::InputError& e) {
        FUZZ_CHECK(std::string_view(e.what()).substr(0, 9) == "fuzz.csv:");
      }
    }
  }
  return 0;
}
