#include "commandline.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace kinema {

CommandLine CommandLine::parse(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate("CommandLine", "Kinema, a motion capture editor."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption lang(
        QStringLiteral("lang"),
        QCoreApplication::translate("CommandLine", "Use the language CODE (de, ja, en) instead of the system's."),
        QCoreApplication::translate("CommandLine", "CODE"));
    parser.addOption(lang);
    parser.addPositionalArgument(
        QCoreApplication::translate("CommandLine", "file"),
        QCoreApplication::translate(
            "CommandLine", "A Kinema project (.kinema) to open or a clip (BVH, FBX, glTF, Collada) to import."),
        QCoreApplication::translate("CommandLine", "[file]"));

    CommandLine result;
    if (!parser.parse(arguments)) {
        result.error = parser.errorText();
        return result;
    }
    if (parser.isSet(QStringLiteral("help")))
        parser.showHelp(0);
    if (parser.isSet(QStringLiteral("version")))
        parser.showVersion();
    result.language = parser.value(lang);
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        result.error = QCoreApplication::translate("CommandLine", "Only one file can be opened at start.");
        return result;
    }
    if (!positional.isEmpty())
        result.file = positional.first();
    return result;
}

QString CommandLine::languageIn(const QStringList& arguments)
{
    for (qsizetype i = 1; i < arguments.size(); ++i) {
        const QString& argument = arguments[i];
        if (argument == QLatin1String("--"))
            break;
        if ((argument == QLatin1String("--lang") || argument == QLatin1String("-lang")) && i + 1 < arguments.size())
            return arguments[i + 1];
        for (const QLatin1String prefix : {QLatin1String("--lang="), QLatin1String("-lang=")}) {
            if (argument.startsWith(prefix))
                return argument.mid(prefix.size());
        }
    }
    return {};
}

}  // namespace kinema
