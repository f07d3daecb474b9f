#include "app/export/walk_export.hpp"

#include <QCoreApplication>

#include <cmath>

namespace footnav::app {
namespace {

class WalkExportText {
  Q_DECLARE_TR_FUNCTIONS(WalkExportText)
};

double round6(double x) { return std::round(x * 1e6) / 1e6; }

nlohmann::json axisJson(const AxisMetrics& a) {
  return {{"min_m", round6(a.minM)},
          {"max_m", round6(a.maxM)},
          {"rmse_m", round6(a.rmseM)},
          {"residual_rate_pct", round6(a.residualPct)},
          {"confidence_pct", round6(a.confidencePct)}};
}

}  // namespace

nlohmann::json metricsFromRun(const Walk& walk, const Run& run) {
  const RunSummary summary = run.summary();
  const std::size_t n = run.epochs.size();
  nlohmann::json j;
  j["format"] = "footnav-metrics/1";
  const ReceiverCounters counters = walk.counters();
  j["log"] = {{"samples", walk.samples.size()},
              {"duration_s", round6(walk.duration())},
              {"rate_hz", round6(walk.rateHz)},
              {"lost_samples", counters.lostSamples}};
  std::size_t stance = 0;
  for (std::size_t i = 0; i < n; ++i) stance += run.epochs[i].has(kFlagStance) ? 1 : 0;
  j["zupt"] = {{"intervals", run.stances.size()},
               {"stationary_fraction", n > 0 ? round6(static_cast<double>(stance) / n) : 0.0}};
  const Alignment a = run.alignment();
  j["alignment"] = {{"seconds", round6(a.seconds)},
                    {"heading_deg", round6(a.headingDeg)},
                    {"heading_source", a.headingSource}};
  nlohmann::json filters = nlohmann::json::object();
  if (n > 0) {
    const EpochRec& last = run.epochs[n - 1];
    for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
      const auto i = static_cast<std::size_t>(id);
      const EstimatorMetrics& m = summary.est[i];
      nlohmann::json f;
      f["final"] = {round6(last.est[i].p[0]), round6(last.est[i].p[1]), round6(last.est[i].p[2])};
      f["distance_m"] = round6(m.distanceM);
      if (m.valid && summary.reference == QLatin1String("truth")) {
        f["error"] = {
            {"east", axisJson(m.east)},       {"north", axisJson(m.north)},
            {"rmse_2d_m", round6(m.rmse2dM)}, {"max_2d_m", round6(m.max2dM)},
            {"final_m", round6(m.finalM)},    {"final_pct_distance", round6(m.finalPctDistance)},
            {"cep50_m", round6(m.cep50M)},    {"cep95_m", round6(m.cep95M)}};
        if (!summary.aligned.isEmpty()) f["aligned"] = summary.aligned.toStdString();
      } else if (m.valid && summary.reference == QLatin1String("checkpoints")) {
        nlohmann::json cps = nlohmann::json::array();
        for (double d : m.checkpointDistM) cps.push_back(round6(d));
        f["error"] = {{"final_m", round6(m.finalM)},
                      {"final_pct_distance", round6(m.finalPctDistance)},
                      {"checkpoints_m", cps}};
      }
      filters[estimatorName(id)] = f;
    }
  }
  j["filters"] = filters;
  return j;
}

WalkExportData exportDataFromWalk(const Walk& walk, const QString& configSource) {
  WalkExportData d;
  d.logName = walk.name();
  d.meta = walk.meta;
  d.truth = walk.truth;
  d.checkpoints = walk.checkpoints;
  d.configSource = configSource;
  const ReceiverCounters c = walk.counters();
  if (walk.origin() == Walk::Origin::Live || c.bytes > 0) {
    d.counters = {{WalkExportText::tr("bytes received"), c.bytes},
                  {WalkExportText::tr("frames ok"), c.framesOk},
                  {WalkExportText::tr("CRC errors"), c.crcErrors},
                  {WalkExportText::tr("lost samples"), c.lostSamples},
                  {WalkExportText::tr("rejected samples"), c.rejectedSamples},
                  {WalkExportText::tr("bad text lines"), c.badTextLines},
                  {WalkExportText::tr("bytes skipped"), c.bytesSkipped}};
  }
  const std::shared_ptr<Run> run = walk.run();
  if (!run) return d;
  d.config = run->config();
  d.aligned = run->summary().aligned;
  const std::size_t n = run->epochs.size();
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    const auto i = static_cast<std::size_t>(id);
    ExportTrack t{id, {}};
    t.rows.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const EpochRec& e = run->epochs[k];
      io::TrackRow r;
      r.t = e.t;
      r.p = Vec3(e.est[i].p[0], e.est[i].p[1], e.est[i].p[2]);
      r.v = e.est[i].velocity();
      r.rpyDeg = Vec3(e.est[i].rpyDeg[0], e.est[i].rpyDeg[1], e.est[i].rpyDeg[2]);
      r.zupt = e.has(kFlagStance);
      t.rows.push_back(r);
    }
    if (!t.rows.empty()) d.tracks.push_back(std::move(t));
  }
  d.metrics = metricsFromRun(walk, *run);
  return d;
}

}  // namespace footnav::app
