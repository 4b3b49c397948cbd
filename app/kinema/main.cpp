// kinema: the desktop application. main() makes the session's objects and
// hands them down; see application.h.

#include "application.h"
#include "commandline.h"
#include "translations.h"

#include <runtime/processmemory.h>

#include <QApplication>
#include <QSurfaceFormat>

#include <cstdio>

int main(int argc, char** argv)
{
    kinema::runtime::retainFreedMemory();
    // OpenSceneGraph here is a GL2 build: a compatibility profile for every
    // QOpenGLWidget, set before the first context exists.
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setProfile(QSurfaceFormat::CompatibilityProfile);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    kinema::setApplicationIdentity();

    const QStringList arguments = QCoreApplication::arguments();
    kinema::Translations translations(kinema::CommandLine::languageIn(arguments));
    const kinema::CommandLine commandLine = kinema::CommandLine::parse(arguments);
    if (!commandLine.error.isEmpty()) {
        std::fprintf(stderr, "kinema: %s\n", qPrintable(commandLine.error));
        return 64;  // EX_USAGE, as kinema-cli
    }

    kinema::Application application;
    application.loadPlugins();
    application.start(commandLine.file);
    return app.exec();
}
