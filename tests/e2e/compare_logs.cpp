// footnav_e2e_compare: is a recorded walk log, sample for sample, what was sent?
//   footnav_e2e_compare (--sim ROUTE RATE SEED | --log EXPECTED) ACTUAL [--prefix] [--by-seq]
//   [--min N] [--ximu3]
// --sim: the virtual module's walk (VirtualModule::simulatedWalk), at the wire's f32 precision.
// --ximu3: the walk went through the virtual x-IMU3 (f32 deg/s and g on the wire; its
// magnetometer, at 20 Hz and held onto the samples, is not compared).
// --prefix: ACTUAL may stop early (a hang-up); --by-seq: ACTUAL may have gaps, matched by its seq.
// Exit 0 when equal (within the 9 printed digits: 1e-6 relative), 1 otherwise, 2 on bad usage.
#include "app/link/virtual_module.hpp"
#include "nav/io/log_io.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace footnav;

namespace {

double wire(double v) {
  volatile float f = static_cast<float>(v);  // volatile: the rounding really happens
  return f;
}

bool close(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b)) + 1e-9;
}

bool sameSample(const ImuSample& got, const ImuSample& want, double t0, std::string& why) {
  if (std::abs(got.t - (want.t - t0)) > 1.5e-6) {
    why = "t " + std::to_string(got.t) + " != " + std::to_string(want.t - t0);
    return false;
  }
  for (int k = 0; k < 3; ++k) {
    if (!close(got.acc[k], want.acc[k]) || !close(got.gyr[k], want.gyr[k]) ||
        (want.hasMag() && !close(got.mag[k], want.mag[k]))) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "axis %d: acc %.9g/%.9g gyr %.9g/%.9g mag %.9g/%.9g", k,
                    got.acc[k], want.acc[k], got.gyr[k], want.gyr[k], got.mag[k], want.mag[k]);
      why = buf;
      return false;
    }
  }
  return true;
}

/// A recorded log's samples on the module's clock: its t less the recorder's
/// `t_offset_s` (docs/link.md "Time base"; logs without it are unchanged).
std::vector<ImuSample> moduleClock(const io::WalkLog& log) {
  std::vector<ImuSample> out = log.samples;
  for (const auto& [k, v] : log.meta) {
    if (k != "t_offset_s") continue;
    const double off = std::atof(v.c_str());
    for (ImuSample& s : out) s.t -= off;
  }
  return out;
}

int usage() {
  std::fprintf(
      stderr,
      "usage: footnav_e2e_compare (--sim ROUTE RATE SEED | --log EXPECTED) ACTUAL [--prefix] "
      "[--by-seq] [--min N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<ImuSample> expected;
  std::string actualPath;
  bool prefix = false;
  bool bySeq = false;
  bool fromSim = false;
  bool xImu3 = false;
  std::size_t minSamples = 1;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--sim" && i + 3 < argc) {
        expected = link::VirtualModule::simulatedWalk(argv[i + 1], std::atof(argv[i + 2]),
                                                      std::strtoull(argv[i + 3], nullptr, 10))
                       .samples;
        fromSim = true;
        i += 3;
      } else if (a == "--ximu3") {
        xImu3 = true;
      } else if (a == "--log" && i + 1 < argc) {
        expected = moduleClock(io::readLog(argv[++i]));
      } else if (a == "--prefix") {
        prefix = true;
      } else if (a == "--by-seq") {
        bySeq = true;
      } else if (a == "--min" && i + 1 < argc) {
        minSamples = std::strtoull(argv[++i], nullptr, 10);
      } else if (actualPath.empty() && a.rfind("--", 0) != 0) {
        actualPath = a;
      } else {
        return usage();
      }
    }
    if (expected.empty() || actualPath.empty()) return usage();
    if (fromSim) {
      for (ImuSample& s : expected) {
        for (int k = 0; k < 3; ++k) {
          if (xImu3) {
            s.acc[k] = wire(s.acc[k] / kStandardGravity) * kStandardGravity;
            s.gyr[k] = wire(s.gyr[k] * kRadToDeg) * kDegToRad;
            s.mag[k] = kNaN;
          } else {
            s.acc[k] = wire(s.acc[k]);
            s.gyr[k] = wire(s.gyr[k]);
            s.mag[k] = wire(s.mag[k]);
          }
        }
      }
    }
    const std::vector<ImuSample> got = moduleClock(io::readLog(actualPath));
    if (got.size() < minSamples) {
      std::fprintf(stderr, "%s: %zu samples, expected at least %zu\n", actualPath.c_str(),
                   got.size(), minSamples);
      return 1;
    }
    if (!prefix && !bySeq && got.size() != expected.size()) {
      std::fprintf(stderr, "%s: %zu samples, sent %zu\n", actualPath.c_str(), got.size(),
                   expected.size());
      return 1;
    }
    const double t0 = expected.front().t;
    for (std::size_t i = 0; i < got.size(); ++i) {
      std::size_t j = i;
      if (bySeq) {
        if (!got[i].hasSeq) {
          std::fprintf(stderr, "%s: --by-seq needs a seq column\n", actualPath.c_str());
          return 1;
        }
        j = static_cast<std::size_t>(got[i].seq);
      }
      if (j >= expected.size()) {
        std::fprintf(stderr, "%s: sample %zu has no counterpart (seq %zu of %zu)\n",
                     actualPath.c_str(), i, j, expected.size());
        return 1;
      }
      std::string why;
      if (!sameSample(got[i], expected[j], t0, why)) {
        std::fprintf(stderr, "%s: sample %zu differs from sent sample %zu: %s\n",
                     actualPath.c_str(), i, j, why.c_str());
        return 1;
      }
    }
    std::printf("%s: %zu samples equal to what was sent (%zu sent)\n", actualPath.c_str(),
                got.size(), expected.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footnav_e2e_compare: %s\n", e.what());
    return 1;
  }
}
