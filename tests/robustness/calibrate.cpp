// footnav_simcal: the simulator against real walks (docs/simulator.md
// "Calibration"). For each real recording it measures, from the norms of the
// specific force and the rate alone (so no axis convention matters), the
// stride time, the share and length of quiet (stance-like) runs, the peaks,
// the micro-motion of the quietest part of each stride and the spectrum of
// |f|; then simulates a walk of the same rate and stride time (realistic
// gait, and today's idealised "paper" gait) and measures it the same way.
#include "nav/io/log_io.hpp"
#include "nav/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace footnav;

struct Series {
  double rateHz = 0.0;
  std::vector<double> acc;  ///< |f|, m/s^2
  std::vector<double> gyr;  ///< |w|, rad/s
};

Series fromLog(const io::WalkLog& log) {
  Series s;
  s.rateHz = log.rateHz;
  for (const ImuSample& x : log.samples) {
    s.acc.push_back(x.acc.norm());
    s.gyr.push_back(x.gyr.norm());
  }
  return s;
}

std::vector<std::vector<double>> readTable(const std::string& path, char sep, int skipLines) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  for (int i = 0; i < skipLines && std::getline(in, line); ++i) {
  }
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    if (sep == ' ') {
      while (ss >> cell) row.push_back(std::strtod(cell.c_str(), nullptr));
    } else {
      while (std::getline(ss, cell, sep)) row.push_back(std::strtod(cell.c_str(), nullptr));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

/// gaitmap imu_sample.csv: index, acc x L R, y L R, z L R, gyr (deg/s) x L R, ...
Series gaitmapLevel(const std::string& path) {
  Series s;
  s.rateHz = 204.8;
  for (const auto& r : readTable(path, ',', 2)) {
    if (r.size() < 13) continue;
    s.acc.push_back(std::sqrt(r[1] * r[1] + r[3] * r[3] + r[5] * r[5]));
    const double k = kDegToRad;
    s.gyr.push_back(k * std::sqrt(r[7] * r[7] + r[9] * r[9] + r[11] * r[11]));
  }
  return s;
}

/// gaitmap stairs: time, left acc xyz, gyr xyz (deg/s), right ...
Series gaitmapStairs(const std::string& path) {
  Series s;
  s.rateHz = 204.8;
  for (const auto& r : readTable(path, ',', 2)) {
    if (r.size() < 7) continue;
    s.acc.push_back(std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]));
    s.gyr.push_back(kDegToRad * std::sqrt(r[4] * r[4] + r[5] * r[5] + r[6] * r[6]));
  }
  return s;
}

/// OpenShoe MicroStrain data_inert.txt: 0xcb, acc (g), rate (rad/s), ...
Series openshoe250(const std::string& path) {
  Series s;
  s.rateHz = 250.0;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag.rfind("0x", 0) != 0) continue;
    double v[6];
    bool ok = true;
    for (double& x : v) ok = ok && static_cast<bool>(ss >> x);
    if (!ok) continue;
    const double g = kStandardGravity;
    s.acc.push_back(g * std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    s.gyr.push_back(std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]));
  }
  return s;
}

/// OpenShoe_C OpenShoeDataSet.txt: acc (m/s^2), rate (rad/s), 820 Hz.
Series openshoe820(const std::string& path) {
  Series s;
  s.rateHz = 820.0;
  for (const auto& r : readTable(path, ',', 0)) {
    if (r.size() < 6) continue;
    s.acc.push_back(std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]));
    s.gyr.push_back(std::sqrt(r[3] * r[3] + r[4] * r[4] + r[5] * r[5]));
  }
  return s;
}

