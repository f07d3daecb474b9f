#include "nav/config_json.hpp"

#include "nav/param_table.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace footnav {
namespace {

nlohmann::json::json_pointer pointer(const std::string& dottedKey) {
  std::string p = "/" + dottedKey;
  for (char& ch : p) {
    if (ch == '.') ch = '/';
  }
  return nlohmann::json::json_pointer(p);
}

/// The JSON value as the kind of `p` holds it. A value of another JSON type
/// becomes its JSON text ("x" with its quotes, 1, null), which check() refuses
/// by name: no choice of the table is a number, a bool or quoted.
ParamValue fromJsonValue(const Param& p, const nlohmann::json& j) {
  switch (p.kind) {
    case ParamKind::Real:
      if (j.is_number()) return j.get<double>();
      break;
    case ParamKind::Integer:
      if (j.is_number_integer() && j.get<double>() >= std::numeric_limits<int>::min() &&
          j.get<double>() <= std::numeric_limits<int>::max())
        return j.get<int>();
      // 3.0 is the integer 3, as nlohmann's conversion took it before the table.
      if (j.is_number_float() && std::nearbyint(j.get<double>()) == j.get<double>() &&
          std::abs(j.get<double>()) <= std::numeric_limits<int>::max())
        return static_cast<int>(j.get<double>());
      break;
    case ParamKind::Flag:
      if (j.is_boolean()) return j.get<bool>();
      break;
    case ParamKind::Choice:
      if (j.is_string()) return j.get<std::string>();
      break;
  }
  return j.dump();
}

/// True when `key` is a group of the table ("kf", "kf.noise").
bool isGroup(const std::string& key) {
  const std::string prefix = key + ".";
  for (const Param& p : paramTable()) {
    if (p.key.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

/// Reads every member of `given` (the object at `path`) into `cfg`.
void read(const nlohmann::json& given, const std::string& path, PipelineConfig& cfg) {
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string key = path.empty() ? it.key() : path + "." + it.key();
    if (const Param* p = findParam(key)) {
      const ParamValue v = fromJsonValue(*p, it.value());
      const std::string error = p->check(v);
      if (!error.empty()) throw std::invalid_argument("config: " + error);
      p->set(cfg, v);
    } else if (isGroup(key)) {
      if (!it.value().is_object()) {
        throw std::invalid_argument("config: '" + key + "' must be an object");
      }
      read(it.value(), key, cfg);
    } else {
      throw std::invalid_argument("config: unknown key '" + key + "'");
    }
  }
}

}  // namespace

nlohmann::json toJson(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

nlohmann::json toJson(const PipelineConfig& cfg) {
  nlohmann::json j = nlohmann::json::object();
  for (const Param& p : paramTable()) j[pointer(p.key)] = toJson(p.get(cfg));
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
  PipelineConfig cfg;
  read(body, "", cfg);
  return cfg;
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
