#include "app/cli/report.hpp"

#include "app/batch_handoff.hpp"

#include "nav/analysis/prefilter.hpp"
#include "nav/attitude/rotation.hpp"
#include "nav/config_json.hpp"
#include "nav/io/file_util.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <future>
#include <span>
#include <stdexcept>
#include <utility>

namespace footnav::cli {
namespace {

std::vector<eval::TrackPoint> trackPoints(const std::vector<io::TrackRow>& rows) {
  std::vector<eval::TrackPoint> pts;
  io::detail::reserveHuge(pts, rows.size());
  for (const auto& r : rows) pts.push_back({r.t, r.p});
  return pts;
}

double round6(double x) { return std::round(x * 1e6) / 1e6; }

nlohmann::json axisJson(const eval::AxisError& a) {
  return {{"min_m", round6(a.min)},
          {"max_m", round6(a.max)},
          {"rmse_m", round6(a.rmse)},
          {"residual_rate_pct", round6(a.residualRatePct)},
          {"confidence_pct", round6(a.confidencePct)}};
}

/// The metrics of one filter's track (cli.md `process`, "filters.<name>").
nlohmann::json filterMetrics(const std::vector<io::TrackRow>& rows, const RunSetup& setup,
                             bool headingAligned) {
  const auto pts = trackPoints(rows);
  nlohmann::json f;
  const Vec3& last = rows.back().p;
  f["final"] = {round6(last.x()), round6(last.y()), round6(last.z())};
  f["distance_m"] = round6(eval::pathLength(pts));
  if (!setup.truth.empty()) {
    const eval::TrackErrors e = eval::errorsAgainstTruth(pts, setup.truth);
    f["error"] = {{"east", axisJson(e.east)},
                  {"north", axisJson(e.north)},
                  {"rmse_2d_m", round6(e.rmse2d)},
                  {"max_2d_m", round6(e.max2d)},
                  {"mean_2d_m", round6(e.mean2d)},
                  {"final_m", round6(e.final)},
                  {"final_pct_distance", round6(e.finalPctDistance)},
                  {"cep50_m", round6(e.cep50)},
                  {"cep95_m", round6(e.cep95)}};
    if (headingAligned) f["aligned"] = "heading@1m";
  } else if (!setup.checkpoints.empty()) {
    const eval::CheckpointErrors e = eval::errorsAgainstCheckpoints(pts, setup.checkpoints);
    nlohmann::json cps = nlohmann::json::array();
    for (double d : e.nearest) cps.push_back(round6(d));
    f["error"] = {{"final_m", round6(e.final)},
                  {"final_pct_distance", round6(e.finalPctDistance)},
                  {"checkpoints_m", cps}};
  }
  return f;
}

}  // namespace

StartPose startPose(const RunSetup& setup, bool logHasMag) {
  StartPose start;
  if (!setup.truth.empty()) {
    start.position = setup.truth.front().p;
  } else if (!setup.checkpoints.empty()) {
    start.position = Vec3(setup.checkpoints.front().x, setup.checkpoints.front().y, 0.0);
  }
  if (setup.headingDeg) {
    start.headingDeg = setup.headingDeg;
  } else if (!logHasMag && !setup.truth.empty() && std::isfinite(setup.truth.front().yawDeg)) {
    start.headingDeg = setup.truth.front().yawDeg;
  }
  return start;
}

RunCollector::RunCollector(const std::array<bool, kEstimatorCount>& filters) : m_filters(filters) {}

RunCollector::RunCollector(const std::array<bool, kEstimatorCount>& filters, const RunSetup& setup)
    : m_filters(filters) {
  if (setup.walls && setup.mapStart) {
    m_map = std::make_unique<map::MapFilter>(setup.walls, setup.mapConfig, *setup.mapStart);
  }
}

namespace {

io::TrackRow mapRow(const map::MapPoint& m, const NavEpoch* e) {
  io::TrackRow r;
  r.t = m.t;
  r.p = Vec3(m.p.x(), m.p.y(), m.z);
  r.rpyDeg = Vec3(0.0, 0.0, m.yaw * kRadToDeg);
  if (e != nullptr) r.zupt = e->detector.stance;
  return r;
}

}  // namespace

void RunCollector::addMap(const NavEpoch& e) {
  m_mapPoints.clear();
  m_map->push(e, m_mapPoints);
  for (const auto& m : m_mapPoints) m_mapRows.push_back(mapRow(m, &e));
}

void RunCollector::add(const NavEpoch& e) {
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    if (!m_filters[i]) continue;
    const EstimatorState& x = e.est[i];
    io::TrackRow r;
    r.t = e.t;
    r.p = x.p;
    r.v = x.v;
    r.rpyDeg = rollPitchYaw(x.q) * kRadToDeg;
    r.zupt = e.detector.stance;
    m_rows[i].push_back(r);
  }
  if (m_keepEpochs) m_epochs.push_back(app::toRecord(e));
  if (e.detector.stance) {
    ++m_stance;
    if (!m_inStance) m_stanceStart = e.t;
    m_inStance = true;
  } else if (m_inStance) {
    m_zupt.emplace_back(m_stanceStart, m_lastT);
    m_inStance = false;
  }
  m_lastT = e.t;
  ++m_count;
  if (m_map) addMap(e);
}

