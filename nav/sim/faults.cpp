// FaultConfig::parse / toString (simulator.hpp; cli.md simulate --outliers).
#include "nav/sim/simulator.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace footnav::sim {
namespace {

constexpr std::array<std::string_view, 22> kKeys{
    "spikes",    "slips",     "skids",         "lost",          "jitter", "mag",
    "spike_acc", "spike_gyr", "slip_speed",    "skid_m",        "mag_ut", "spike_len",
    "spike_any", "slip_m",    "spike_acc_min", "spike_gyr_min", "clip_g", "clip_dps",
    "gaps",      "gap_s",     "gap_min_s",     "gap_kind"};
constexpr std::array<std::string_view, 4> kGapKinds{"drop", "nan", "jump", "mixed"};
constexpr int kMaxCount = 1000000;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(const std::string& spec, std::size_t item, std::string_view text,
                       const std::string& why) {
  throw std::invalid_argument("fault spec \"" + spec + "\": item " + std::to_string(item) + " \"" +
                              std::string(text) + "\": " + why);
}

/// `s` in double quotes (built by appending: GCC 12 warns falsely on "\"" + str).
std::string quote(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q += '"';
  q += s;
  q += '"';
  return q;
}

std::string knownKeys() {
  std::string s;
  for (std::string_view k : kKeys) {
    if (!s.empty()) s += ", ";
    s += k;
  }
  return s;
}

int parseCount(std::string_view v, bool& ok) {
  int n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  ok = ec == std::errc() && end == v.data() + v.size() && n >= 0 && n <= kMaxCount;
  return n;
}

double parseAmount(std::string_view v, bool& ok) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  ok = ec == std::errc() && end == v.data() + v.size() && std::isfinite(x) && x >= 0.0;
  return x;
}

std::string number(double x) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return ec == std::errc() ? std::string(buf.data(), end) : std::to_string(x);
}

/// Stores `value` under `key`; false if the value does not suit the key.
bool assign(FaultConfig& f, std::string_view key, std::string_view value) {
  bool ok = false;
  if (key == "spikes") f.spikes = parseCount(value, ok);
  if (key == "slips") f.slips = parseCount(value, ok);
  if (key == "skids") f.skids = parseCount(value, ok);
  if (key == "skid_m") f.skidDistance = parseAmount(value, ok);
  if (key == "lost") f.lostSamples = parseCount(value, ok);
  if (key == "mag") f.magDisturbances = parseCount(value, ok);
  if (key == "jitter") f.jitterUs = parseAmount(value, ok);
  if (key == "spike_acc") f.spikeAcc = parseAmount(value, ok);
  if (key == "spike_gyr") f.spikeGyr = parseAmount(value, ok);
  if (key == "slip_speed") f.slipSpeed = parseAmount(value, ok);
  if (key == "mag_ut") f.magDisturbanceUt = parseAmount(value, ok);
  if (key == "spike_len") {
    f.spikeSamples = parseCount(value, ok);
    ok = ok && f.spikeSamples >= 1 && f.spikeSamples <= 100;
  }
  if (key == "spike_any") {
    const int v = parseCount(value, ok);
    ok = ok && v <= 1;
    f.spikeAnywhere = v == 1;
  }
  if (key == "slip_m") f.slipDistance = parseAmount(value, ok);
  if (key == "spike_acc_min") f.spikeAccMin = parseAmount(value, ok);
  if (key == "spike_gyr_min") f.spikeGyrMin = parseAmount(value, ok);
  if (key == "clip_g") f.clipAccG = parseAmount(value, ok);
  if (key == "clip_dps") f.clipGyrDps = parseAmount(value, ok);
  if (key == "gaps") f.gaps = parseCount(value, ok);
  if (key == "gap_s") f.gapSeconds = parseAmount(value, ok);
  if (key == "gap_min_s") f.gapMinSeconds = parseAmount(value, ok);
  if (key == "gap_kind") {
    for (std::size_t i = 0; i < kGapKinds.size(); ++i) {
      if (value == kGapKinds[i]) {
        f.gapKind = static_cast<FaultConfig::GapKind>(i);
        ok = true;
      }
    }
  }
  return ok;
}

std::string_view gapKindName(FaultConfig::GapKind k) {
  return kGapKinds[static_cast<std::size_t>(k)];
}

