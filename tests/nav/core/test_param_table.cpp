// The parameter table (nav/param_table.hpp): one row per member of
// PipelineConfig, unique keys, defaults inside their ranges, JSON written
// byte for byte as before the table and read back exactly, out-of-range and
// wrong-typed values refused with a sentence naming the key.
#include "nav/config_json.hpp"
#include "nav/param_table.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace footnav {
namespace {

// How many members an aggregate has: the longest brace list of "anything"
// that still initialises it (each nested struct is one member).
struct Anything {
  template <typename T>
  operator T() const;  // NOLINT(google-explicit-constructor): declared only, never called
};

template <typename T, typename... A>
constexpr std::size_t memberCount() {
  if constexpr (requires { T{A{}..., Anything{}}; }) {
    return memberCount<T, A..., Anything>();
  } else {
    return sizeof...(A);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kData = FOOTNAV_TEST_DATA "/../nav/core/data/";

/// A value of `p` other than its default, inside its range.
ParamValue changed(const Param& p) {
  switch (p.kind) {
    case ParamKind::Real: {
      const double d = std::get<double>(p.defaultValue);
      const double v = std::isinf(p.max) ? d + 1.0 : (d == p.max ? p.min : 0.5 * (d + p.max));
      return v;
    }
    case ParamKind::Integer: {
      const int d = std::get<int>(p.defaultValue);
      return d + 1 <= p.max ? d + 1 : d - 1;
    }
    case ParamKind::Flag:
      return !std::get<bool>(p.defaultValue);
    case ParamKind::Choice:
      for (const ParamChoice& c : p.choices) {
        if (c.value != std::get<std::string>(p.defaultValue)) return c.value;
      }
  }
  return p.defaultValue;
}

std::string refusal(const std::string& json) {
  try {
    (void)configFromJson(nlohmann::json::parse(json));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ParamTable, KeysUniqueAndTextsPresent) {
  std::set<std::string> keys;
  for (const Param& p : paramTable()) {
    EXPECT_TRUE(keys.insert(p.key).second) << "twice: " << p.key;
    EXPECT_NE(std::string(p.label), "") << p.key;
    EXPECT_NE(std::string(p.help), "") << p.key;
    EXPECT_NE(std::string(p.page), "") << p.key;
    EXPECT_EQ(findParam(p.key), &p);
    if (p.kind == ParamKind::Choice) {
      EXPECT_GE(p.choices.size(), 2U) << p.key;
    }
  }
  EXPECT_EQ(findParam("kf.sigmaZup"), nullptr);
  EXPECT_EQ(findParam("kf"), nullptr);
}

TEST(ParamTable, EveryMemberOfEveryStructHasARow) {
  // Rows directly under a group plus its sub-groups = the struct's members: a
  // member added to nav/config.hpp without its row fails here.
  const std::map<std::string, std::size_t> members = {
      {"", memberCount<PipelineConfig>()},
      {"alignment", memberCount<AlignmentConfig>()},
      {"fusion", memberCount<FusionConfig>()},
      {"detector", memberCount<DetectorConfig>()},
      {"kf", memberCount<KfConfig>()},
      {"kf.noise", memberCount<ProcessNoise>()},
      {"kf.initial", memberCount<InitialUncertainty>()},
      {"oekf", memberCount<OekfConfig>()},
      {"magAiding", memberCount<MagAidingConfig>()},
      {"prefilter", memberCount<PrefilterConfig>()},
      {"impulse", memberCount<ImpulseConfig>()},
  };
  std::map<std::string, std::set<std::string>> children;
  for (const Param& p : paramTable()) {
    std::string group, rest = p.key;
    for (std::size_t dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      children[group].insert(rest.substr(0, dot));
      group = group.empty() ? rest.substr(0, dot) : group + "." + rest.substr(0, dot);
      rest = rest.substr(dot + 1);
    }
    children[group].insert(rest);
  }
  EXPECT_EQ(children.size(), members.size());
  for (const auto& [group, count] : members) {
    EXPECT_EQ(children[group].size(), count) << "group '" << group << "'";
  }
  EXPECT_EQ(paramTable().size(), 105U);
}

TEST(ParamTable, DefaultsInsideTheirRanges) {
  const PipelineConfig defaults;
  for (const Param& p : paramTable()) {
    EXPECT_EQ(p.check(p.defaultValue), "") << p.key;
    EXPECT_EQ(p.get(defaults), p.defaultValue) << p.key;
    if (p.kind == ParamKind::Real || p.kind == ParamKind::Integer) {
      EXPECT_LT(p.min, p.max) << p.key;
    }
  }
  EXPECT_EQ(std::get<double>(findParam("oekf.lambda")->defaultValue), OekfConfig{}.lambda);
  EXPECT_EQ(std::get<std::string>(findParam("detector.type")->defaultValue), "multi-condition");
}

TEST(ParamTable, EachRowWritesItsOwnMember) {
  for (const Param& p : paramTable()) {
    PipelineConfig c;
    const ParamValue v = changed(p);
    ASSERT_NE(v, p.defaultValue) << p.key;
    ASSERT_EQ(p.check(v), "") << p.key;
    p.set(c, v);
    EXPECT_EQ(p.get(c), v) << p.key;
    for (const Param& other : paramTable()) {
      if (&other != &p) {
        EXPECT_EQ(other.get(c), other.defaultValue) << p.key << " wrote " << other.key;
      }
    }
  }
}

TEST(ParamTable, SaveIsByteForByteTheFormatBeforeTheTable) {
  // Written by the nlohmann macros of config_json.cpp before the table.
  EXPECT_EQ(toJson(PipelineConfig{}).dump(2) + "\n", readFile(kData + "config_default.json"));
  PipelineConfig c;
  c.gravity = 9.81;
  c.detector.type = DetectorType::Shoe;
  c.detector.shoeGamma = 1e5;
  c.detector.gyroMax = 1.1;
  c.kf.noise.accNoise = 0.07;
  c.kf.noise.gyroBiasWalk = 2e-6;
  c.kf.zaru = false;
  c.kf.initial.attitudeDeg = 1.0;
  c.oekf.skipFirstUpdates = 5;
  c.oekf.rMin = 2.5e-05;
  c.oekf.lambda = 6.5;
  c.prefilter.enabled = true;
  c.prefilter.wavelet = "sym4";
  c.prefilter.level = 2;
  c.prefilter.threshold = "sqtwolog";
  c.prefilter.scaling = "sln";
  c.alignment.declinationDeg = -3.25;
  c.gapSeconds = 0.25;
  const std::string golden = readFile(kData + "config_changed.json");
  EXPECT_EQ(toJson(c).dump(2) + "\n", golden);
  EXPECT_EQ(toJson(configFromJson(nlohmann::json::parse(golden))).dump(2) + "\n", golden);
}

TEST(ParamTable, JsonRoundTripWithEveryParameterChanged) {
  PipelineConfig c;
  for (const Param& p : paramTable()) p.set(c, changed(p));
  const nlohmann::json j = toJson(c);
  const PipelineConfig back = configFromJson(nlohmann::json::parse(j.dump(2)));
  for (const Param& p : paramTable()) {
    EXPECT_EQ(p.get(back), changed(p)) << p.key;
    EXPECT_NE(p.get(back), p.defaultValue) << p.key;
  }
  EXPECT_EQ(toJson(back), j);
}

TEST(ParamTable, OutOfRangeAndWrongTypesRefusedByKey) {
  EXPECT_EQ(refusal(R"({"detector":{"gyroMax":99999}})"),
            "config: detector.gyroMax = 99999 is outside 0..100 rad/s");
  EXPECT_EQ(refusal(R"({"oekf":{"b":1.5}})"), "config: oekf.b = 1.5 is outside 0..1");
  EXPECT_EQ(refusal(R"({"kf":{"sigmaZupt":-0.01}})"),
            "config: kf.sigmaZupt = -0.01 is below 0 m/s");
  EXPECT_EQ(refusal(R"({"kf":{"sigmaZupt":"x"}})"),
            "config: kf.sigmaZupt = \"x\" is not a number (allowed >= 0 m/s)");
  EXPECT_EQ(refusal(R"({"gravity":true})"),
            "config: gravity = true is not a number (allowed 1..100 m/s²)");
  EXPECT_EQ(refusal(R"({"kf":{"zaru":1}})"), "config: kf.zaru = 1 is not true or false");
  EXPECT_EQ(refusal(R"({"oekf":{"skipFirstUpdates":2.5}})"),
            "config: oekf.skipFirstUpdates = 2.5 is not a whole number (allowed 0..1000 updates)");
  EXPECT_EQ(refusal(R"({"detector":{"type":"glrt"}})"),
            "config: detector.type = glrt is not one of multi-condition, shoe");
  const std::string wavelet = refusal(R"({"prefilter":{"wavelet":"haar"}})");
  EXPECT_EQ(wavelet.rfind("config: prefilter.wavelet = haar is not one of db1, db2, ", 0), 0U);
  EXPECT_EQ(wavelet.substr(wavelet.size() - 11), "sym9, sym10");
  // Unknown keys and misplaced objects: refused by name, as before the table.
  EXPECT_EQ(refusal(R"({"kf":{"sigmaZup":0.1}})"), "config: unknown key 'kf.sigmaZup'");
  EXPECT_EQ(refusal(R"({"kf":3})"), "config: 'kf' must be an object");
  EXPECT_EQ(refusal(R"({"gravity":{}})"),
            "config: gravity = {} is not a number (allowed 1..100 m/s²)");
  EXPECT_EQ(refusal(R"({"format":"footnav-config/2"})"),
            "config: unsupported format \"footnav-config/2\"");
  // What loaded before still loads: partial objects, the format tag, 3.0 for an integer.
  const PipelineConfig ok = configFromJson(nlohmann::json::parse(
      R"({"format":"footnav-config/1","kf":{"noise":{}},"oekf":{"skipFirstUpdates":4.0}})"));
  EXPECT_EQ(ok.oekf.skipFirstUpdates, 4);
  EXPECT_EQ(ok.kf.noise.accNoise, ProcessNoise{}.accNoise);
}

TEST(ParamTable, RangeAndValueTexts) {
  EXPECT_EQ(findParam("detector.gyroMax")->rangeText(), "0..100");
  EXPECT_EQ(findParam("kf.sigmaZupt")->rangeText(), ">= 0");
  EXPECT_EQ(findParam("kf.zaru")->rangeText(), "true|false");
  EXPECT_EQ(findParam("detector.type")->rangeText(), "multi-condition|shoe");
  EXPECT_EQ(formatParamValue(0.15), "0.15");
  EXPECT_EQ(formatParamValue(30000.0), "30000");
  EXPECT_EQ(formatParamValue(1e-5), "1e-05");
  EXPECT_EQ(formatParamValue(7.0), "7");
  EXPECT_EQ(formatParamValue(0.1 * kDegToRad), "0.0017453292519943296");
  EXPECT_EQ(formatParamValue(3), "3");
  EXPECT_EQ(formatParamValue(true), "true");
  EXPECT_EQ(formatParamValue(std::string("db6")), "db6");
  EXPECT_EQ(findParam("detector.gyroMax")->check(std::nan("")),
            "detector.gyroMax = nan is not a finite number");
}

}  // namespace
}  // namespace footnav
