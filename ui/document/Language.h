#pragma once
// The program's language (docs/translation.md): English in the source, other languages from Qt
// translation files (translations/kinema_<code>.ts, built to .qm by the target kinema_translations).
// The choice is the Settings dialog's (QSettings key "ui/language"); empty means the system's locale.
// It is read once at start-up: main() installs the translators before any window or report is made, so a
// change applies at the next start. Numbers keep the C locale in files; on screen they follow the
// language's locale (localNumber in ui/document/Vocabulary.h).

#include <memory>
#include <vector>

#include <QLocale>
#include <QString>

class QTranslator;

namespace kinema::ui {

/// The QSettings key of the chosen language ("" or absent: the system's; else a code such as "zh_CN").
inline constexpr const char* kLanguageKey = "ui/language";

/// A language the program is translated into.
struct LanguageChoice {
    QString code;        ///< "en", "zh_CN"
    QString nativeName;  ///< the language in its own words: "English", "简体中文"
};

/// The languages offered in Settings: English (the source) and every language with a translation file.
std::vector<LanguageChoice> availableLanguages();
/// The stored choice: "" for the system's language, or a code of availableLanguages().
QString chosenLanguage();
/// Stores the choice ("" for the system's); it applies at the next start.
void setChosenLanguage(const QString& code);
/// The language code in use for `choice` ("" = the system's locale): the translated language that
/// matches it (QLocale's uiLanguages order: "zh_CN" for zh_Hans_CN, zh_SG...), else "en".
QString resolvedLanguage(const QString& choice);
/// The folder with kinema_<code>.qm: $KINEMA_TRANSLATIONS_DIR when set, else the first of
/// <program>/../share/kinema/translations (installed), <program>/../translations (the build tree, where
/// the program is app/kinema), <program>/translations; empty when none has a translation file.
QString translationsFolder();

/// The translators of one language: Kinema's (kinema_<code>.qm) and Qt's own (qtbase_<code>.qm from
/// Debian's qttranslations5-l10n, for the standard dialogs and buttons). Kept alive while installed.
class Translations {
public:
    Translations();
    ~Translations();
    Translations(const Translations&) = delete;
    Translations& operator=(const Translations&) = delete;

    /// Loads the files of `code` ("en": none); false when Kinema's file for it is missing.
    bool load(const QString& code);
    /// The language loaded ("en" when none).
    QString language() const { return m_language; }
    /// Installs the loaded translators into the running application (it must exist).
    void install() const;
    /// Removes them from the running application again.
    void uninstall() const;
    /// `text` of `context` in the loaded language, without a QCoreApplication (the command line);
    /// `n` >= 0 picks the plural form and replaces %n. `text` itself when it has no translation.
    QString translate(const char* context, const char* text, const char* disambiguation = nullptr, int n = -1) const;

private:
    std::unique_ptr<QTranslator> m_kinema;
    std::unique_ptr<QTranslator> m_qt;
    QString m_language = QStringLiteral("en");
};

/// The translations of the chosen language (the setting, else the system's locale), loaded once for the
/// whole process; main() installs them when it makes the QApplication.
Translations& programTranslations();
/// Loads (once) and installs the program's translations into the running application, and sets the
/// default QLocale to the language's. Returns the language in use.
QString installProgramTranslations();

}  // namespace kinema::ui
