// The one table of pipeline parameters: every member of PipelineConfig
// (nav/config.hpp) with its JSON key, unit, allowed range or choices, default,
// one-sentence help and its place in the settings dialog. The JSON profiles
// (nav/config_json.cpp), the settings dialog (ui/settings_dialog.cpp), the PDF
// report (app/export/report_pdf.cpp) and `footnav-cli params` all read it; a
// new parameter is a member in config.hpp plus one row in param_table.cpp
// (docs/decisions.md "One parameter table").
#pragma once

#include "nav/config.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace footnav {

/// A parameter's value. Enums are held as their JSON string (a Choice).
using ParamValue = std::variant<double, int, bool, std::string>;

enum class ParamKind { Real, Integer, Flag, Choice };

struct ParamChoice {
  std::string value;           ///< as written in the JSON
  const char* text = nullptr;  ///< shown in the window (English); nullptr: the value itself
};

struct Param {
  std::string key;  ///< JSON key, dotted: "kf.noise.accNoise"
  ParamKind kind = ParamKind::Real;
  // English texts. The window translates them under kParamTextContext.
  const char* label = "";            ///< short name (settings dialog row)
  const char* unit = "";             ///< SI symbol; "" for none
  const char* help = "";             ///< one sentence
  const char* page = "";             ///< settings dialog page
  const char* section = "";          ///< heading within the page; "" for none
  double min = 0.0;                  ///< Real, Integer: smallest allowed value
  double max = 0.0;                  ///< Real, Integer: largest; may be +infinity
  std::vector<ParamChoice> choices;  ///< Choice: every allowed value
  ParamValue defaultValue;           ///< the member's value in PipelineConfig{}
  /// The member's value (alternative of `kind`: double, int, bool, string).
  std::function<ParamValue(const PipelineConfig&)> get;
  /// Writes the member; `v` must hold the alternative of `kind` (see check()).
  std::function<void(PipelineConfig&, const ParamValue& v)> set;

  /// "0.01..10", ">= 0", "true|false", "multi-condition|shoe".
  [[nodiscard]] std::string rangeText() const;
  /// Empty when `v` is allowed, else one sentence naming the key, the value
  /// and the allowed range: "detector.gyroMax = 99999 is outside 0..100 rad/s".
  [[nodiscard]] std::string check(const ParamValue& v) const;
};

/// Every parameter, in settings dialog order (page by page).
[[nodiscard]] const std::vector<Param>& paramTable();
/// The row of a dotted key, nullptr when there is none.
[[nodiscard]] const Param* findParam(std::string_view key);
/// A value as the CLI and the report print it: the shortest text that reads
/// back to the same double ("0.15", "1e-05", "7"), "true"/"false", the string.
[[nodiscard]] std::string formatParamValue(const ParamValue& v);

/// The translation context of the table's texts (translations/*.ts).
inline constexpr const char* kParamTextContext = "footnav::ParamTable";

}  // namespace footnav
