#include "app/run_host.hpp"

#include "app/batch_handoff.hpp"
#include "app/map_stage.hpp"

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

namespace footnav::app {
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

std::function<void(std::size_t, std::size_t, std::vector<ImuSample>&)> storeFetch(
    const Walk& walk) {
  return [&walk](std::size_t from, std::size_t to, std::vector<ImuSample>& out) {
    for (std::size_t k = from; k < to; ++k) out.push_back(toSample(walk.samples[k]));
  };
}

RunSetup runSetupFor(const Walk& walk, const PipelineConfig& cfg) {
  RunSetup s;
  s.config = cfg;
  s.truth = walk.truth;
  s.checkpoints = walk.checkpoints;
  s.logName = walk.source.empty() ? walk.name().toStdString() : walk.source;
  s.configSource = toJson(cfg) == toJson(PipelineConfig{}) ? "defaults" : "settings";
  return s;
}

double nominalRateHz(double announcedHz, std::span<const ImuSample> samples) {
  if (announcedHz > 0.0) return announcedHz;
  const double median = io::medianRateHz(samples);  // the readers' own guess
  return median > 0.0 ? median : 100.0;
}

bool needsHeadingAlignment(const RunSetup& setup, bool hasMag) {
  return !setup.truth.empty() && !hasMag && !setup.headingDeg &&
         !std::isfinite(setup.truth.front().yawDeg);
}

// ----------------------------------------------------------- HeadingAligner

namespace {
constexpr double kAlignMetres = 1.0;  // cli.md "heading@1m"
}

HeadingAligner::HeadingAligner(bool enabled, const std::vector<TruthPoint>* truth)
    : m_enabled(enabled && truth != nullptr && !truth->empty()),
      m_truth(truth),
      m_decided(!m_enabled) {}

void HeadingAligner::push(const NavEpoch& e, std::vector<NavEpoch>& out) {
  if (m_decided) {
    out.push_back(e);
    if (m_enabled) rotate(out.back());
    return;
  }
  bool all = true;
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    const Vec3& p = e.est[i].p;
    if (!m_start[i]) m_start[i] = p;
    if (!m_firstMetre[i] && (p - *m_start[i]).head<2>().norm() >= kAlignMetres) {
      m_firstMetre[i] = p - *m_start[i];
    }
    all = all && m_firstMetre[i].has_value();
  }
  m_held.push_back(e);
  if (all || e.t - m_held.front().t > kHoldSeconds) {
    decide();
    for (NavEpoch& h : m_held) {
      rotate(h);
      out.push_back(std::move(h));
    }
    m_held.clear();
    m_held.shrink_to_fit();
  }
}

void HeadingAligner::finish(std::vector<NavEpoch>& out) {
  if (m_decided) return;
  decide();
  for (NavEpoch& h : m_held) {
    rotate(h);
    out.push_back(std::move(h));
  }
  m_held.clear();
}

void HeadingAligner::decide() {
  m_decided = true;
  const Vec3 t0 = m_truth->front().p;
  Eigen::Vector2d dTruth = Eigen::Vector2d::Zero();
  for (const TruthPoint& p : *m_truth) {
    if ((p.p - t0).head<2>().norm() >= kAlignMetres) {
      dTruth = (p.p - t0).head<2>();
      break;
    }
  }
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    m_angle[i] = 0.0;
    if (dTruth.isZero() || !m_firstMetre[i]) continue;
    m_angle[i] =
        std::atan2(dTruth.y(), dTruth.x()) - std::atan2(m_firstMetre[i]->y(), m_firstMetre[i]->x());
  }
}

void HeadingAligner::rotate(NavEpoch& e) const {
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    if (m_angle[i] == 0.0 || !m_start[i]) continue;
    const Eigen::AngleAxisd turn(m_angle[i], Vec3::UnitZ());
    const Eigen::Matrix3d r = turn.toRotationMatrix();
    EstimatorState& x = e.est[i];
    x.p = *m_start[i] + r * (x.p - *m_start[i]);
    x.v = r * x.v;
    x.q = (Quat(turn) * x.q).normalized();
  }
}

// ------------------------------------------------------------------ RunHost

