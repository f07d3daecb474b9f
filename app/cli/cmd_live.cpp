// footnav-cli live: the pipeline as samples arrive from a foot module, and at
// the end what `process` would write and print (cli.md "record and live").
#include "app/cli/common.hpp"
#include "app/cli/report.hpp"
#include "app/link/capture_run.hpp"
#include "nav/config_json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace footnav::cli {
namespace {

/// Samples kept back until the rate is known (announced, or from their spacing).
constexpr std::size_t kRateProbeSamples = 32;

/// Feeds the pipeline sample by sample; creates it once the rate is known.
class LiveRun {
 public:
  explicit LiveRun(const RunSetup& setup) : m_setup(setup), m_run(setup.filters) {}

  void add(std::span<const ImuSample> batch, double announcedRateHz) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const ImuSample& s : batch) {
      if (!m_pipeline) {
        m_held.push_back(s);
        if (announcedRateHz <= 0 && m_held.size() < kRateProbeSamples) continue;
        start(announcedRateHz);
        continue;
      }
      push(s);
    }
    m_busy += std::chrono::steady_clock::now() - t0;
  }

  void finish(double announcedRateHz) {
    if (!m_pipeline && !m_held.empty()) start(announcedRateHz);
    if (!m_pipeline) return;
    m_pipeline->finish(m_epochs);
    m_run.addAll(m_epochs);
    m_epochs.clear();
    m_run.close();
  }

  [[nodiscard]] RunCollector& collector() { return m_run; }
  [[nodiscard]] const Pipeline* pipeline() const { return m_pipeline.get(); }
  [[nodiscard]] double rateHz() const { return m_rateHz; }
  [[nodiscard]] bool hasMag() const { return m_hasMag; }
  [[nodiscard]] std::size_t samples() const { return m_samples; }
  [[nodiscard]] double firstT() const { return m_firstT; }
  [[nodiscard]] double lastT() const { return m_lastT; }
  [[nodiscard]] double busySeconds() const { return m_busy.count(); }

 private:
  void start(double announcedRateHz) {
    m_rateHz = announcedRateHz > 0 ? announcedRateHz : medianRate();
    m_hasMag = m_held.front().hasMag();
    m_pipeline = std::make_unique<Pipeline>(m_setup.config, startPose(m_setup, m_hasMag), m_rateHz);
    for (const ImuSample& h : m_held) push(h);
    m_held.clear();
  }

  [[nodiscard]] double medianRate() const {
    std::vector<double> dt;
    for (std::size_t i = 1; i < m_held.size(); ++i) dt.push_back(m_held[i].t - m_held[i - 1].t);
    if (dt.empty()) return 100.0;
    std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
    const double d = dt[dt.size() / 2];
    return d > 0 ? 1.0 / d : 100.0;
  }

  void push(const ImuSample& s) {
    if (m_samples == 0) m_firstT = s.t;
    m_lastT = s.t;
    ++m_samples;
    m_pipeline->push(s, m_epochs);
    m_run.addAll(m_epochs);
    m_epochs.clear();
  }

  const RunSetup& m_setup;
  RunCollector m_run;
  std::unique_ptr<Pipeline> m_pipeline;
  std::vector<ImuSample> m_held;
  std::vector<NavEpoch> m_epochs;
  double m_rateHz = 0.0;
  bool m_hasMag = false;
  std::size_t m_samples = 0;
  double m_firstT = 0.0;
  double m_lastT = 0.0;
  std::chrono::duration<double> m_busy{0};
};

