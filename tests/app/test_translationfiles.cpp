// translations/kinema_*.ts: complete (every string the sources have, each
// translated, none unfinished), with the placeholders and accelerators of
// its source. Fails as soon as someone adds a tr() string and does not
// translate it.

#include "gltestsupport.h"

#include <testpaths.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

namespace {

struct Message {
    QString context;
    QString source;
    QString comment;
    QStringList translations;  // one, or the numerus forms
    QString type;              // "", "unfinished", "vanished", "obsolete"
    bool numerus = false;
};

struct TsFile {
    QString language;
    QList<Message> messages;
    QString error;
};

TsFile readTs(const QString& path)
{
    TsFile ts;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        ts.error = path + QStringLiteral(": ") + file.errorString();
        return ts;
    }
    QXmlStreamReader xml(&file);
    QString context;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == QLatin1String("TS")) {
            ts.language = xml.attributes().value(QLatin1String("language")).toString();
        } else if (xml.name() == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (xml.name() == QLatin1String("message")) {
            Message message;
            message.context = context;
            message.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
            while (!(xml.isEndElement() && xml.name() == QLatin1String("message")) && !xml.atEnd()) {
                xml.readNext();
                if (!xml.isStartElement())
                    continue;
                if (xml.name() == QLatin1String("source")) {
                    message.source = xml.readElementText();
                } else if (xml.name() == QLatin1String("comment")) {
                    message.comment = xml.readElementText();
                } else if (xml.name() == QLatin1String("translation")) {
                    message.type = xml.attributes().value(QLatin1String("type")).toString();
                    if (!message.numerus) {
                        message.translations << xml.readElementText();
                    }
                } else if (xml.name() == QLatin1String("numerusform")) {
                    message.translations << xml.readElementText();
                }
            }
            ts.messages << message;
        }
    }
    if (xml.hasError())
        ts.error = QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(xml.errorString());
    return ts;
}

QSet<QString> placeholders(const QString& text)
{
    static const QRegularExpression pattern(QStringLiteral("%(\\d+|n)"));
    QSet<QString> found;
    for (const QRegularExpressionMatch& match : pattern.globalMatch(text))
        found.insert(match.captured(0));
    return found;
}

// "&File", "Save &As…", "&%1 %2": an ampersand that is not "&&" and not an
// HTML entity.
bool hasAccelerator(const QString& text)
{
    static const QRegularExpression pattern(QStringLiteral("(^|[^&])&([^&\\s;]+(?!;)|%)"));
    if (text.contains(QLatin1String("&lt;")) || text.contains(QLatin1String("&gt;")) ||
        text.contains(QLatin1String("&amp;")))
        return false;
    return pattern.match(text).hasMatch();
}

QString where(const Message& m)
{
    return m.context + QStringLiteral(" / \"") + m.source + QLatin1Char('"');
}

int requiredForms(const QString& language)
{
    return language.startsWith(QLatin1String("ja")) ? 1 : 2;
}

const QStringList kSourceFolders = {QStringLiteral("app/kinema"), QStringLiteral("modules/views"),
                                    QStringLiteral("modules/document"), QStringLiteral("modules/editing"),
                                    QStringLiteral("plugins")};

// lupdate over the sources into a copy of `file` (with `options`): what the
// file would be if it were refreshed now. Empty error on success.
TsFile refreshedCopy(const QString& file, const QStringList& options, QTemporaryDir& folder, QString* error)
{
    const QString copy = folder.filePath(QFileInfo(file).fileName());
    QFile::copy(file, copy);
    QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
    QStringList arguments{QStringLiteral("-silent"), QStringLiteral("-no-obsolete"), QStringLiteral("-locations"),
                          QStringLiteral("none")};
    arguments << options;
    for (const QString& folderName : kSourceFolders)
        arguments << kinema::test::sourceDir() + QLatin1Char('/') + folderName;
    arguments << QStringLiteral("-ts") << copy;
    QProcess process;
    process.start(kinema::test::lupdateExecutable(), arguments);
    if (!process.waitForFinished(120000) || process.exitCode() != 0)
        *error = QStringLiteral("lupdate failed: ") + QString::fromLocal8Bit(process.readAllStandardError());
    return readTs(copy);
}

}  // namespace

class TestTranslationFiles : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void everyMessageIsTranslated_data();
    void everyMessageIsTranslated();
    void everySourceStringIsInTheFile_data();
    void everySourceStringIsInTheFile();
    void englishHasEveryPluralForm();
    void germanSaysBildNotFrame();
};

void TestTranslationFiles::everyMessageIsTranslated_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("de") << kinema::test::sourceFile("translations/kinema_de.ts");
    QTest::newRow("ja") << kinema::test::sourceFile("translations/kinema_ja.ts");
}

