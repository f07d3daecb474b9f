#include "ui/derived_series.hpp"

#include "nav/analysis/prefilter.hpp"
#include "ui/figures/paper_figures.hpp"

#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace footnav::ui {

DerivedSeries::DerivedSeries(Compute compute, QObject* parent)
    : QObject(parent), m_compute(std::move(compute)) {
  connect(&m_watcher, &QFutureWatcher<Result>::finished, this, [this] {
    Result r = m_watcher.result();
    m_store = std::move(r.store);
    m_error = r.error;
    emit ready();
  });
}

DerivedSeries::~DerivedSeries() { m_watcher.waitForFinished(); }

void DerivedSeries::setEnabled(bool on) {
  m_enabled = on;
  if (!on) {
    m_walk = m_run = nullptr;  // a later switch-on recomputes
    m_samples = 0;
  }
}

void DerivedSeries::update(const ViewState& st) {
  if (!m_enabled || !st.walk || !st.run || st.samples == 0 || m_watcher.isRunning()) return;
  const bool same = st.walk.get() == m_walk && st.run.get() == m_run;
  // A live walk grows: recompute when a fifth more has come (the whole walk is denoised
  // again, as offline; a few hundred ms for an hour).
  if (same && (st.samples == m_samples || st.samples < m_samples + m_samples / 5 + 1)) return;
  m_walk = st.walk.get();
  m_run = st.run.get();
  m_samples = st.samples;
  m_watcher.setFuture(QtConcurrent::run(
      [walk = st.walk, cfg = st.run->config(), n = st.samples, compute = m_compute] {
        std::vector<ImuSample> samples;
        samples.reserve(n);
        for (std::size_t i = 0; i < n; ++i) samples.push_back(app::toSample(walk->samples[i]));
        Result r{std::make_shared<DerivedStore>(), {}};
        try {
          compute(samples, cfg, *r.store, r.error);
        } catch (const std::exception& e) {
          r.error = QString::fromUtf8(e.what());
        }
        return r;
      }));
}

void DerivedSeries::denoise(const std::vector<ImuSample>& samples, const PipelineConfig& cfg,
                            DerivedStore& out, QString& error) {
  std::vector<ImuSample> dn = samples;
  try {
    analysis::denoiseSamples(dn, cfg.prefilter);  // the prefilter's own settings
  } catch (const std::exception& e) {
    error = QString::fromUtf8(e.what());
    return;
  }
  for (const ImuSample& s : dn) {
    DerivedRec r;
    r.t = s.t;
    for (int k = 0; k < 3; ++k) {
      r.a[static_cast<std::size_t>(k)] = static_cast<float>(s.acc[k]);
      r.b[static_cast<std::size_t>(k)] = static_cast<float>(s.gyr[k]);
    }
    out.append(r);
  }
}

void DerivedSeries::rawAttitude(const std::vector<ImuSample>& samples, const PipelineConfig& cfg,
                                DerivedStore& out, QString& /*error*/) {
  for (const ImuSample& s : samples) {
    const Vec3 rpy = figures::measuredRollPitchYawDeg(s, cfg.alignment);
    DerivedRec r;
    r.t = s.t;
    r.a = {static_cast<float>(rpy.x()), static_cast<float>(rpy.y()), static_cast<float>(rpy.z())};
    out.append(r);
  }
}

}  // namespace footnav::ui
