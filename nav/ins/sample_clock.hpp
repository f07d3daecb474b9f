#pragma once

#include <algorithm>
#include <cmath>

namespace footnav {

/// The sensor's sampling clock behind jittered time stamps (PipelineConfig::
/// regularClock, docs/decisions.md "A regular sensor clock").
///
/// An IMU samples on its own crystal; the time stamps a log carries are often
/// the host's (USB, Bluetooth, a serial reader's arrival time) and jitter by
/// a good part of a period around the instants the samples were taken.
/// Integrating with the stamps' differences adds a velocity error of |a| x
/// the jitter at every step (at 60 Hz, 0.3 periods and 20 m/s^2 in swing:
/// 0.1 m/s a sample, about a metre a second). The clock instead counts whole
/// periods: a step is m = round((t - c) / T) >= 1 periods from the clock's
/// last instant c, so a lost sample is still two periods, and the clock's
/// phase follows the stamps' mean, so jitter is left out.
/// Gaps (longer than PipelineConfig::gapSeconds) are found from the stamps
/// themselves, before the clock; after one the clock restarts at the stamp.
class SampleClock {
 public:
  /// `periodS`: the nominal period (the log's median step, which is the
  /// crystal's own). `gain`: share of the residual the clock's phase follows
  /// per step.
  explicit SampleClock(double periodS = 0.01, double gain = 0.01)
      : m_period(periodS), m_gain(gain), m_meanStep(periodS) {}

  /// Restart at stamp t (the first sample, or the first after a gap).
  void restart(double t) {
    m_c = t;
    m_last = t;
    m_steps = 0;
    m_started = true;
  }

  /// The step to sample stamped t, s. Stamps that do not increase give 0.
  double step(double t) {
    if (!m_started) {
      restart(t);
      return 0.0;
    }
    // A nominal period the stamps do not bear out (a rate guessed from too
    // few samples, a module that changed rate) is not imposed: the stamps'
    // own steps are taken while their mean is more than 25 % off.
    const double raw = t - m_last;
    if (!(raw > 0.0)) return 0.0;
    m_last = t;
    m_meanStep += kMeanGain * (raw - m_meanStep);
    if (std::abs(m_meanStep - m_period) > 0.25 * m_period) {
      m_c = t;
      return raw;
    }
    const double r = t - m_c;
    if (!(r > 0.0)) return 0.0;
    const double m = std::max(1.0, std::round(r / m_period));
    const double e = r - m * m_period;  // this stamp's jitter less the clock's phase error
    // A stamp near the middle between two counts (jitter near half a period
    // on top of a lost sample, or a clock that is not regular) is not
    // rounded either way: its own step is taken, as without the clock, and
    // the phase follows it. A count off by one would cost a whole period.
    if (e > kAmbiguous * m_period || (m > 1.0 && e < -kAmbiguous * m_period)) {
      m_c = t;
      return r;
    }
    // The phase follows the stamps' mean: a running mean over the first
    // 1 / gain steps (the first stamp is as jittered as any), then gain.
    ++m_steps;
    const double a = std::max(m_gain, 1.0 / static_cast<double>(m_steps + 1));
    const double dt = m * m_period + a * e;
    m_c += dt;
    return dt;
  }

 private:
  static constexpr double kAmbiguous = 0.4;  ///< periods from a whole count
  static constexpr double kMeanGain = 0.01;  ///< of the stamps' mean step
  double m_period;
  double m_gain;
  double m_c = 0.0;
  double m_last = 0.0;
  double m_meanStep;
  long m_steps = 0;
  bool m_started = false;
};

}  // namespace footnav
