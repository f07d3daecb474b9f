#include "nav/config_json.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace footnav {

NLOHMANN_JSON_SERIALIZE_ENUM(DetectorType, {{DetectorType::MultiCondition, "multi-condition"},
                                            {DetectorType::Shoe, "shoe"}})

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(AlignmentConfig, maxSeconds, minSeconds, motionGyro,
                                                gyroBias, declinationDeg, quietSigma, quietFloor,
                                                quietGuardSeconds)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(FusionConfig, kp, ki, integralMax, accGate,
                                                gyroGate, stanceOnly, useMagnetometer, magWeight)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(DetectorConfig, type, accMin, accMax,
                                                varianceWindow, accVarMax, gyroMax, medianWindow,
                                                minStance, shoeWindow, shoeSigmaAcc, shoeSigmaGyro,
                                                shoeGamma, adaptive, adaptWindow, adaptQuietSeconds,
                                                adaptGain, adaptMax, watchdog, watchdogStrides,
                                                watchdogBoost, watchdogMax, gaitGyro)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(ProcessNoise, accNoise, gyroNoise, accBiasWalk,
                                                gyroBiasWalk)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(InitialUncertainty, position, velocity, attitudeDeg,
                                                accBias, gyroBiasDeg)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(KfConfig, noise, initial, sigmaZupt,
                                                headingConsider, positionHold, sigmaPositionHold,
                                                zaru, sigmaZaru, zaruGyroMax, zaruHz,
                                                innovationClip)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(OekfConfig, sageHusa, b, rMin, rMax,
                                                skipFirstUpdates, outlierTest, inflateNoise, kappa,
                                                divergenceTest, lambda, rho, beta, muMax,
                                                fadeVelocityOnly, trustOnDivergence, slideTest,
                                                slideOnsetSeconds, slideSigma, slideMaxSeconds,
                                                slideAcc, slideRefractorySeconds)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(MagAidingConfig, enabled, sigmaDeg, fieldTolerance,
                                                dipToleranceDeg, innovationGateDeg,
                                                minStanceSeconds)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PrefilterConfig, enabled, wavelet, level, threshold,
                                                soft, scaling, blockSeconds)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(ImpulseConfig, enabled, stillAcc, stillGyro, acc,
                                                gyro)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PipelineConfig, gravity, alignment, fusion,
                                                detector, kf, oekf, magAiding, prefilter, impulse,
                                                dtMinFactor, dtMaxFactor, maxStepSeconds,
                                                gapSeconds, gapSpeedSigma, gapYawRateSigma)

namespace {
/// Every key of `given` must exist in `known` (the defaults), recursively.
void checkKeys(const nlohmann::json& given, const nlohmann::json& known, const std::string& path) {
  if (!given.is_object()) return;
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string key = path.empty() ? it.key() : path + "." + it.key();
    if (!known.contains(it.key())) {
      throw std::invalid_argument("config: unknown key '" + key + "'");
    }
    const auto& k = known.at(it.key());
    if (k.is_object() && !it.value().is_object()) {
      throw std::invalid_argument("config: '" + key + "' must be an object");
    }
    checkKeys(it.value(), k, key);
  }
}
}  // namespace

nlohmann::json toJson(const PipelineConfig& cfg) {
  nlohmann::json j = cfg;
  j["format"] = "footnav-config/1";
  return j;
}

PipelineConfig configFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("config: the top level must be a JSON object");
  nlohmann::json body = j;
  if (body.contains("format")) {
    if (body["format"] != "footnav-config/1") {
      throw std::invalid_argument("config: unsupported format " + body["format"].dump());
    }
    body.erase("format");
  }
  checkKeys(body, nlohmann::json(PipelineConfig{}), "");
  try {
    return body.get<PipelineConfig>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("config: ") + e.what());
  }
}

PipelineConfig loadConfigFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the config file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON (" + e.what() + ")");
  }
  try {
    return configFromJson(j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

void saveConfigFile(const std::string& path, const PipelineConfig& cfg) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the config file");
  out << toJson(cfg).dump(2) << '\n';
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace footnav
