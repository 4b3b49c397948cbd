#pragma once

#include <QLocale>
#include <QTranslator>

namespace kinema {

// The translators of one session: Kinema's own catalogue (built from
// translations/kinema_*.ts into the :/i18n resource) and Qt's qtbase catalogue
// when the system has it. Installed on construction, removed on destruction.
class Translations {
public:
    // `language` is a code like "de" or "ja_JP"; empty follows the system
    // locale. A named language also becomes the default QLocale, so numbers
    // and dates match the menus.
    explicit Translations(const QString& language = {});
    ~Translations();
    Translations(const Translations&) = delete;
    Translations& operator=(const Translations&) = delete;

    QLocale locale() const { return m_locale; }
    // False when no Kinema catalogue matched (the UI stays in English, with
    // the English plural forms).
    bool loaded() const { return m_kinemaLoaded; }

    // The languages Kinema ships a catalogue for ("de", "ja").
    static QStringList availableLanguages();

private:
    QLocale m_locale;
    QTranslator m_kinema;
    QTranslator m_qtBase;
    bool m_kinemaLoaded = false;
    bool m_kinemaInstalled = false;  // the language's catalogue or the English fallback
    bool m_qtBaseLoaded = false;
};

}  // namespace kinema