void RunCollector::close(bool smooth) {
  if (m_inStance) m_zupt.emplace_back(m_stanceStart, m_lastT);
  m_inStance = false;
  if (m_map && smooth) {
    m_map->finish();
    const auto points = m_map->smoothedTrack();
    for (std::size_t i = 0; i < points.size() && i < m_mapRows.size(); ++i) {
      const bool zupt = m_mapRows[i].zupt;
      m_mapRows[i] = mapRow(points[i], nullptr);
      m_mapRows[i].zupt = zupt;
    }
  }
}

double RunCollector::stationaryFraction() const {
  return m_count > 0 ? static_cast<double>(m_stance) / static_cast<double>(m_count) : 0.0;
}

RunCollector runLog(const io::WalkLog& log, const RunSetup& setup, RunStats& stats,
                    bool keepEpochs) {
  const auto t0 = std::chrono::steady_clock::now();
  RunCollector run(setup.filters, setup);
  run.keepEpochs(keepEpochs);
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    if (setup.filters[static_cast<std::size_t>(id)])
      io::detail::reserveHuge(run.rows(id), log.samples.size());
  }
  // A recorded walk is denoised whole, offline (the live variant's delay is
  // for streams); the pipeline then runs without its own prefilter.
  PipelineConfig cfg = setup.config;
  const std::vector<ImuSample>* samples = &log.samples;
  std::vector<ImuSample> denoised;
  if (cfg.prefilter.enabled) {
    denoised = log.samples;
    analysis::denoiseSamples(denoised, cfg.prefilter);
    samples = &denoised;
    cfg.prefilter.enabled = false;
  }
  Pipeline pipeline(cfg, startPose(setup, log.hasMag), log.rateHz);
  // Two stages on two threads: this one runs the pipeline, a second turns
  // epochs into track rows (attitude to roll/pitch/yaw, the stance intervals).
  app::BatchHandoff<NavEpoch> rows([&run](const std::vector<NavEpoch>& b) { run.addAll(b); });
  // Blocks of 2048: over each the KF runs on its own thread (Pipeline::push).
  const std::span<const ImuSample> all(*samples);
  constexpr std::size_t kBlock = 2048;
  for (std::size_t i = 0; i < all.size(); i += kBlock) {
    pipeline.push(all.subspan(i, std::min(kBlock, all.size() - i)), rows.buffer());
    rows.handOverIfFull();
  }
  pipeline.finish(rows.buffer());
  rows.close();
  run.close();
  stats.log = log.stats;
  stats.samples = log.samples.size();
  stats.rateHz = log.rateHz;
  stats.durationS = log.samples.empty() ? 0.0 : log.samples.back().t - log.samples.front().t;
  stats.takeFrom(pipeline);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

bool alignHeadingsIfNeeded(RunCollector& run, const RunSetup& setup, bool logHasMag) {
  // cli.md: truth given, but neither a magnetometer nor a yaw column (nor --heading).
  if (setup.truth.empty() || logHasMag || setup.headingDeg ||
      std::isfinite(setup.truth.front().yawDeg)) {
    return false;
  }
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    auto& rows = run.rows(id);
    if (rows.empty()) continue;
    const double angle = eval::headingAlignment(trackPoints(rows), setup.truth);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 centre = rows.front().p;
    for (auto& row : rows) {
      row.p = centre + r * (row.p - centre);
      row.v = r * row.v;
      row.rpyDeg.z() = wrapPi((row.rpyDeg.z() * kDegToRad) + angle) * kRadToDeg;
    }
  }
  return true;
}