struct Measures {
  double rate = 0.0;
  double stride = 0.0;       ///< s
  double quietShare = 0.0;   ///< of the walking part
  double quietRun = 0.0;     ///< s, median quiet run
  double accP99 = 0.0;       ///< g
  double accMax = 0.0;       ///< g
  double gyrP99 = 0.0;       ///< deg/s
  double gyrMax = 0.0;       ///< deg/s
  double quietGyr = 0.0;     ///< deg/s, median over strides of the quietest 60 ms mean |w|
  double quietAccStd = 0.0;  ///< m/s^2, std of |f| in that window
  double accMedianHz = 0.0;  ///< median frequency of the |f| spectrum
  double accAbove20 = 0.0;   ///< share of |f| power above 20 Hz, %
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

Measures measure(const Series& s) {
  Measures m;
  m.rate = s.rateHz;
  const std::size_t n = s.gyr.size();
  // The walking part: from the first to the last sample with |w| > 1 rad/s.
  std::size_t a = 0;
  while (a < n && s.gyr[a] < 1.0) ++a;
  std::size_t b = n;
  while (b > a && s.gyr[b - 1] < 1.0) --b;
  if (b <= a + static_cast<std::size_t>(4 * s.rateHz)) return m;
  const std::vector<double> acc(s.acc.begin() + static_cast<std::ptrdiff_t>(a),
                                s.acc.begin() + static_cast<std::ptrdiff_t>(b));
  const std::vector<double> gyr(s.gyr.begin() + static_cast<std::ptrdiff_t>(a),
                                s.gyr.begin() + static_cast<std::ptrdiff_t>(b));
  const std::size_t len = gyr.size();
  // Stride time: the autocorrelation peak of |w| between 0.6 and 2.0 s.
  const double mean = std::accumulate(gyr.begin(), gyr.end(), 0.0) / static_cast<double>(len);
  double best = -1e300;
  for (auto lag = static_cast<std::size_t>(0.6 * s.rateHz);
       lag <= static_cast<std::size_t>(2.0 * s.rateHz) && lag < len / 2; ++lag) {
    double c = 0.0;
    for (std::size_t k = 0; k + lag < len; ++k) c += (gyr[k] - mean) * (gyr[k + lag] - mean);
    c /= static_cast<double>(len - lag);
    if (c > best) {
      best = c;
      m.stride = static_cast<double>(lag) / s.rateHz;
    }
  }
  // Quiet samples: |w| < 0.5 rad/s and ||f| - g| < 1 m/s^2.
  std::vector<double> runs;
  std::size_t quiet = 0;
  std::size_t run = 0;
  for (std::size_t k = 0; k <= len; ++k) {
    const bool q = k < len && gyr[k] < 0.5 && std::abs(acc[k] - kStandardGravity) < 1.0;
    if (q) {
      ++quiet;
      ++run;
    } else if (run > 0) {
      if (static_cast<double>(run) / s.rateHz > 0.04)
        runs.push_back(static_cast<double>(run) / s.rateHz);
      run = 0;
    }
  }
  m.quietShare = static_cast<double>(quiet) / static_cast<double>(len);
  m.quietRun = quantile(runs, 0.5);
  m.accP99 = quantile(acc, 0.99) / kStandardGravity;
  m.accMax = *std::max_element(acc.begin(), acc.end()) / kStandardGravity;
  m.gyrP99 = quantile(gyr, 0.99) * kRadToDeg;
  m.gyrMax = *std::max_element(gyr.begin(), gyr.end()) * kRadToDeg;
  // Micro-motion: per stride, the stillest 60 ms window, the one of least
  // mean (|w| / 0.5 rad/s)^2 + ((|f| - g) / 1 m/s^2)^2 (the quiet test above,
  // made smooth): what a detector would take as the stance.
  if (m.stride > 0.0) {
    const auto win = std::max<std::size_t>(2, static_cast<std::size_t>(0.06 * s.rateHz));
    const auto T = static_cast<std::size_t>(m.stride * s.rateHz);
    std::vector<double> qg;
    std::vector<double> qa;
    for (std::size_t s0 = 0; s0 + T <= len; s0 += T) {
      double bestMean = 1e300;
      double bestStd = 0.0;
      double bestGyr = 0.0;
      for (std::size_t k = s0; k + win <= s0 + T; ++k) {
        double sg = 0.0;
        double sa = 0.0;
        double sa2 = 0.0;
        double still = 0.0;
        for (std::size_t j = k; j < k + win; ++j) {
          sg += gyr[j];
          sa += acc[j];
          sa2 += acc[j] * acc[j];
          const double da = acc[j] - kStandardGravity;
          still += gyr[j] * gyr[j] / 0.25 + da * da;
        }
        const double w = static_cast<double>(win);
        if (still / w < bestMean) {
          bestMean = still / w;
          bestGyr = sg / w;
          bestStd = std::sqrt(std::max(0.0, sa2 / w - (sa / w) * (sa / w)));
        }
      }
      qg.push_back(bestGyr * kRadToDeg);
      qa.push_back(bestStd);
    }
    m.quietGyr = quantile(qg, 0.5);
    m.quietAccStd = quantile(qa, 0.5);
  }
  // Spectrum of |f| (Welch: 1 s Hann segments, half overlap, DFT to Nyquist).
  const auto seg = static_cast<std::size_t>(s.rateHz);
  std::vector<double> power(seg / 2 + 1, 0.0);
  for (std::size_t s0 = 0; s0 + seg <= len; s0 += seg / 2) {
    double mu = 0.0;
    for (std::size_t k = 0; k < seg; ++k) mu += acc[s0 + k];
    mu /= static_cast<double>(seg);
    for (std::size_t f = 1; f < power.size(); ++f) {
      double re = 0.0;
      double im = 0.0;
      for (std::size_t k = 0; k < seg; ++k) {
        const double w =
            0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(k) / static_cast<double>(seg));
        const double x = (acc[s0 + k] - mu) * w;
        const double ph = 2.0 * kPi * static_cast<double>(f * k) / static_cast<double>(seg);
        re += x * std::cos(ph);
        im -= x * std::sin(ph);
      }
      power[f] += re * re + im * im;
    }
  }
  const double total = std::accumulate(power.begin(), power.end(), 0.0);
  double cum = 0.0;
  double above = 0.0;
  const double df = s.rateHz / static_cast<double>(seg);
  for (std::size_t f = 1; f < power.size(); ++f) {
    if (cum < 0.5 * total && cum + power[f] >= 0.5 * total)
      m.accMedianHz = static_cast<double>(f) * df;
    cum += power[f];
    if (static_cast<double>(f) * df > 20.0) above += power[f];
  }
  m.accAbove20 = total > 0.0 ? 100.0 * above / total : 0.0;
  return m;
}