void TestTranslationFiles::everyMessageIsTranslated()
{
    QFETCH(QString, file);
    const TsFile ts = readTs(file);
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    QVERIFY(!ts.language.isEmpty());
    QVERIFY(ts.messages.size() > 100);

    QStringList problems;
    int sameAsSource = 0;
    int live = 0;
    for (const Message& m : ts.messages) {
        if (m.type == QLatin1String("vanished") || m.type == QLatin1String("obsolete"))
            continue;
        ++live;
        if (m.type == QLatin1String("unfinished")) {
            problems << QStringLiteral("unfinished: ") + where(m);
            continue;
        }
        if (m.numerus && m.translations.size() < requiredForms(ts.language))
            problems << QStringLiteral("missing plural forms: ") + where(m);
        for (const QString& t : m.translations) {
            if (t.trimmed().isEmpty()) {
                problems << QStringLiteral("empty: ") + where(m);
                continue;
            }
            QSet<QString> expected = placeholders(m.source);
            QSet<QString> found = placeholders(t);
            if (m.numerus && ts.language.startsWith(QLatin1String("ja"))) {
                // One form for every count: %n may be left out where the
                // Japanese does not need the number.
                expected.remove(QStringLiteral("%n"));
                found.remove(QStringLiteral("%n"));
            }
            if (expected != found)
                problems << QStringLiteral("placeholders differ: ") + where(m) + QStringLiteral(" -> \"") + t +
                                QLatin1Char('"');
            if (hasAccelerator(m.source) && !hasAccelerator(t))
                problems << QStringLiteral("accelerator lost: ") + where(m) + QStringLiteral(" -> \"") + t +
                                QLatin1Char('"');
        }
        if (!m.translations.isEmpty() && m.translations.first() == m.source)
            ++sameAsSource;
    }
    if (ts.language.startsWith(QLatin1String("ja"))) {
        // Japanese shares almost nothing with English: many identical strings
        // mean the English was copied in.
        QVERIFY2(sameAsSource * 10 < live,
                 qPrintable(QStringLiteral("%1 of %2 identical").arg(sameAsSource).arg(live)));
    }
    QVERIFY2(problems.isEmpty(), qPrintable(QString::number(problems.size()) + QStringLiteral(" problems:\n") +
                                            problems.join(QLatin1Char('\n'))));
}

void TestTranslationFiles::everySourceStringIsInTheFile_data()
{
    everyMessageIsTranslated_data();
}

void TestTranslationFiles::everySourceStringIsInTheFile()
{
    // lupdate over the sources into a copy: a string the file lacks comes
    // out unfinished, a string it keeps but the sources dropped is removed.
    QFETCH(QString, file);
    if (!QFileInfo::exists(kinema::test::lupdateExecutable()))
        QSKIP("lupdate is not installed");
    QTemporaryDir folder;
    QString error;
    const TsFile updated = refreshedCopy(file, {}, folder, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const TsFile original = readTs(file);
    QVERIFY2(updated.error.isEmpty(), qPrintable(updated.error));
    QSet<QString> known;
    for (const Message& m : original.messages)
        known.insert(m.context + QLatin1Char('\x1f') + m.source + QLatin1Char('\x1f') + m.comment);
    QStringList missing;
    for (const Message& m : updated.messages) {
        if (m.type == QLatin1String("unfinished") ||
            !known.contains(m.context + QLatin1Char('\x1f') + m.source + QLatin1Char('\x1f') + m.comment))
            missing << where(m);
    }
    QVERIFY2(missing.isEmpty(),
             qPrintable(QString::number(missing.size()) +
                        QStringLiteral(" strings in the sources are not translated in ") + QFileInfo(file).fileName() +
                        QStringLiteral(" (run lupdate, translate):\n") + missing.join(QLatin1Char('\n'))));
}

void TestTranslationFiles::englishHasEveryPluralForm()
{
    // The English catalogue holds the %n messages only, each with its two forms.
    const QString file = kinema::test::sourceFile("translations/kinema_en.ts");
    if (!QFileInfo::exists(kinema::test::lupdateExecutable()))
        QSKIP("lupdate is not installed");
    QTemporaryDir folder;
    QString error;
    const TsFile updated = refreshedCopy(file, {QStringLiteral("-pluralonly")}, folder, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY2(updated.error.isEmpty(), qPrintable(updated.error));
    QVERIFY(!updated.messages.isEmpty());
    QStringList problems;
    for (const Message& m : updated.messages) {
        if (!m.numerus)
            problems << QStringLiteral("not a plural message: ") + where(m);
        else if (m.type == QLatin1String("unfinished") || m.translations.size() != 2 ||
                 placeholders(m.translations.at(0)) != placeholders(m.source) ||
                 placeholders(m.translations.at(1)) != placeholders(m.source))
            problems << QStringLiteral("forms missing or wrong: ") + where(m);
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
}

void TestTranslationFiles::germanSaysBildNotFrame()
{
    // The catalogue's terminology (translations/README.md): a frame is „Bild“.
    // Case-sensitive and whole words, so the JSON field names "frame" and
    // "keyFrame" quoted in messages stay allowed; "Schlüssel-Frame" is not.
    const TsFile ts = readTs(kinema::test::sourceFile("translations/kinema_de.ts"));
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    static const QRegularExpression english(QStringLiteral("\\bFrames?\\b"));
    QStringList found;
    int bild = 0;
    for (const Message& m : ts.messages) {
        for (const QString& t : m.translations) {
            if (english.match(t).hasMatch())
                found << where(m) + QStringLiteral(" -> \"") + t + QLatin1Char('"');
            if (t.contains(QLatin1String("Bild")))
                ++bild;
        }
    }
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
    // The frame counter, the curve editor's axis and the messages use it.
    QVERIFY2(bild >= 20, qPrintable(QString::number(bild)));
}

QTEST_GUILESS_MAIN(TestTranslationFiles)
#include "test_translationfiles.moc"
