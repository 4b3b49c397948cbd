#include "translations.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>

namespace kinema {

namespace {
const QString kResourceDir = QStringLiteral(":/i18n");
}

Translations::Translations(const QString& language)
    : m_locale(language.isEmpty() ? QLocale::system() : QLocale(language))
{
    if (!language.isEmpty())
        QLocale::setDefault(m_locale);
    // QTranslator::load(QLocale, ...) walks the locale's UI languages, so
    // "de_AT" finds kinema_de.qm.
    m_kinemaLoaded = m_kinema.load(m_locale, QStringLiteral("kinema"), QStringLiteral("_"), kResourceDir);
    // No catalogue for the language (or the C locale): the interface is the
    // English source text, which still needs English plural forms.
    m_kinemaInstalled = m_kinemaLoaded || m_kinema.load(QStringLiteral("kinema_en"), kResourceDir);
    if (m_kinemaInstalled)
        QCoreApplication::installTranslator(&m_kinema);
    m_qtBaseLoaded = m_qtBase.load(m_locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                                   QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    if (m_qtBaseLoaded)
        QCoreApplication::installTranslator(&m_qtBase);
}

Translations::~Translations()
{
    if (m_kinemaInstalled)
        QCoreApplication::removeTranslator(&m_kinema);
    if (m_qtBaseLoaded)
        QCoreApplication::removeTranslator(&m_qtBase);
}

QStringList Translations::availableLanguages()
{
    QStringList languages;
    const QStringList files = QDir(kResourceDir).entryList({QStringLiteral("kinema_*.qm")}, QDir::Files, QDir::Name);
    for (const QString& file : files)
        languages << file.mid(7, file.size() - 7 - 3);
    return languages;
}

}  // namespace kinema