RunHost::RunHost(RunSetup setup, Sink sink)
    : m_setup(std::move(setup)), m_sink(std::move(sink)), m_aligner(false, nullptr) {}

RunHost::~RunHost() = default;

void RunHost::begin(double rateHz, bool hasMag) {
  m_rateHz = rateHz;
  m_start = startPose(m_setup, hasMag);
  m_aligner = HeadingAligner(needsHeadingAlignment(m_setup, hasMag), &m_setup.truth);
}

void RunHost::deliver(std::vector<NavEpoch>& epochs) {
  m_aligned.clear();
  m_aligner.push(epochs, m_aligned);
  epochs.clear();
  if (!m_aligned.empty()) m_sink(m_aligned);
}

void RunHost::tally(std::span<const ImuSample> samples) {
  if (samples.empty()) return;
  if (m_samples == 0) m_firstT = samples.front().t;
  m_lastT = samples.back().t;
  m_samples += samples.size();
}

bool RunHost::runRecorded(std::span<const ImuSample> samples, double rateHz, bool hasMag,
                          const Progress& progress) {
  return runRecorded(
      samples.size(),
      [samples](std::size_t from, std::size_t to, std::vector<ImuSample>& out) {
        out.insert(out.end(), samples.begin() + static_cast<std::ptrdiff_t>(from),
                   samples.begin() + static_cast<std::ptrdiff_t>(to));
      },
      rateHz, hasMag, progress);
}

bool RunHost::runRecorded(std::size_t count, const Fetch& fetch, double rateHz, bool hasMag,
                          const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  constexpr std::size_t kBlock = 2048;
  std::vector<ImuSample> block;
  block.reserve(kBlock);
  if (!(rateHz > 0.0)) {
    fetch(0, std::min<std::size_t>(count, 4096), block);
    rateHz = nominalRateHz(0.0, block);
    block.clear();
  }
  begin(rateHz, hasMag);
  // A recorded walk is denoised whole, offline; the pipeline then runs
  // without its own (live) prefilter.
  PipelineConfig cfg = m_setup.config;
  std::vector<ImuSample> denoised;
  if (cfg.prefilter.enabled) {
    denoised.reserve(count);
    fetch(0, count, denoised);
    analysis::denoiseSamples(denoised, cfg.prefilter);
    cfg.prefilter.enabled = false;
  }
  m_pipeline = std::make_unique<Pipeline>(cfg, m_start, m_rateHz);
  bool done = true;
  {
    // Two stages on two threads: this one runs the pipeline (over each block
    // the KF on a third, Pipeline::push), the consumer aligns the epochs and
    // hands them to the sink.
    BatchHandoff<NavEpoch> out([this](const std::vector<NavEpoch>& b) {
      std::vector<NavEpoch> aligned;
      m_aligner.push(b, aligned);
      if (!aligned.empty()) m_sink(aligned);
    });
    for (std::size_t i = 0; i < count; i += kBlock) {
      if (progress && !progress(i, count)) {
        done = false;
        break;
      }
      const std::size_t end = std::min(count, i + kBlock);
      std::span<const ImuSample> samples;
      if (!denoised.empty()) {
        samples = std::span<const ImuSample>(denoised).subspan(i, end - i);
      } else {
        block.clear();
        fetch(i, end, block);
        samples = block;
      }
      m_pipeline->push(samples, out.buffer());
      tally(samples);
      out.handOverIfFull();
    }
    if (done) m_pipeline->finish(out.buffer());
    out.close();
  }
  if (done) {
    m_aligned.clear();
    m_aligner.finish(m_aligned);
    if (!m_aligned.empty()) m_sink(m_aligned);
    m_finished = true;
  }
  m_busySeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return done;
}

