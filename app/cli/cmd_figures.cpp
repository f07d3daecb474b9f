// footnav-cli figures: the seed paper's Figures 8-17 and Tables 2-4 from a walk
// (cli.md "figures"; issue 17). The work is ui/figures/paper_figures: the same
// pipeline as `process`, drawn with QPainter offscreen (no widgets).
#include "app/cli/common.hpp"
#include "nav/config_json.hpp"
#include "ui/figures/paper_figures.hpp"

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>

#include <cstdio>
#include <string>

namespace footnav::cli {
namespace {

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption still(
      "still", "A recording at rest for Figures 8-9 and Tables 2-3 (Allan deviation).",
      "STILL_LOG");
  const QCommandLineOption truth(
      "truth",
      "Reference trajectory (footnav truth or UCR positionGt.csv): Figures 16-17, Table 4.",
      "TRUTH");
  const QCommandLineOption out("out", "Folder to write the figures, tables, PDF and README.txt.",
                               "DIR");
  const QCommandLineOption format("format", "Figure files: png, svg or pdf.", "FMT", "png");
  const QCommandLineOption size("size", "Figure size in pixels (png, svg).", "WxH", "1200x800");
  const QCommandLineOption config("config", "Parameters (the JSON the window's settings save).",
                                  "JSON");
  const QCommandLineOption heading("heading", "Starting heading in degrees (overrides all).",
                                   "DEG");
  const QCommandLineOption logFormat("log-format", "Force the log layout: footnav, xio, ucr.",
                                     "FMT", "auto");
  const QCommandLineOption foot("foot", "UCR truth columns: left or right.", "FOOT", "left");
  p.addOptions({still, truth, out, format, size, config, heading, logFormat, foot});
  p.addPositionalArgument("WALK", "Walk log (footnav CSV v1, x-io NGIMU or UCR layout).");
  if (auto rc = parseArgs(p, args,
                          "Write the seed paper's Figures 8-17 and Tables 2-4 (CSV and a "
                          "multi-page PDF) for a walk; says which cannot be made and why."))
    return *rc;
  const QString cmd = QStringLiteral("figures");
  if (p.positionalArguments().size() != 1) return usageError(cmd, "expects exactly one WALK");
  if (!p.isSet(out)) return usageError(cmd, "--out DIR is required");
  ui::figures::WriteOptions wo;
  wo.dir = p.value(out);
  wo.format = p.value(format).toLower();
  if (wo.format != "png" && wo.format != "svg" && wo.format != "pdf")
    return usageError(cmd, "--format takes png, svg or pdf");
  const QStringList wh = p.value(size).toLower().split('x');
  bool okW = false, okH = false;
  if (wh.size() == 2) wo.size = QSize(wh[0].toInt(&okW), wh[1].toInt(&okH));
  if (!okW || !okH || wo.size.width() < 300 || wo.size.height() < 200 || wo.size.width() > 8000 ||
      wo.size.height() > 8000)
    return usageError(cmd, "--size takes WxH in pixels, 300x200 to 8000x8000");
  const QString fl = p.value(foot).toLower();
  if (fl != "left" && fl != "right") return usageError(cmd, "--foot takes left or right");
  if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance()))
    return usageError(cmd, "needs footnav-cli to start a QGuiApplication (main.cpp)");

  ui::figures::PaperInputs in;
  in.walkName = QFileInfo(p.positionalArguments().first()).fileName();
  in.setup.logName = p.positionalArguments().first().toStdString();
  if (p.isSet(heading)) {
    if (const QString e = parseHeading(p.value(heading), in.setup.headingDeg); !e.isEmpty())
      return usageError(cmd, e);
  }
  io::ReadOptions ro;
  try {
    ro.format = io::logFormatFromString(p.value(logFormat).toStdString());
  } catch (const std::invalid_argument& e) {
    return usageError(cmd, e.what());
  }
  try {
    if (p.isSet(config)) {
      in.setup.config = loadConfigFile(p.value(config).toStdString());
      in.setup.configSource = p.value(config).toStdString();
    }
    in.walk = io::readLog(in.setup.logName, ro);
    if (p.isSet(truth)) {
      in.setup.truth = io::readTruth(p.value(truth).toStdString(),
                                     fl == "right" ? io::Foot::Right : io::Foot::Left);
    }
    if (p.isSet(still)) {
      in.still = io::readLog(p.value(still).toStdString());
      in.stillName = QFileInfo(p.value(still)).fileName();
      if (!(in.still->rateHz > 0.0))
        return inputError(cmd, p.value(still).toStdString() + ": the sample rate is unknown");
    }
  } catch (const std::exception& e) {
    return inputError(cmd, e.what());
  }
  if (in.walk.samples.empty())
    return inputError(cmd, in.setup.logName + ": the log holds no samples");
  for (const auto& w : in.walk.stats.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

  ui::figures::PaperFigures figs;
  try {
    figs = ui::figures::buildPaperFigures(in);
  } catch (const std::exception& e) {
    return inputError(cmd, in.setup.logName + ": " + e.what());
  }
  const ui::figures::WriteResult wr = ui::figures::writePaperFigures(figs, wo);
  if (!wr.ok) return inputError(cmd, wr.error.toStdString());
  for (const QString& f : wr.written)
    std::printf("wrote %s\n", qPrintable(QDir(wo.dir).filePath(f)));
  for (const QString& n : figs.notes) std::printf("%s\n", qPrintable(n));
  for (const QString& n : figs.notMade) std::printf("not made: %s\n", qPrintable(n));
  return kExitOk;
}

const Registrar kRegistrar("figures",
                           "The seed paper's Figures 8-17 and Tables 2-4 for a walk (PNG/SVG/PDF, "
                           "CSV)",
                           run);

}  // namespace
}  // namespace footnav::cli
