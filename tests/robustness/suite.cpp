#include "suite.hpp"

#include "nav/eval/metrics.hpp"
#include "nav/io/log_io.hpp"
#include "nav/sim/random.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace footnav::robustness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Random streams of the suite's own choices (the simulator has its own).
enum : std::uint64_t { kRouteStream = 1001, kGaitStream, kDesignStream };

const std::vector<Factor> kFactors{
    {"gait", {"slow", "normal", "fast", "run", "stairs", "turns"}},
    {"imu",
     {"paper", "paper-nomag", "industrial", "industrial-nomag", "consumer", "consumer-nomag"}},
    {"rate", {"60", "100", "200", "400", "1000"}},
    {"fault", {"none", "spikes", "slips", "skids", "saturation", "jitter", "gaps", "mixed"}},
};

bool known(const std::string& factor, const std::string& level) {
  for (const Factor& f : kFactors) {
    if (f.name == factor)
      return std::find(f.levels.begin(), f.levels.end(), level) != f.levels.end();
  }
  return false;
}

/// A polyline of `length` metres: legs of [legMin, legMax] m, turning by
/// [turnMin, turnMax] deg left or right at each corner.
std::vector<Checkpoint> route(sim::Rng& rng, double length, double legMin, double legMax,
                              double turnMin, double turnMax) {
  std::vector<Checkpoint> pts{{0.0, 0.0, "start"}};
  double heading = rng.uniform(-kPi, kPi);
  double done = 0.0;
  while (done < length - 1e-6) {
    const double leg = std::min(rng.uniform(legMin, legMax), std::max(1.0, length - done));
    pts.push_back(
        {pts.back().x + leg * std::cos(heading), pts.back().y + leg * std::sin(heading), ""});
    done += leg;
    const double turn = rng.uniform(turnMin, turnMax) * kDegToRad;
    heading += rng.uniform() < 0.5 ? turn : -turn;
  }
  pts.back().label = "end";
  return pts;
}

/// The fault spec of a class at a rate (jitter scales with the sample period).
std::string faultSpec(const std::string& fault, double rateHz) {
  if (fault == "none") return "";
  if (fault == "spikes") {
    return "spikes=10,spike_len=3,spike_any=1,spike_acc_min=5,spike_acc=30,spike_gyr_min=1,"
           "spike_gyr=5";
  }
  if (fault == "slips") return "slips=4,slip_m=0.06";
  if (fault == "skids") return "skids=4";
  if (fault == "saturation") return "clip_g=6,clip_dps=500";
  if (fault == "jitter") {
    const double us = 0.3e6 / rateHz;  // 0.3 sample periods std (clipped at 0.45)
    return "jitter=" + std::to_string(static_cast<int>(us)) + ",lost=20";
  }
  if (fault == "gaps") return "gaps=2,gap_s=3,gap_min_s=1,gap_kind=mixed";
  if (fault == "mixed") {
    return "spikes=4,spike_len=3,spike_any=1,spike_acc_min=5,spike_acc=30,spike_gyr_min=1,"
           "spike_gyr=5,slips=2,slip_m=0.06,skids=2,gaps=1,gap_s=3,gap_kind=mixed,lost=10,jitter=" +
           std::to_string(static_cast<int>(0.1e6 / rateHz));
  }
  throw std::invalid_argument("robustness: unknown fault class \"" + fault + "\"");
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  // nearest rank
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

double finiteOrInf(double x) { return std::isfinite(x) ? x : kInf; }

double ratio(double a, double b) {
  if (!std::isfinite(a)) return kInf;
  if (!std::isfinite(b)) return 0.0;
  return b > 0.0 ? a / b : kInf;
}

std::string num(double x, int digits = 3) {
  if (std::isinf(x)) return "inf";
  if (std::isnan(x)) return "-";
  char buf[64];
  const double ax = std::abs(x);
  if (ax >= 1000.0) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
  } else if (ax >= 100.0) {
    std::snprintf(buf, sizeof buf, "%.1f", x);
  } else {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  }
  return buf;
}

std::string cell(const Stat& s) {
  return num(s.median) + " / " + num(s.p95) + " / " + num(s.worst);
}

struct Row {
  std::string label;
  std::vector<const WalkResult*> walks;
};