nlohmann::json metricsJson(const RunCollector& run, const RunSetup& setup, const RunStats& stats,
                           bool headingAligned) {
  nlohmann::json j;
  j["format"] = "footnav-metrics/1";
  j["log"] = {{"samples", stats.samples},
              {"duration_s", round6(stats.durationS)},
              {"rate_hz", round6(stats.rateHz)},
              {"lost_samples", stats.log.lostSamples},
              {"skipped_rows", stats.log.skippedRows},
              // Beside cli.md's keys: accelerometer samples at the sensor's range
              // (x-IMU3), and what the pipeline changed or clamped.
              {"accel_clipped_samples", stats.log.clippedSamples},
              {"impulses_replaced", stats.impulsesReplaced},
              {"irregular_steps", stats.irregularSteps},
              {"missing_rows", stats.log.missingRows},
              // Gaps never integrated: held until the next stance (Pipeline::counters).
              {"gaps", stats.counters.gaps},
              {"gap_s", round6(stats.counters.gapSeconds)},
              {"longest_gap_s", round6(stats.counters.longestGapSeconds)},
              {"held_s", round6(stats.counters.heldSeconds)}};
  j["zupt"] = {{"intervals", run.zupt().size()},
               {"stationary_fraction", round6(run.stationaryFraction())},
               {"longest_without_stance_s", round6(stats.counters.longestNoStanceSeconds)},
               {"watchdog_actions", stats.counters.watchdogActions}};
  j["alignment"] = {{"seconds", round6(stats.alignment.seconds)},
                    {"heading_deg", round6(stats.alignment.headingDeg)},
                    {"heading_source", stats.alignment.headingSource}};
  // The three filters' metrics are independent: one task each.
  std::vector<std::pair<EstimatorId, std::future<nlohmann::json>>> tasks;
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    if (!setup.filters[static_cast<std::size_t>(id)] || run.rows(id).empty()) continue;
    tasks.emplace_back(id, std::async(std::launch::async, [&run, &setup, id, headingAligned] {
                         return filterMetrics(run.rows(id), setup, headingAligned);
                       }));
  }
  std::future<nlohmann::json> mapTask;
  if (run.hasMap() && !run.mapRows().empty()) {
    mapTask = std::async(std::launch::async, [&run, &setup] {
      nlohmann::json f = filterMetrics(run.mapRows(), setup, false);
      const map::MapFilter& m = *run.mapFilter();
      f["source"] = estimatorName(m.config().source);
      f["particles"] = m.config().particles;
      f["seed"] = m.config().seed;
      f["strides"] = m.stats().strides;
      f["resamplings"] = m.stats().resamplings;
      f["recoveries"] = m.stats().recoveries;
      f["reinitialisations"] = m.stats().reinits;
      f["final_spread_m"] = round6(m.stats().spread);
      f["plan"] = setup.planName;
      f["smoothed"] = true;
      return f;
    });
  }
  nlohmann::json filters = nlohmann::json::object();
  for (auto& [id, task] : tasks) filters[estimatorName(id)] = task.get();
  if (mapTask.valid()) filters["map"] = mapTask.get();
  j["filters"] = filters;
  j["processing"] = {
      {"seconds", round6(stats.seconds)},
      {"samples_per_second",
       stats.seconds > 0.0 ? std::round(static_cast<double>(stats.samples) / stats.seconds) : 0.0}};
  return j;
}

void writeOutputs(const std::string& dir, const RunCollector& run, const RunSetup& setup,
                  bool headingAligned) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(dir + ": cannot create the output folder (" + ec.message() + ")");
  const std::string config = toJson(setup.config).dump();
  // One writer per track file (each formats ~30 MB an hour); errors come back
  // through the futures, the first one thrown after every writer has ended.
  std::vector<std::future<void>> writers;
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    if (!setup.filters[static_cast<std::size_t>(id)]) continue;
    Metadata comments = {{"footnav track", "v1"},
                         {"filter", estimatorName(id)},
                         {"log", setup.logName},
                         {"generator", std::string("footnav-cli ") + FOOTNAV_VERSION},
                         {"config_source", setup.configSource},
                         {"config", config}};
    if (headingAligned) comments.emplace_back("aligned", "heading@1m");
    writers.push_back(std::async(std::launch::async, [&run, &dir, id, comments] {
      io::writeTrackFile(dir + "/track_" + estimatorName(id) + ".csv", run.rows(id), comments);
    }));
  }
  if (run.hasMap()) {
    Metadata comments = {{"footnav track", "v1"},
                         {"filter", "map"},
                         {"log", setup.logName},
                         {"plan", setup.planName},
                         {"generator", std::string("footnav-cli ") + FOOTNAV_VERSION},
                         {"config_source", setup.configSource},
                         {"config", config}};
    writers.push_back(std::async(std::launch::async, [&run, &dir, comments] {
      io::writeTrackFile(dir + "/track_map.csv", run.mapRows(), comments);
    }));
  }
  std::exception_ptr failed;
  for (auto& w : writers) {
    try {
      w.get();
    } catch (...) {
      if (!failed) failed = std::current_exception();
    }
  }
  if (failed) std::rethrow_exception(failed);
  const std::string zpath = dir + "/zupt.csv";
  std::FILE* f = std::fopen(zpath.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(zpath + ": cannot write");
  std::fprintf(f, "t0,t1\n");
  for (const auto& [a, b] : run.zupt()) std::fprintf(f, "%.6f,%.6f\n", a, b);
  if (std::fclose(f) != 0) throw std::runtime_error(zpath + ": write failed");
}

