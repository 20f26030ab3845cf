#include "ui/document/Language.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

#include "core/Platform.h"

namespace kinema::ui {
namespace {

const QString kEnglish = QStringLiteral("en");
const QString kFilePrefix = QStringLiteral("kinema_");
const QString kFileSuffix = QStringLiteral(".qm");

bool hasTranslations(const QString& folder) {
    return !folder.isEmpty() &&
           !QDir(folder).entryList({kFilePrefix + QStringLiteral("*") + kFileSuffix}, QDir::Files).isEmpty();
}

/// The folders where Debian keeps Qt's own translations (qttranslations5-l10n).
QStringList qtTranslationFolders() {
    return {QLibraryInfo::location(QLibraryInfo::TranslationsPath), QStringLiteral("/usr/share/qt5/translations")};
}

/// The program's settings; the command line reads them before anything names the application.
std::unique_ptr<QSettings> settings() {
    if (QCoreApplication::organizationName().isEmpty()) return std::make_unique<QSettings>(QStringLiteral("Kinema"), QStringLiteral("Kinema"));
    return std::make_unique<QSettings>();
}

}  // namespace

QString translationsFolder() {
    const QString fromEnvironment = qEnvironmentVariable("KINEMA_TRANSLATIONS_DIR");
    if (!fromEnvironment.isEmpty()) return fromEnvironment;
    // The command line looks before it has a QCoreApplication: the program's own path from the system.
    const QString program = QCoreApplication::instance()
                                ? QCoreApplication::applicationDirPath()
                                : QFileInfo(QString::fromStdString(core::platform::executablePath().string())).absolutePath();
    if (program.isEmpty()) return {};
    const QDir dir(program);
    for (const QString& candidate : {dir.filePath(QStringLiteral("../share/kinema/translations")),
                                     dir.filePath(QStringLiteral("../translations")),
                                     dir.filePath(QStringLiteral("translations"))})
        if (hasTranslations(candidate)) return QDir::cleanPath(candidate);
    return {};
}

std::vector<LanguageChoice> availableLanguages() {
    std::vector<LanguageChoice> out{{kEnglish, QStringLiteral("English")}};
    const QString folder = translationsFolder();
    if (folder.isEmpty()) return out;
    for (const QString& file : QDir(folder).entryList({kFilePrefix + QStringLiteral("*") + kFileSuffix}, QDir::Files, QDir::Name)) {
        const QString code = file.mid(kFilePrefix.size(), file.size() - kFilePrefix.size() - kFileSuffix.size());
        if (code == kEnglish) continue;  // the plural forms of the source language, listed first already
        QString name = QLocale(code).nativeLanguageName();
        // "中文" alone does not say which script: the Simplified Chinese of mainland China.
        if (code == QStringLiteral("zh_CN")) name = QStringLiteral("简体中文");
        out.push_back({code, name.isEmpty() ? code : name});
    }
    return out;
}

QString chosenLanguage() { return settings()->value(QLatin1String(kLanguageKey)).toString(); }

void setChosenLanguage(const QString& code) {
    const auto s = settings();
    if (code.isEmpty())
        s->remove(QLatin1String(kLanguageKey));
    else
        s->setValue(QLatin1String(kLanguageKey), code);
}

QString resolvedLanguage(const QString& choice) {
    const std::vector<LanguageChoice> languages = availableLanguages();
    const auto offered = [&languages](const QString& code) {
        for (const LanguageChoice& l : languages)
            if (l.code == code) return true;
        return false;
    };
    if (!choice.isEmpty()) return offered(choice) ? choice : kEnglish;
    // The system's languages in order of preference ("zh-Hans-CN", "zh-CN", "zh", "en-US", ...): the first
    // that has a translation, by its full name or by its language alone.
    for (QString ui : QLocale::system().uiLanguages()) {
        ui.replace(QLatin1Char('-'), QLatin1Char('_'));
        if (ui.startsWith(kEnglish)) return kEnglish;
        const QLocale locale(ui);
        const QString full = locale.name();  // "zh_CN" for zh_Hans_CN
        if (offered(full)) return full;
        for (const LanguageChoice& l : languages)
            if (l.code.section(QLatin1Char('_'), 0, 0) == full.section(QLatin1Char('_'), 0, 0) && l.code != kEnglish)
                return l.code;
    }
    return kEnglish;
}

Translations::Translations() : m_kinema(std::make_unique<QTranslator>()), m_qt(std::make_unique<QTranslator>()) {}

Translations::~Translations() = default;

bool Translations::load(const QString& code) {
    m_language = kEnglish;
    const QString folder = translationsFolder();
    // English is the source; its file (kinema_en.qm) holds only the plural forms ("1 frame", "2 frames").
    if (code == kEnglish || code.isEmpty()) {
        if (!folder.isEmpty()) (void)m_kinema->load(kFilePrefix + kEnglish, folder);  // without it: "1 frame(s)"
        return true;
    }
    if (folder.isEmpty() || !m_kinema->load(kFilePrefix + code, folder)) return false;
    for (const QString& qtFolder : qtTranslationFolders())
        if (m_qt->load(QStringLiteral("qtbase_") + code, qtFolder)) break;
    m_language = code;
    return true;
}

void Translations::install() const {
    if (!m_kinema->isEmpty()) QCoreApplication::installTranslator(m_kinema.get());
    if (!m_qt->isEmpty()) QCoreApplication::installTranslator(m_qt.get());
}

void Translations::uninstall() const {
    QCoreApplication::removeTranslator(m_kinema.get());
    QCoreApplication::removeTranslator(m_qt.get());
}

QString Translations::translate(const char* context, const char* text, const char* disambiguation, int n) const {
    QString out = m_kinema->isEmpty() ? QString() : m_kinema->translate(context, text, disambiguation, n);
    if (out.isEmpty()) out = QString::fromUtf8(text);
    if (n >= 0) out.replace(QStringLiteral("%n"), QLocale().toString(n));
    return out;
}

Translations& programTranslations() {
    static Translations translations;
    static const bool loaded = [] {
        translations.load(resolvedLanguage(chosenLanguage()));
        return true;
    }();
    (void)loaded;
    return translations;
}

QString installProgramTranslations() {
    Translations& t = programTranslations();
    t.install();
    QLocale::setDefault(QLocale(t.language() == kEnglish ? QLocale::system().name() : t.language()));
    return t.language();
}

}  // namespace kinema::ui
