// footnav-cli params: the parameter table (nav/param_table.hpp) that --config
// files, the window's settings and the PDF report use: key, default, unit,
// allowed range and help of every parameter; with --config, a profile's values
// beside the defaults (and the profile checked the way process reads it).
#include "app/cli/common.hpp"
#include "nav/config_json.hpp"
#include "nav/param_table.hpp"

#include <nlohmann/json.hpp>

#include <QString>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace footnav::cli {
namespace {

QString text(const std::string& s) { return QString::fromStdString(s); }

void printTable(const std::optional<PipelineConfig>& profile) {
  QStringList header = {QStringLiteral("KEY"), QStringLiteral("DEFAULT")};
  if (profile) header << QStringLiteral("VALUE");
  header << QStringLiteral("UNIT") << QStringLiteral("RANGE") << QStringLiteral("HELP");
  std::vector<QStringList> rows;
  for (const Param& p : paramTable()) {
    QStringList r = {text(p.key), text(formatParamValue(p.defaultValue))};
    if (profile) r << text(formatParamValue(p.get(*profile)));
    r << QString::fromUtf8(p.unit) << text(p.rangeText()) << QString::fromUtf8(p.help);
    rows.push_back(r);
  }
  // Widths in characters (units hold ² and √), every column but the last
  // padded; a cell longer than kWide (the wavelet names) overflows its row alone.
  constexpr qsizetype kWide = 32;
  std::vector<qsizetype> width(header.size());
  for (qsizetype c = 0; c < header.size(); ++c) width[c] = header[c].size();
  for (const QStringList& r : rows) {
    for (qsizetype c = 0; c < r.size(); ++c) {
      if (r[c].size() <= kWide) width[c] = std::max(width[c], r[c].size());
    }
  }
  const auto line = [&](const QStringList& r) {
    QString out;
    for (qsizetype c = 0; c + 1 < r.size(); ++c)
      out += r[c].leftJustified(width[c]) + QStringLiteral("  ");
    out += r.back();
    std::printf("%s\n", out.toUtf8().constData());
  };
  line(header);
  std::string group;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Param& p = paramTable()[i];
    const std::string g = std::string(p.page) + (*p.section ? std::string(": ") + p.section : "");
    if (g != group) {
      std::printf("# %s\n", g.c_str());
      group = g;
    }
    line(rows[i]);
  }
}

void printJson(const std::optional<PipelineConfig>& profile) {
  nlohmann::json out = nlohmann::json::array();
  for (const Param& p : paramTable()) {
    nlohmann::json row = {{"key", p.key},        {"default", toJson(p.defaultValue)},
                          {"unit", p.unit},      {"range", p.rangeText()},
                          {"help", p.help},      {"page", p.page},
                          {"section", p.section}};
    if (p.kind == ParamKind::Real || p.kind == ParamKind::Integer) {
      row["min"] = p.min;
      if (!std::isinf(p.max)) row["max"] = p.max;  // none: no upper end
    } else if (p.kind == ParamKind::Choice) {
      for (const ParamChoice& c : p.choices) row["choices"].push_back(c.value);
    }
    if (profile) row["value"] = toJson(p.get(*profile));
    out.push_back(row);
  }
  std::printf("%s\n", out.dump(2).c_str());
}

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption json("json", "Print the table as a JSON array (one object a row).");
  const QCommandLineOption config(
      "config", "A profile (footnav-config/1): its values are printed beside the defaults.",
      "FILE");
  p.addOption(json);
  p.addOption(config);
  if (auto rc = parseArgs(
          p, args,
          QStringLiteral("Every pipeline parameter: key, default, unit, allowed range, help.\n"
                         "The keys are those of the --config files process, live and figures "
                         "read (footnav-config/1, dotted: kf.noise.accNoise is "
                         "{\"kf\": {\"noise\": {\"accNoise\": ...}}}).")))
    return *rc;
  const QString cmd = args.value(0);
  if (!p.positionalArguments().isEmpty()) {
    return usageError(cmd, QStringLiteral("params takes no file; use --config FILE"));
  }
  std::optional<PipelineConfig> profile;
  if (p.isSet(config)) {
    try {
      profile = loadConfigFile(p.value(config).toStdString());
    } catch (const std::exception& e) {
      return inputError(cmd, e.what());
    }
  }
  if (p.isSet(json)) {
    printJson(profile);
  } else {
    printTable(profile);
  }
  return kExitOk;
}

const Registrar kRegistrar("params", "List every pipeline parameter (key, default, unit, range)",
                           run);

}  // namespace
}  // namespace footnav::cli
