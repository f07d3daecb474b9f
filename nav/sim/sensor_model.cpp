#include "nav/sim/sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::sim {
namespace {

Vec3 normal3(Rng& rng, double std) { return Vec3(rng.normal(), rng.normal(), rng.normal()) * std; }

/// I + diag(scale) + off-diagonal misalignment terms.
Mat3 sensorMatrix(double scale, double misalignment, Rng& rng) {
  Mat3 m = Mat3::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double std = i == j ? scale : misalignment;
      if (std > 0.0) m(i, j) += rng.normal() * std;
    }
  }
  return m;
}

}  // namespace

ImuErrorModel::Axis3 ImuErrorModel::makeAxis(double density, double instability, double randomWalk,
                                             double turnOn, double rateHz, double phi, Rng& rng) {
  Axis3 ax;
  ax.whiteStd = density * std::sqrt(rateHz);  // discrete white noise of a one-sided density
  ax.markovStd = instability;
  ax.markovDrive = instability * std::sqrt(std::max(0.0, 1.0 - phi * phi));
  ax.walkStep = randomWalk / std::sqrt(rateHz);
  if (turnOn > 0.0) ax.turnOn = normal3(rng, turnOn);
  if (instability > 0.0) ax.markov = normal3(rng, instability);  // start stationary
  return ax;
}

ImuErrorModel::ImuErrorModel(const NoiseModel& m, double rateHz, Rng& rng, Rng& calib)
    : m_enabled(m.enabled) {
  if (!m_enabled) return;
  m_hasMatrices = m.accScaleFactor > 0.0 || m.accMisalignment > 0.0 || m.gyrScaleFactor > 0.0 ||
                  m.gyrMisalignment > 0.0 || m.gyrGSensitivity > 0.0;
  if (m_hasMatrices) {
    m_accM = sensorMatrix(m.accScaleFactor, m.accMisalignment, calib);
    m_gyrM = sensorMatrix(m.gyrScaleFactor, m.gyrMisalignment, calib);
    if (m.gyrGSensitivity > 0.0) {
      for (int i = 0; i < 9; ++i) m_gyrG(i / 3, i % 3) = calib.normal() * m.gyrGSensitivity;
    }
  }
  m_phi = m.biasCorrelationTime > 0.0 ? std::exp(-1.0 / (rateHz * m.biasCorrelationTime)) : 0.0;
  m_acc = makeAxis(m.accNoiseDensity, m.accBiasInstability, m.accRandomWalk, m.accTurnOnBias,
                   rateHz, m_phi, rng);
  m_gyr = makeAxis(m.gyrNoiseDensity, m.gyrBiasInstability, m.gyrRandomWalk, m.gyrTurnOnBias,
                   rateHz, m_phi, rng);
}

void ImuErrorModel::step(Axis3& ax, Vec3& reading, Rng& rng) const {
  reading += ax.turnOn + ax.markov + ax.walk;
  if (ax.whiteStd > 0.0) reading += normal3(rng, ax.whiteStd);
  if (ax.markovStd > 0.0) ax.markov = m_phi * ax.markov + normal3(rng, ax.markovDrive);
  if (ax.walkStep > 0.0) ax.walk += normal3(rng, ax.walkStep);
}

void ImuErrorModel::addErrors(Vec3& acc, Vec3& gyr, Rng& rng) {
  if (!m_enabled) return;
  if (m_hasMatrices) {
    gyr = m_gyrM * gyr + m_gyrG * acc;
    acc = m_accM * acc;
  }
  step(m_acc, acc, rng);
  step(m_gyr, gyr, rng);
}

Vec3 quantizeAndSaturate(const Vec3& x, double quantum, double range) {
  Vec3 y = x;
  for (int i = 0; i < 3; ++i) {
    if (quantum > 0.0) y[i] = std::round(y[i] / quantum) * quantum;
    if (range > 0.0) y[i] = std::clamp(y[i], -range, range);
  }
  return y;
}

}  // namespace footnav::sim
