#include "ui/i18n.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QPointer>
#include <QSettings>
#include <QTranslator>

namespace footnav::ui {

namespace {

// translations/CMakeLists.txt: RESOURCE_PREFIX /footnav/i18n, files footnav_<code>.qm.
const QString kResourceDir = QStringLiteral(":/footnav/i18n");

struct Installed {
  QPointer<QTranslator> footnav;
  QPointer<QTranslator> qtbase;
  QString language;
};

Installed& installed() {
  static Installed state;
  return state;
}

void removeTranslator(QCoreApplication& app, QPointer<QTranslator>& t) {
  if (t.isNull()) return;
  app.removeTranslator(t);
  delete t.data();
  t.clear();
}

QTranslator* loadTranslator(QCoreApplication& app, const QString& file, const QString& dir) {
  auto* t = new QTranslator(&app);
  if (t->load(file, dir) && !t->isEmpty()) return t;
  delete t;
  return nullptr;
}

QSettings settings() { return QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")); }

}  // namespace

QStringList availableLanguages() { return {QStringLiteral("en"), QStringLiteral("zh_CN")}; }

QString resolveLanguage(const QString& language, const QLocale& system) {
  const QStringList shipped = availableLanguages();
  if (!language.isEmpty()) {
    QString code = language;
    code.replace(QLatin1Char('-'), QLatin1Char('_'));
    return code;
  }
  for (const QString& tag : system.uiLanguages()) {
    const QLocale wanted(tag);
    for (const QString& code : shipped) {
      const QLocale have(code);
      if (have.language() == wanted.language() && have.script() == wanted.script()) return code;
    }
  }
  return QStringLiteral("en");
}

bool installTranslations(QCoreApplication& app, const QString& language) {
  Installed& state = installed();
  removeTranslator(app, state.footnav);
  removeTranslator(app, state.qtbase);
  state.language.clear();

  const QString code = resolveLanguage(language);
  QTranslator* own = loadTranslator(app, QStringLiteral("footnav_") + code, kResourceDir);
  if (own == nullptr) {
    qWarning("footnav: no translation for the language '%s' in %s; the window stays in English",
             qPrintable(code), qPrintable(kResourceDir));
    return false;
  }
  app.installTranslator(own);
  state.footnav = own;
  state.language = code;

  // Qt's own strings (QDialogButtonBox, QFileDialog) when the system has them.
  const QString qtDir = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
  if (QTranslator* qt = loadTranslator(app, QStringLiteral("qtbase_") + code, qtDir)) {
    app.installTranslator(qt);
    state.qtbase = qt;
  }
  return true;
}

QString installedLanguage() { return installed().language; }

QString savedLanguage() { return settings().value(QLatin1String(kLanguageSettingsKey)).toString(); }

void saveLanguage(const QString& language) {
  settings().setValue(QLatin1String(kLanguageSettingsKey), language);
}

}  // namespace footnav::ui