void printMetricsTable(const nlohmann::json& m) {
  const auto& log = m["log"];
  std::printf("log: %lld samples, %.2f s at %.1f Hz, %lld lost, %lld rows skipped\n",
              log["samples"].get<long long>(), log["duration_s"].get<double>(),
              log["rate_hz"].get<double>(), log["lost_samples"].get<long long>(),
              log["skipped_rows"].get<long long>());
  if (log.value("accel_clipped_samples", 0LL) > 0) {
    std::printf(
        "log: %lld samples with the accelerometer at its range (clipped impacts: expect "
        "drift)\n",
        log["accel_clipped_samples"].get<long long>());
  }
  std::printf(
      "zupt: %lld stationary intervals, %.1f %% of samples stationary, longest without "
      "stance %.2f s, watchdog acted %lld times\n",
      m["zupt"]["intervals"].get<long long>(),
      100.0 * m["zupt"]["stationary_fraction"].get<double>(),
      m["zupt"]["longest_without_stance_s"].get<double>(),
      m["zupt"]["watchdog_actions"].get<long long>());
  if (log["gaps"].get<long long>() > 0) {
    std::printf(
        "gaps: %lld in the data (%.2f s, longest %.2f s), never integrated: held %.2f s "
        "until the next stance\n",
        log["gaps"].get<long long>(), log["gap_s"].get<double>(),
        log["longest_gap_s"].get<double>(), log["held_s"].get<double>());
  }
  std::printf("heading: %.2f deg from %s\n\n", m["alignment"]["heading_deg"].get<double>(),
              m["alignment"]["heading_source"].get<std::string>().c_str());
  bool table = false;  // the Table 4 header only above rows that fill it
  for (const char* name : {"ins", "kf", "oekf", "map"}) {
    table = table || (m["filters"].contains(name) && m["filters"][name].contains("error") &&
                      m["filters"][name]["error"].contains("east"));
  }
  if (table) {
    std::printf("%-5s %10s %10s %10s %10s %10s %10s %9s %9s %9s\n", "", "E min", "E max", "E RMSE",
                "N min", "N max", "N RMSE", "2D RMSE", "final", "dist");
  }
  for (const char* name : {"ins", "kf", "oekf", "map"}) {
    if (!m["filters"].contains(name)) continue;
    const auto& f = m["filters"][name];
    if (f.contains("error") && f["error"].contains("east")) {
      const auto& e = f["error"];
      std::printf("%-5s %10.4f %10.4f %10.4f %10.4f %10.4f %10.4f %9.4f %9.4f %9.2f\n", name,
                  e["east"]["min_m"].get<double>(), e["east"]["max_m"].get<double>(),
                  e["east"]["rmse_m"].get<double>(), e["north"]["min_m"].get<double>(),
                  e["north"]["max_m"].get<double>(), e["north"]["rmse_m"].get<double>(),
                  e["rmse_2d_m"].get<double>(), e["final_m"].get<double>(),
                  f["distance_m"].get<double>());
    } else if (f.contains("error")) {
      std::printf("%-5s final error %.4f m (%.2f %% of %.2f m)\n", name,
                  f["error"]["final_m"].get<double>(),
                  f["error"]["final_pct_distance"].get<double>(), f["distance_m"].get<double>());
    } else {
      const auto& p = f["final"];
      std::printf("%-5s final position (%.3f, %.3f, %.3f) m after %.2f m\n", name,
                  p[0].get<double>(), p[1].get<double>(), p[2].get<double>(),
                  f["distance_m"].get<double>());
    }
  }
  bool residual = false;
  for (const char* name : {"ins", "kf", "oekf", "map"}) {
    if (!m["filters"].contains(name) || !m["filters"][name].contains("error") ||
        !m["filters"][name]["error"].contains("east"))
      continue;
    if (!residual) {
      std::printf("\n%-5s %14s %14s %14s %14s\n", "", "E residual %", "E confidence %",
                  "N residual %", "N confidence %");
      residual = true;
    }
    const auto& e = m["filters"][name]["error"];
    std::printf(
        "%-5s %14.4f %14.4f %14.4f %14.4f\n", name, e["east"]["residual_rate_pct"].get<double>(),
        e["east"]["confidence_pct"].get<double>(), e["north"]["residual_rate_pct"].get<double>(),
        e["north"]["confidence_pct"].get<double>());
  }
  if (m["filters"].contains("map")) {
    const auto& f = m["filters"]["map"];
    std::printf("\nmap: %lld particles, %lld strides, %lld resamplings, %lld re-initialisations\n",
                f["particles"].get<long long>(), f["strides"].get<long long>(),
                f["resamplings"].get<long long>(), f["reinitialisations"].get<long long>());
  }
  std::printf("\nprocessed in %.3f s\n", m["processing"]["seconds"].get<double>());
}

}  // namespace footnav::cli
