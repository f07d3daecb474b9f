// IMU error model of the simulator (simulator.hpp NoiseModel): turn-on bias,
// first-order Gauss-Markov bias instability, bias random walk and white noise,
// then quantization and saturation. Internal to nav/sim.
#pragma once

#include "nav/sim/random.hpp"
#include "nav/sim/simulator.hpp"

namespace footnav::sim {

class ImuErrorModel {
 public:
  /// Draws the turn-on biases and the initial (stationary) Gauss-Markov state
  /// from `rng`, the scale factors, misalignments and g-sensitivity from `calib`
  /// (its own stream, so those terms off leave the noise draws as they were).
  ImuErrorModel(const NoiseModel& model, double rateHz, Rng& rng, Rng& calib);

  /// Adds the current errors to one sample's readings, then steps the bias
  /// processes: gyr = Mg gyr + G acc, acc = Ma acc, then biases and noise.
  void addErrors(Vec3& acc, Vec3& gyr, Rng& rng);

 private:
  struct Axis3 {
    Vec3 turnOn = Vec3::Zero();
    Vec3 markov = Vec3::Zero();
    Vec3 walk = Vec3::Zero();
    double whiteStd = 0.0;
    double markovStd = 0.0;    ///< stationary std
    double markovDrive = 0.0;  ///< std of the per-sample driving noise
    double walkStep = 0.0;     ///< std of the per-sample random-walk increment
  };

  [[nodiscard]] static Axis3 makeAxis(double density, double instability, double randomWalk,
                                      double turnOn, double rateHz, double phi, Rng& rng);
  void step(Axis3& ax, Vec3& reading, Rng& rng) const;

  bool m_enabled = false;
  bool m_hasMatrices = false;
  Mat3 m_accM = Mat3::Identity();  ///< scale factor and misalignment
  Mat3 m_gyrM = Mat3::Identity();
  Mat3 m_gyrG = Mat3::Zero();  ///< g-sensitivity, rad/s per m/s^2
  double m_phi = 1.0;          ///< Gauss-Markov decay per sample, exp(-dt / T_c)
  Axis3 m_acc;
  Axis3 m_gyr;
};

/// Rounds to the quantum (if > 0) and clamps to +-range (if > 0), per axis.
[[nodiscard]] Vec3 quantizeAndSaturate(const Vec3& x, double quantum, double range);

}  // namespace footnav::sim