std::string tableRow(const Row& row) {
  std::vector<double> rm[kEstimatorCount];
  std::vector<double> fp[kEstimatorCount];
  std::vector<double> oi;
  std::vector<double> ok;
  int kfWorse = 0;
  int oekfWorse = 0;
  for (const WalkResult* w : row.walks) {
    for (std::size_t i = 0; i < kEstimatorCount; ++i) {
      rm[i].push_back(w->rmse[i]);
      fp[i].push_back(w->finalPct[i]);
    }
    oi.push_back(ratio(w->rmse[2], w->rmse[0]));
    ok.push_back(ratio(w->rmse[2], w->rmse[1]));
    kfWorse += w->rmse[1] > w->rmse[0] ? 1 : 0;
    oekfWorse += w->rmse[2] > w->rmse[0] ? 1 : 0;
  }
  std::string s = "| " + row.label + " | " + std::to_string(row.walks.size());
  for (auto& v : rm) s += " | " + cell(statOf(v));
  for (auto& v : fp) s += " | " + cell(statOf(v));
  s += " | " + cell(statOf(oi)) + " | " + cell(statOf(ok));
  s += " | " + std::to_string(kfWorse) + " | " + std::to_string(oekfWorse) + " |\n";
  return s;
}

const char* kHeader =
    "| class | walks | INS 2D RMSE m | KF 2D RMSE m | OEKF 2D RMSE m | INS final % | KF final % | "
    "OEKF final % | OEKF/INS | OEKF/KF | KF>INS | OEKF>INS |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|\n";

}  // namespace

const std::vector<Factor>& factors() { return kFactors; }

const std::string& WalkSpec::level(const std::string& factor) const {
  if (factor == "gait") return gait;
  if (factor == "imu") return imu;
  if (factor == "rate") return rate;
  return fault;
}

const std::string& WalkResult::level(const std::string& factor) const {
  if (factor == "gait") return gait;
  if (factor == "imu") return imu;
  if (factor == "rate") return rate;
  return fault;
}

WalkSpec makeWalk(int seed, const std::string& gait, const std::string& imu,
                  const std::string& rate, const std::string& fault) {
  if (!known("gait", gait) || !known("imu", imu) || !known("rate", rate) ||
      !known("fault", fault)) {
    throw std::invalid_argument("robustness: unknown class " + gait + "/" + imu + "/" + rate + "/" +
                                fault);
  }
  WalkSpec w;
  w.seed = seed;
  w.gait = gait;
  w.imu = imu;
  w.rate = rate;
  w.fault = fault;
  sim::SimConfig& c = w.sim;
  c.seed = static_cast<std::uint64_t>(seed);
  c.rateHz = std::stod(rate);
  c.stillSeconds = 2.0;
  const auto seedU = static_cast<std::uint64_t>(seed);
  sim::Rng g(seedU, kGaitStream);
  sim::Rng r(seedU, kRouteStream);
  const double walkSeconds = g.uniform(60.0, 100.0);
  double speed = 1.3;
  if (gait == "slow") speed = g.uniform(0.5, 0.8);
  if (gait == "normal" || gait == "run") speed = g.uniform(1.0, 1.5);
  if (gait == "fast") speed = g.uniform(1.6, 2.0);
  if (gait == "turns") speed = g.uniform(0.9, 1.4);
  if (gait == "stairs") {
    c.gait = sim::GaitConfig::preset((seed / 2) % 2 == 0 ? "stairs-up" : "stairs-down");
    speed = c.gait.strideLength / c.gait.strideTime;
  } else {
    c.gait = sim::GaitConfig::forSpeed(speed);
    c.gait.running = gait == "run";
    if (c.gait.running) c.gait.shockG = 10.0;
  }
  // Everybody walks a little differently, and straps the IMU on a little differently.
  c.gait.strideLength *= g.uniform(0.92, 1.08);
  c.gait.mountRollDeg = g.uniform(-5.0, 5.0);
  c.gait.mountPitchDeg = g.uniform(-5.0, 5.0);
  double length = speed * walkSeconds;
  if (gait == "run") length *= 1.5;  // the middle third runs at ~3 m/s
  if (gait == "turns") {
    c.gait.turnInPlaceSeconds = (seed / 2) % 3 == 0 ? 1.0 : 0.0;
    c.waypoints = route(r, length, 2.0, 5.0, 90.0, 180.0);
  } else if (gait == "stairs") {
    c.waypoints = route(r, length, 4.0, 6.0, 180.0, 180.0);  // a switchback staircase
  } else {
    c.waypoints = route(r, length, 6.0, 15.0, 45.0, 120.0);
  }
  c.route = "robustness";
  const bool mag = imu.find("-nomag") == std::string::npos;
  c.magnetometer = mag;
  c.noise = sim::NoiseModel::preset(imu.substr(0, imu.find('-')));
  if (imu.rfind("paper", 0) == 0) {
    // The paper's noise with a modern part's ranges: its +-450 deg/s would
    // clip every fast swing, and saturation is a fault class of its own.
    c.noise.accRange = 16.0 * kStandardGravity;
    c.noise.gyrRange = 2000.0 * kDegToRad;
  }
  c.faults = sim::FaultConfig::parse(faultSpec(fault, c.rateHz));
  c.fullTruth = false;
  return w;
}