void RunHost::push(std::span<const ImuSample> samples, double announcedRateHz) {
  if (samples.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  if (!m_pipeline) {
    m_held.insert(m_held.end(), samples.begin(), samples.end());
    if (announcedRateHz <= 0.0 && m_held.size() < kRateProbeSamples) return;
    begin(nominalRateHz(announcedRateHz, m_held), m_held.front().hasMag());
    m_pipeline = std::make_unique<Pipeline>(m_setup.config, m_start, m_rateHz);
    samples = m_held;
  }
  m_pipeline->push(samples, m_epochs);
  tally(samples);
  m_held.clear();
  deliver(m_epochs);
  m_busySeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void RunHost::pushStored(std::size_t count, const Fetch& fetch, double announcedRateHz) {
  std::vector<ImuSample> block;
  constexpr std::size_t kBlock = 2048;
  for (std::size_t i = 0; i < count; i += kBlock) {
    block.clear();
    fetch(i, std::min(count, i + kBlock), block);
    push(block, announcedRateHz);
  }
}

void RunHost::finish(double announcedRateHz) {
  if (m_finished) return;
  m_finished = true;
  if (!m_pipeline && !m_held.empty()) {
    begin(nominalRateHz(announcedRateHz, m_held), m_held.front().hasMag());
    m_pipeline = std::make_unique<Pipeline>(m_setup.config, m_start, m_rateHz);
    m_pipeline->push(std::span<const ImuSample>(m_held), m_epochs);
    tally(m_held);
    m_held.clear();
  }
  if (!m_pipeline) return;
  m_pipeline->finish(m_epochs);
  deliver(m_epochs);
  m_aligned.clear();
  m_aligner.finish(m_aligned);
  if (!m_aligned.empty()) m_sink(m_aligned);
}

RunCounters RunHost::counters() const {
  return m_pipeline ? m_pipeline->counters() : RunCounters{};
}

Alignment RunHost::alignment() const { return m_pipeline ? m_pipeline->alignment() : Alignment{}; }

RunStats RunHost::stats() const {
  RunStats s;
  if (m_pipeline) s.takeFrom(*m_pipeline);
  s.samples = m_samples;
  s.rateHz = m_rateHz;
  s.durationS = m_samples > 0 ? m_lastT - m_firstT : 0.0;
  s.seconds = m_busySeconds;
  s.headingAligned = m_aligner.applied();
  return s;
}

RunCollector runLog(const io::WalkLog& log, const RunSetup& setup, RunStats& stats,
                    bool keepEpochs) {
  RunCollector run(setup.filters, setup);
  run.keepEpochs(keepEpochs);
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    if (setup.filters[static_cast<std::size_t>(id)])
      io::detail::reserveHuge(run.rows(id), log.samples.size());
  }
  RunHost host(setup, [&run](const std::vector<NavEpoch>& b) { run.addAll(b); });
  (void)host.runRecorded(log.samples, log.rateHz, log.hasMag);
  run.close();
  stats = host.stats();
  stats.log = log.stats;
  stats.rateHz = log.rateHz > 0.0 ? log.rateHz : host.rateHz();
  return run;
}

nlohmann::json metricsJson(const RunCollector& run, const RunSetup& setup, const RunStats& stats) {
  const bool headingAligned = stats.headingAligned;
  nlohmann::json j;
  j["format"] = "footnav-metrics/1";
  j["log"] = {{"samples", stats.samples},
              {"duration_s", round6(stats.durationS)},
              {"rate_hz", round6(stats.rateHz)},
              {"lost_samples", stats.log.lostSamples},
              {"skipped_rows", stats.log.skippedRows},
              // A byte stream read as a file: records its receiver could not use.
              {"damaged_records", stats.log.streamDamaged},
              // Beside cli.md's keys: accelerometer samples at the sensor's range
              // (x-IMU3), and what the pipeline changed or clamped.
              {"accel_clipped_samples", stats.log.clippedSamples},
              {"impulses_replaced", stats.impulsesReplaced},
              {"irregular_steps", stats.irregularSteps},
              {"missing_rows", stats.log.missingRows},
              // t jumps with seq running on, read as one period (LogStats::clockJumps).
              {"clock_jumps", stats.log.clockJumps},
              // Gaps never integrated: held until the next stance (Pipeline::counters).
              {"gaps", stats.counters.gaps},
              {"gap_s", round6(stats.counters.gapSeconds)},
              {"longest_gap_s", round6(stats.counters.longestGapSeconds)},
              {"held_s", round6(stats.counters.heldSeconds)}};
  j["zupt"] = {{"intervals", run.zupt().size()},
               {"stationary_fraction", round6(run.stationaryFraction())},
               {"longest_without_stance_s", round6(stats.counters.longestNoStanceSeconds)},
               {"watchdog_actions", stats.counters.watchdogActions}};
  // Headings taken back after the gate refused every one (MagAidingConfig::recoverySeconds).
  j["heading_recoveries"] = {
      {"kf", stats.counters.headingRecoveries[static_cast<std::size_t>(EstimatorId::Kf)]},
      {"oekf", stats.counters.headingRecoveries[static_cast<std::size_t>(EstimatorId::Oekf)]}};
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

Metadata trackComments(const std::string& logName, const std::string& filter,
                       const PipelineConfig& config, const std::string& configSource,
                       bool headingAligned, const std::string& plan) {
  Metadata c = {{"footnav track", "v1"}, {"filter", filter}, {"log", logName}};
  if (filter == "map") c.emplace_back("plan", plan);
  c.emplace_back("generator", std::string("footnav ") + FOOTNAV_VERSION);
  c.emplace_back("config_source", configSource);
  c.emplace_back("config", toJson(config).dump());
  if (headingAligned) c.emplace_back("aligned", "heading@1m");
  return c;
}

Metadata trackComments(const RunSetup& setup, const std::string& filter, bool headingAligned) {
  return trackComments(setup.logName, filter, setup.config, setup.configSource, headingAligned,
                       setup.planName);
}

std::optional<map::MapStart> mapStartFromTruth(const std::vector<TruthPoint>& truth) {
  if (truth.empty() || !std::isfinite(truth.front().yawDeg)) return std::nullopt;
  return map::MapStart{truth.front().p.head<2>(), truth.front().yawDeg};
}

WalkRun runWalkAgain(const Walk& walk, const MapSetup* map) {
  WalkRun out;
  const std::shared_ptr<Run> current = walk.run();
  if (!current) return out;
  out.setup = runSetupFor(walk, current->config());
  if (map != nullptr && map->enabled()) {
    out.setup.mapStart = map->start ? map->start : mapStartFromTruth(walk.truth);
    if (out.setup.mapStart) {
      out.setup.walls = map->walls;
      out.setup.mapConfig = map->config;
      out.setup.planName = map->planName;
    }
  }
  out.run = std::make_unique<RunCollector>(out.setup.filters, out.setup);
  RunCollector& run = *out.run;
  RunHost host(out.setup, [&run](const std::vector<NavEpoch>& b) { run.addAll(b); });
  const std::size_t n = walk.samples.size();
  const auto fetch = storeFetch(walk);
  if (walk.origin() == Walk::Origin::File) {
    (void)host.runRecorded(n, fetch, walk.rateHz, walk.hasMag);
  } else {
    host.pushStored(n, fetch, walk.rateHz);
    host.finish(walk.rateHz);
  }
  run.close();
  out.stats = host.stats();
  out.stats.log = walk.logStats;
  out.stats.log.lostSamples = std::max<std::size_t>(
      out.stats.log.lostSamples, static_cast<std::size_t>(walk.counters().lostSamples));
  if (walk.rateHz > 0.0) out.stats.rateHz = walk.rateHz;
  return out;
}

void writeOutputs(const std::string& dir, const RunCollector& run, const RunSetup& setup,
                  bool headingAligned) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(dir + ": cannot create the output folder (" + ec.message() + ")");
  // One writer per track file (each formats ~30 MB an hour); errors come back
  // through the futures, the first one thrown after every writer has ended.
  std::vector<std::future<void>> writers;
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    if (!setup.filters[static_cast<std::size_t>(id)]) continue;
    writers.push_back(std::async(
        std::launch::async,
        [&run, &dir, id, comments = trackComments(setup, estimatorName(id), headingAligned)] {
          io::writeTrackFile(dir + "/track_" + estimatorName(id) + ".csv", run.rows(id), comments);
        }));
  }
  if (run.hasMap()) {
    writers.push_back(
        std::async(std::launch::async, [&run, &dir, comments = trackComments(setup, "map", false)] {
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

}  // namespace footnav::app
