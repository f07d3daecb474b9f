// The window's languages (issue 6, "Languages"; docs/translations.md).
// translations/*.ts are compiled by qt_add_translations into footnav_ui's
// resources under :/footnav/i18n/; this loads them, with Qt's own qtbase
// strings (standard buttons, file dialogs) from the system when available.
// The choice is kept in QSettings under kLanguageSettingsKey: "" follows the
// system locale, otherwise a code from availableLanguages().
#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace footnav::ui {

/// QSettings key ("footnav"/"footnav", as app::AppSettings) of the chosen language.
inline constexpr char kLanguageSettingsKey[] = "ui/language";

/// The languages the window ships, as .qm codes: {"en", "zh_CN"}.
[[nodiscard]] QStringList availableLanguages();

/// The shipped language for `language`: itself when shipped ("zh-CN" is read as
/// "zh_CN"); for "" the first of `system`'s UI languages with a shipped match of
/// the same language and script (zh_SG -> zh_CN, zh_TW -> none); "en" otherwise.
[[nodiscard]] QString resolveLanguage(const QString& language,
                                      const QLocale& system = QLocale::system());

/// Replaces the footnav and qtbase translators installed by an earlier call
/// with those of `language` ("" = follow the system locale). False, with a
/// warning and the window left in English, when no footnav translation of that
/// language is in the resources; a missing qtbase file is not a failure.
bool installTranslations(QCoreApplication& app, const QString& language = {});

/// The language installTranslations loaded last ("" if none).
[[nodiscard]] QString installedLanguage();

/// The saved choice under kLanguageSettingsKey ("" = system).
[[nodiscard]] QString savedLanguage();
void saveLanguage(const QString& language);

}  // namespace footnav::ui