struct Walk {
  std::string name;
  std::string file;
  std::string noise;  ///< the closest grade
  bool stairs = false;
  Series real;
};

Series simulated(const Walk& w, const Measures& real, bool realistic) {
  sim::SimConfig c;
  c.rateHz = w.real.rateHz;
  c.seed = 1;
  c.noise = sim::NoiseModel::preset(w.noise);
  const double T = std::clamp(real.stride, 0.8, 1.8);
  const double v = std::clamp(0.37 / (T - 0.72), 0.3, 2.5);  // GaitConfig::forSpeed's T(v)
  if (realistic) {
    c.gait = w.stairs ? sim::GaitConfig::preset("stairs-up") : sim::GaitConfig::forSpeed(v);
  }
  if (!realistic) c.gait.strideTime = T;  // the idealised gait, at the same cadence
  const double speed = c.gait.strideLength / c.gait.strideTime;
  const double seconds = static_cast<double>(w.real.gyr.size()) / w.real.rateHz - 4.0;
  const double leg = std::max(5.0, 0.5 * speed * seconds);
  c.waypoints = {{0.0, 0.0, "start"}, {leg, 0.0, ""}, {0.0, 0.5, "end"}};
  c.route = "calibration";
  return [&] {
    Series s = fromLog(sim::simulate(c).log);
    s.rateHz = c.rateHz;
    return s;
  }();
}