std::vector<WalkSpec> design(int walks) {
  std::vector<WalkSpec> out;
  if (walks <= 0) return out;
  // For each half and factor, levels j % L over that half's walks, shuffled.
  std::vector<std::array<std::size_t, 4>> levels(static_cast<std::size_t>(walks));
  for (int half = 0; half < 2; ++half) {
    std::vector<std::size_t> idx;  // walks of this half (seed = i + 1)
    for (int i = 0; i < walks; ++i) {
      if ((i + 1) % 2 == half) idx.push_back(static_cast<std::size_t>(i));
    }
    for (std::size_t f = 0; f < kFactors.size(); ++f) {
      const std::size_t L = kFactors[f].levels.size();
      std::vector<std::size_t> lv(idx.size());
      for (std::size_t j = 0; j < lv.size(); ++j) lv[j] = j % L;
      sim::Rng rng(static_cast<std::uint64_t>(f + 1),
                   kDesignStream + static_cast<std::uint64_t>(half));
      for (std::size_t j = lv.size(); j > 1; --j) {
        std::swap(lv[j - 1], lv[static_cast<std::size_t>(rng.below(j))]);
      }
      for (std::size_t j = 0; j < idx.size(); ++j) levels[idx[j]][f] = lv[j];
    }
  }
  for (int i = 0; i < walks; ++i) {
    const auto& l = levels[static_cast<std::size_t>(i)];
    out.push_back(makeWalk(i + 1, kFactors[0].levels[l[0]], kFactors[1].levels[l[1]],
                           kFactors[2].levels[l[2]], kFactors[3].levels[l[3]]));
  }
  return out;
}

WalkResult runWalk(const WalkSpec& spec, const PipelineConfig& cfg) {
  sim::SimResult r = sim::simulate(spec.sim);
  // As the footnav log reader reads the log written from it: a clock jump
  // with seq running on is read as one period. The truth followed the
  // log's clock across the jump, so it moves back with it.
  std::vector<double> rawT;
  rawT.reserve(r.log.samples.size());
  for (const ImuSample& s : r.log.samples) rawT.push_back(s.t);
  io::foldClockJumps(r.log);
  if (r.log.stats.clockJumps > 0) {
    for (TruthPoint& tp : r.truth) {
      const auto it = std::upper_bound(rawT.begin(), rawT.end(), tp.t);
      if (it == rawT.begin()) continue;
      const auto i = static_cast<std::size_t>(it - rawT.begin()) - 1;
      tp.t -= rawT[i] - r.log.samples[i].t;
    }
  }
  WalkResult w;
  w.seed = spec.seed;
  w.gait = spec.gait;
  w.imu = spec.imu;
  w.rate = spec.rate;
  w.fault = spec.fault;
  w.seconds = r.truth.empty() ? 0.0 : r.truth.back().t - r.truth.front().t;
  w.distance = eval::pathLength(r.truth);

  StartPose start;
  start.position = r.truth.front().p;
  if (!r.log.hasMag) start.headingDeg = r.truth.front().yawDeg;
  Pipeline p(cfg, start, r.log.rateHz);
  p.setParallel(false);  // the suite runs walks in parallel instead
  std::array<std::vector<eval::TrackPoint>, kEstimatorCount> tracks;
  std::vector<NavEpoch> out;
  std::size_t stance = 0;
  std::size_t epochs = 0;
  double lastStance = -1.0;
  double longest = 0.0;
  const double walkStart = spec.sim.stillSeconds;
  const double walkEnd = w.seconds - spec.sim.stillSeconds;
  auto take = [&] {
    for (const NavEpoch& e : out) {
      for (std::size_t i = 0; i < kEstimatorCount; ++i) tracks[i].push_back({e.t, e.est[i].p});
      ++epochs;
      if (e.detector.stance) {
        ++stance;
        if (lastStance >= 0.0 && e.t > walkStart && e.t < walkEnd) {
          longest = std::max(longest, e.t - lastStance);
        }
        lastStance = e.t;
      }
    }
    out.clear();
  };
  // As footnav-cli process --skip-bad-rows and the window read a log: a row
  // with a non-finite value is skipped (and counted).
  for (const ImuSample& s : r.log.samples) {
    if (!s.acc.allFinite() || !s.gyr.allFinite() || (s.hasMag() && !s.mag.allFinite())) {
      ++w.nanRows;
      continue;
    }
    p.push(s, out);
    ++w.samples;
    take();
  }
  p.finish(out);
  take();
  w.longestNoStance = longest;
  w.stanceShare = epochs > 0 ? static_cast<double>(stance) / static_cast<double>(epochs) : 0.0;
  double flat = 0.0;
  for (const auto& [t0, t1] : r.stanceIntervals) flat += std::max(0.0, t1 - t0);
  w.trueFlatShare = w.seconds > 0.0 ? flat / w.seconds : 0.0;
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    bool finite = !tracks[i].empty();
    for (const eval::TrackPoint& tp : tracks[i]) finite = finite && tp.p.allFinite();
    if (!finite) {
      w.rmse[i] = w.finalPct[i] = w.distRatio[i] = kInf;
      continue;
    }
    const eval::TrackErrors e = eval::errorsAgainstTruth(tracks[i], r.truth);
    w.rmse[i] = finiteOrInf(e.rmse2d);
    w.finalPct[i] = finiteOrInf(e.finalPctDistance);
    w.distRatio[i] =
        w.distance > 0.0 ? finiteOrInf(eval::pathLength(tracks[i]) / w.distance) : kInf;
  }
  return w;
}

