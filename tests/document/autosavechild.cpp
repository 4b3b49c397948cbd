// A session that autosaves and then waits to be killed: test_autosave starts
// it, waits for "saved PATH", and kills it as a crash would.
//
// Usage: document_autosave_child FOLDER BVH PROJECTNAME

#include "documenttestutil.h"

#include <document/autosave.h>
#include <document/document.h>
#include <document/documentcommand.h>
#include <formats/bvhreader.h>

#include <QCoreApplication>
#include <QTextStream>

#include <cstdio>

using namespace kinema;

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() != 4) {
        std::fprintf(stderr, "usage: document_autosave_child FOLDER BVH PROJECTNAME\n");
        return 2;
    }
    Document document;
    Clip clip;
    clip.name = QStringLiteral("walk");
    clip.motion = BvhReader::readFile(args[2].toStdString());
    auto* add = new AddClipCommand(document, clip);
    document.undoStack().push(add);
    document.setFileName(args[3]);
    // The same edit test_autosave applies to check what it recovers.
    MotionDelta delta = MotionDelta::capture(document.clip(add->clipId())->motion, {{40, 60}},
                                             JointMask::all(clip.motion.jointCount()));
    test::editAfter(delta, 2024);
    document.undoStack().push(new MotionEditCommand(document, add->clipId(), delta, QStringLiteral("edit")));

    Autosave autosave(document, args[1]);
    QString error;
    if (!autosave.saveNow(&error)) {
        std::fprintf(stderr, "autosave failed: %s\n", qPrintable(error));
        return 1;
    }
    std::printf("saved %s\n", qPrintable(autosave.sessionPath()));
    std::fflush(stdout);
    return app.exec();  // until killed
}
