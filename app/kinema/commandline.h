#pragma once

#include <QString>
#include <QStringList>

namespace kinema {

// What `kinema [--lang CODE] [FILE]` asks for. Qt's own arguments (-platform,
// -style, ...) are taken out by QApplication before this runs.
struct CommandLine {
    QString language;  // --lang CODE; empty: follow the system locale
    QString file;      // a project (.kinema) or a clip to import; empty: the sample
    QString error;     // a readable usage error; the caller prints it and exits

    // `arguments` as QCoreApplication::arguments() gives them (program first).
    // --help and --version print and exit, as QCommandLineParser does.
    static CommandLine parse(const QStringList& arguments);

    // Only the --lang value, read before translations are installed so that
    // --help and parse errors already speak the chosen language.
    static QString languageIn(const QStringList& arguments);
};

}  // namespace kinema