std::vector<WalkResult> runAll(const std::vector<WalkSpec>& walks, const PipelineConfig& cfg,
                               int threads) {
  std::vector<WalkResult> results(walks.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < walks.size(); i = next++) results[i] = runWalk(walks[i], cfg);
  };
  const int n = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return results;
}

Stat statOf(std::vector<double> v) {
  Stat s;
  if (v.empty()) {
    s.median = s.p95 = s.worst = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  for (double& x : v) x = finiteOrInf(x);
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.p95 = quantile(v, 0.95);
  s.worst = v.back();
  return s;
}

std::string markdown(const std::vector<WalkResult>& results, const std::string& title) {
  std::ostringstream o;
  o << "### " << title << "\n\n";
  o << "Each cell: median / p95 / worst over the class's walks. 2D RMSE against the truth; "
       "final error as % of the distance walked; KF>INS and OEKF>INS count walks whose 2D "
       "RMSE is larger than the INS's. inf: the track went non-finite.\n\n";
  o << kHeader;
  Row all{"**all**", {}};
  for (const WalkResult& w : results) all.walks.push_back(&w);
  o << tableRow(all);
  for (const Factor& f : kFactors) {
    o << "| *" << f.name << "* | | | | | | | | | | | |\n";
    for (const std::string& level : f.levels) {
      Row row{level, {}};
      for (const WalkResult& w : results) {
        if (w.level(f.name) == level) row.walks.push_back(&w);
      }
      if (!row.walks.empty()) o << tableRow(row);
    }
  }
  // The walks that need a look first: worst OEKF/INS, then worst OEKF RMSE.
  std::vector<const WalkResult*> worst;
  for (const WalkResult& w : results) worst.push_back(&w);
  std::sort(worst.begin(), worst.end(), [](const WalkResult* a, const WalkResult* b) {
    const double ra = ratio(a->rmse[2], a->rmse[0]);
    const double rb = ratio(b->rmse[2], b->rmse[0]);
    return ra != rb ? ra > rb : a->seed < b->seed;
  });
  worst.resize(std::min<std::size_t>(worst.size(), 12));
  o << "\nWorst walks by OEKF/INS (reproduce one with `footnav_robustness --dump SEED DIR`):\n\n"
       "| seed | gait | imu | rate | fault | dist m | INS | KF | OEKF m | OEKF/INS | OEKF dist "
       "ratio | stance share (true flat) | longest without stance s |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const WalkResult* w : worst) {
    o << "| " << w->seed << " | " << w->gait << " | " << w->imu << " | " << w->rate << " | "
      << w->fault << " | " << num(w->distance) << " | " << num(w->rmse[0]) << " | "
      << num(w->rmse[1]) << " | " << num(w->rmse[2]) << " | " << num(ratio(w->rmse[2], w->rmse[0]))
      << " | " << num(w->distRatio[2]) << " | " << num(w->stanceShare, 2) << " ("
      << num(w->trueFlatShare, 2) << ") | " << num(w->longestNoStance) << " |\n";
  }
  return o.str();
}