std::string f1(double x, const char* fmt = "%.2f") {
  char b[32];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string testData = FOOTNAV_TEST_DATA;
  std::string shared;  // the walks new in issue 12: in tests/data too now
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--test-data") testData = argv[i + 1];
    if (a == "--shared") shared = argv[i + 1];
  }
  if (shared.empty()) shared = testData;
  std::vector<Walk> walks = {
      {"x-io short (400 Hz)",
       testData + "/xio-gait-tracking/short_walk.csv",
       "consumer",
       false,
       {}},
      {"x-io long (400 Hz)", testData + "/xio-gait-tracking/long_walk.csv", "consumer", false, {}},
      {"UCR left (60 Hz)",
       testData + "/ucr-constrained-zupt-fgo/imuMeasLeft.csv",
       "consumer",
       false,
       {}},
      {"gaitmap 2x20 m left (204.8 Hz)",
       shared + "/madlab-gaitmap-example/imu_sample.csv",
       "consumer",
       false,
       {}},
      {"gaitmap stairs up left (204.8 Hz)",
       shared + "/madlab-gaitmap-example/imu_sample_healthy_stair_up.csv",
       "consumer",
       true,
       {}},
      {"OpenShoe _2 (250 Hz)",
       shared + "/openshoe-microstrain-250hz/Measurement_100521_2/data_inert.txt",
       "industrial",
       false,
       {}},
      {"OpenShoe _44 fast (250 Hz)",
       shared + "/openshoe-microstrain-250hz/Measurement_100521_44/data_inert.txt",
       "industrial",
       false,
       {}},
      {"OpenShoe ADIS (820 Hz)",
       shared + "/openshoe-c-adis-820hz/OpenShoeDataSet.txt",
       "industrial",
       false,
       {}},
  };
  std::printf(
      "| walk | source | rate Hz | stride s | quiet share | quiet run s | |f| p99 / max g | "
      "|w| p99 / max deg/s | quietest |w| deg/s | quietest |f| std m/s^2 | |f| median Hz | "
      "|f| power > 20 Hz %% |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (Walk& w : walks) {
    if (!std::ifstream(w.file)) {
      std::fprintf(stderr, "footnav_simcal: %s not found, skipped\n", w.file.c_str());
      continue;
    }
    if (w.file.find("gaitmap") != std::string::npos) {
      w.real = w.stairs ? gaitmapStairs(w.file) : gaitmapLevel(w.file);
    } else if (w.file.find("microstrain") != std::string::npos) {
      w.real = openshoe250(w.file);
    } else if (w.file.find("adis") != std::string::npos) {
      w.real = openshoe820(w.file);
    } else {
      w.real = fromLog(io::readLog(w.file));
    }
    const Measures real = measure(w.real);
    const Measures simR = measure(simulated(w, real, true));
    const Measures simP = measure(simulated(w, real, false));
    const std::pair<const char*, const Measures*> rows[] = {
        {"real", &real}, {"sim, realistic", &simR}, {"sim, paper gait", &simP}};
    for (const auto& [label, m] : rows) {
      std::printf("| %s | %s | %s | %s | %s | %s | %s / %s | %s / %s | %s | %s | %s | %s |\n",
                  w.name.c_str(), label, f1(m->rate, "%.1f").c_str(), f1(m->stride).c_str(),
                  f1(m->quietShare).c_str(), f1(m->quietRun).c_str(), f1(m->accP99, "%.1f").c_str(),
                  f1(m->accMax, "%.1f").c_str(), f1(m->gyrP99, "%.0f").c_str(),
                  f1(m->gyrMax, "%.0f").c_str(), f1(m->quietGyr, "%.2f").c_str(),
                  f1(m->quietAccStd, "%.3f").c_str(), f1(m->accMedianHz, "%.1f").c_str(),
                  f1(m->accAbove20, "%.1f").c_str());
    }
  }
  return 0;
}