bool isCountKey(std::string_view key) {
  return key == "spikes" || key == "slips" || key == "skids" || key == "lost" || key == "mag" ||
         key == "gaps";
}

std::string valueRule(std::string_view key) {
  if (isCountKey(key)) return "value must be a whole number from 0 to " + std::to_string(kMaxCount);
  if (key == "spike_len") return "value must be a whole number from 1 to 100";
  if (key == "spike_any") return "value must be 0 or 1";
  if (key == "gap_kind") return "value must be drop, nan, jump or mixed";
  return "value must be a finite number >= 0";
}

}  // namespace

FaultConfig FaultConfig::parse(const std::string& spec) {
  FaultConfig f;
  const std::string_view all = trim(spec);
  if (all.empty() || all == "none") return f;
  std::array<bool, kKeys.size()> seen{};
  std::size_t item = 0;
  std::size_t pos = 0;
  while (pos <= all.size()) {
    const std::size_t comma = std::min(all.find(',', pos), all.size());
    const std::string_view text = trim(all.substr(pos, comma - pos));
    pos = comma + 1;
    ++item;
    if (text.empty()) fail(spec, item, text, "empty item (expected key=value)");
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos) fail(spec, item, text, "expected key=value");
    const std::string_view key = trim(text.substr(0, eq));
    const std::string_view value = trim(text.substr(eq + 1));
    std::size_t k = 0;
    while (k < kKeys.size() && kKeys[k] != key) ++k;
    if (k == kKeys.size()) {
      fail(spec, item, text, "unknown key " + quote(key) + " (known: " + knownKeys() + ")");
    }
    if (seen[k]) fail(spec, item, text, quote(key) + " given twice");
    seen[k] = true;
    if (!assign(f, key, value)) fail(spec, item, text, valueRule(key));
  }
  return f;
}

bool FaultConfig::any() const {
  return spikes > 0 || slips > 0 || skids > 0 || lostSamples > 0 || jitterUs > 0.0 ||
         magDisturbances > 0 || gaps > 0 || clipAccG > 0.0 || clipGyrDps > 0.0;
}

std::string FaultConfig::toString() const {
  const FaultConfig d;
  std::string s;
  auto add = [&s](const std::string& item) {
    if (!s.empty()) s += ',';
    s += item;
  };
  if (spikes > 0) add("spikes=" + std::to_string(spikes));
  if (slips > 0) add("slips=" + std::to_string(slips));
  if (skids > 0) add("skids=" + std::to_string(skids));
  if (lostSamples > 0) add("lost=" + std::to_string(lostSamples));
  if (jitterUs > 0.0) add("jitter=" + number(jitterUs));
  if (magDisturbances > 0) add("mag=" + std::to_string(magDisturbances));
  if (spikeAcc != d.spikeAcc) add("spike_acc=" + number(spikeAcc));
  if (spikeGyr != d.spikeGyr) add("spike_gyr=" + number(spikeGyr));
  if (slipSpeed != d.slipSpeed) add("slip_speed=" + number(slipSpeed));
  if (skidDistance != d.skidDistance) add("skid_m=" + number(skidDistance));
  if (magDisturbanceUt != d.magDisturbanceUt) add("mag_ut=" + number(magDisturbanceUt));
  if (spikeSamples != d.spikeSamples) add("spike_len=" + std::to_string(spikeSamples));
  if (spikeAnywhere) add("spike_any=1");
  if (spikeAccMin != d.spikeAccMin) add("spike_acc_min=" + number(spikeAccMin));
  if (spikeGyrMin != d.spikeGyrMin) add("spike_gyr_min=" + number(spikeGyrMin));
  if (slipDistance != d.slipDistance) add("slip_m=" + number(slipDistance));
  if (clipAccG > 0.0) add("clip_g=" + number(clipAccG));
  if (clipGyrDps > 0.0) add("clip_dps=" + number(clipGyrDps));
  if (gaps > 0) add("gaps=" + std::to_string(gaps));
  if (gapSeconds != d.gapSeconds) add("gap_s=" + number(gapSeconds));
  if (gapMinSeconds != d.gapMinSeconds) add("gap_min_s=" + number(gapMinSeconds));
  if (gapKind != d.gapKind) add("gap_kind=" + std::string(gapKindName(gapKind)));
  return s.empty() ? "none" : s;
}

}  // namespace footnav::sim