std::string csv(const std::vector<WalkResult>& results) {
  std::ostringstream o;
  o << "seed,half,gait,imu,rate,fault,seconds,distance_m,samples,nan_rows,ins_rmse_m,kf_rmse_m,"
       "oekf_rmse_m,ins_final_pct,kf_final_pct,oekf_final_pct,ins_dist_ratio,kf_dist_ratio,"
       "oekf_dist_ratio,stance_share,true_flat_share,longest_no_stance_s\n";
  for (const WalkResult& w : results) {
    o << w.seed << ',' << (w.seed % 2 == 0 ? "tune" : "report") << ',' << w.gait << ',' << w.imu
      << ',' << w.rate << ',' << w.fault << ',' << w.seconds << ',' << w.distance << ','
      << w.samples << ',' << w.nanRows;
    for (double x : w.rmse) o << ',' << x;
    for (double x : w.finalPct) o << ',' << x;
    for (double x : w.distRatio) o << ',' << x;
    o << ',' << w.stanceShare << ',' << w.trueFlatShare << ',' << w.longestNoStance << '\n';
  }
  return o.str();
}

std::string json(const std::vector<WalkResult>& results, const std::string& title) {
  auto jnum = [](double x) -> nlohmann::json {
    if (std::isfinite(x)) return x;
    return nullptr;  // JSON has no inf: null = the track went non-finite
  };
  auto jstat = [&](const std::vector<double>& v) {
    const Stat s = statOf(v);
    return nlohmann::json{
        {"median", jnum(s.median)}, {"p95", jnum(s.p95)}, {"worst", jnum(s.worst)}};
  };
  nlohmann::json j;
  j["format"] = "footnav-robustness/1";
  j["title"] = title;
  nlohmann::json classes = nlohmann::json::object();
  auto summarise = [&](const std::vector<const WalkResult*>& ws) {
    nlohmann::json c;
    c["walks"] = ws.size();
    const char* names[] = {"ins", "kf", "oekf"};
    std::vector<double> oi;
    std::vector<double> ok;
    int kfWorse = 0;
    int oekfWorse = 0;
    for (std::size_t i = 0; i < kEstimatorCount; ++i) {
      std::vector<double> rm;
      std::vector<double> fp;
      for (const WalkResult* w : ws) {
        rm.push_back(w->rmse[i]);
        fp.push_back(w->finalPct[i]);
      }
      c[std::string(names[i]) + "_rmse_m"] = jstat(rm);
      c[std::string(names[i]) + "_final_pct"] = jstat(fp);
    }
    for (const WalkResult* w : ws) {
      oi.push_back(ratio(w->rmse[2], w->rmse[0]));
      ok.push_back(ratio(w->rmse[2], w->rmse[1]));
      kfWorse += w->rmse[1] > w->rmse[0] ? 1 : 0;
      oekfWorse += w->rmse[2] > w->rmse[0] ? 1 : 0;
    }
    c["oekf_over_ins"] = jstat(oi);
    c["oekf_over_kf"] = jstat(ok);
    c["kf_worse_than_ins"] = kfWorse;
    c["oekf_worse_than_ins"] = oekfWorse;
    return c;
  };
  std::vector<const WalkResult*> all;
  for (const WalkResult& w : results) all.push_back(&w);
  classes["all"] = summarise(all);
  for (const Factor& f : kFactors) {
    for (const std::string& level : f.levels) {
      std::vector<const WalkResult*> ws;
      for (const WalkResult& w : results) {
        if (w.level(f.name) == level) ws.push_back(&w);
      }
      if (!ws.empty()) classes[f.name + "=" + level] = summarise(ws);
    }
  }
  j["classes"] = classes;
  nlohmann::json walks = nlohmann::json::array();
  for (const WalkResult& w : results) {
    walks.push_back({{"seed", w.seed},
                     {"gait", w.gait},
                     {"imu", w.imu},
                     {"rate", w.rate},
                     {"fault", w.fault},
                     {"distance_m", w.distance},
                     {"rmse_m", {jnum(w.rmse[0]), jnum(w.rmse[1]), jnum(w.rmse[2])}},
                     {"final_pct", {jnum(w.finalPct[0]), jnum(w.finalPct[1]), jnum(w.finalPct[2])}},
                     {"longest_no_stance_s", w.longestNoStance}});
  }
  j["walks"] = walks;
  return j.dump(1);
}

}  // namespace footnav::robustness