int run(const QStringList& args) {
  QCommandLineParser p;
  const link::CaptureCliOptions linkOpts;
  const QCommandLineOption out("out", "Write DIR/track_<filter>.csv and DIR/zupt.csv at the end.",
                               "DIR");
  const QCommandLineOption json("json", "Print the footnav-metrics/1 JSON object at the end.");
  const QCommandLineOption config("config", "Parameters (the JSON the window's settings save).",
                                  "JSON");
  const QCommandLineOption filters("filters", "Filters to run: any of ins,kf,oekf.", "LIST",
                                   "ins,kf,oekf");
  const QCommandLineOption heading("heading", "Starting heading in degrees.", "DEG");
  const QCommandLineOption log("log", "Also record the samples to this walk log.", "LOG");
  linkOpts.addTo(p);
  p.addOptions({out, json, config, filters, heading, log});
  if (auto rc = parseArgs(p, args, "Run INS, KF and OEKF live on a foot module's stream."))
    return *rc;
  const QString cmd = QStringLiteral("live");
  link::CaptureOptions o;
  o.command = cmd;
  if (const QString e = linkOpts.read(p, o); !e.isEmpty()) return usageError(cmd, e);
  if (p.isSet(log)) o.logPath = p.value(log);

  RunSetup setup;
  setup.logName = o.port.toStdString();
  if (const QString e = parseFilterList(p.value(filters), setup.filters); !e.isEmpty())
    return usageError(cmd, e);
  if (p.isSet(heading)) {
    if (const QString e = parseHeading(p.value(heading), setup.headingDeg); !e.isEmpty())
      return usageError(cmd, e);
  }
  if (p.isSet(config)) {
    try {
      setup.config = loadConfigFile(p.value(config).toStdString());
      setup.configSource = p.value(config).toStdString();
    } catch (const std::exception& e) {
      return inputError(cmd, e.what());
    }
  }

  LiveRun live(setup);
  const link::CaptureResult r =
      link::runCapture(o, [&](std::span<const ImuSample> batch, const io::StreamDecoder& decoder) {
        live.add(batch, decoder.announcedRateHz());
      });
  live.finish(r.rateHz);
  link::printCaptureSummary(cmd, r);
  std::fprintf(
      stderr,
      "footnav-cli live: the pipeline took %.3f s of CPU-bound work for %.1f s of stream.\n",
      live.busySeconds(), live.lastT() - live.firstT());
  if (link::captureFailedOnDevice(r) && live.samples() == 0) return kExitDevice;
  if (live.pipeline() == nullptr) {
    std::fprintf(stderr, "footnav-cli live: no samples arrived; nothing to report.\n");
    return link::captureFailedOnDevice(r) ? kExitDevice : kExitOk;
  }

  RunStats stats;
  stats.samples = live.samples();
  stats.rateHz = live.rateHz();
  stats.durationS = live.lastT() - live.firstT();
  stats.log.rows = live.samples();
  stats.log.lostSamples = r.counters.lostSamples;
  stats.log.clippedSamples = r.counters.clippedSamples;
  stats.takeFrom(*live.pipeline());
  stats.seconds = live.busySeconds();
  const bool aligned = alignHeadingsIfNeeded(live.collector(), setup, live.hasMag());
  nlohmann::json metrics = metricsJson(live.collector(), setup, stats, aligned);
  metrics["link"] = {{"bytes", r.counters.bytes},
                     {"frames_ok", r.counters.framesOk},
                     {"crc_errors", r.counters.crcErrors},
                     {"bytes_skipped", r.counters.bytesSkipped},
                     {"unknown_frames", r.counters.unknownFrames},
                     {"rejected_samples", r.counters.rejectedSamples},
                     {"lost_samples", r.counters.lostSamples},
                     {"bad_text_lines", r.counters.badTextLines},
                     {"accel_clipped_samples", r.counters.clippedSamples}};
  if (r.xImu3) {  // x-imu3-protocol.md section 6's counters, and what the device said
    const io::ximu3::Counters& x = *r.xImu3;
    nlohmann::json device = nlohmann::json::object();
    for (const auto& [k, v] : r.deviceInfo) device[k] = v;
    nlohmann::json problems = nlohmann::json::array();
    for (const QString& s : r.xImu3Problems) problems.push_back(s.toStdString());
    metrics["link"]["x_imu3"] = {{"frames", x.frames},
                                 {"inertial", x.inertial},
                                 {"magnetometer", x.magnetometer},
                                 {"other_known", x.otherKnown},
                                 {"commands", x.commands},
                                 {"bad_json", x.badJson},
                                 {"unknown_id", x.unknownId},
                                 {"bad_length", x.badLength},
                                 {"bad_escape", x.badEscape},
                                 {"ascii_parse_error", x.asciiParseError},
                                 {"overrun", x.overrun},
                                 {"lost_magnetometer", x.lostMagnetometer},
                                 {"time_discontinuities", x.timeDiscontinuities},
                                 {"clipped_samples", x.clippedSamples},
                                 {"peak_accel_g", x.peakAccG},
                                 {"device", device},
                                 {"problems", problems}};
  }
  if (p.isSet(out)) {
    try {
      writeOutputs(p.value(out).toStdString(), live.collector(), setup, aligned);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "footnav-cli live: %s\n", e.what());
      return kExitBadInput;
    }
  }
  if (p.isSet(json)) {
    std::printf("%s\n", metrics.dump(2).c_str());
  } else {
    printMetricsTable(metrics);  // what `process` prints (cli.md)
  }
  return link::captureFailedOnDevice(r) ? kExitDevice : kExitOk;
}

const Registrar kRegistrar("live", "Run INS, KF and OEKF live on a foot module's stream.", run);

}  // namespace
}  // namespace footnav::cli
