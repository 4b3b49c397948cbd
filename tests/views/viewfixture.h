#pragma once

#include "recordinghandler.h"
#include "testdata.h"

#include <document/documentcommand.h>
#include <editing/techniqueregistry.h>
#include <views/workbench.h>

#include <QString>

#include <algorithm>
#include <vector>

namespace kinema::test {

// What a view test stands on: a document, a technique registry and a
// workbench whose pose edits go to a RecordingHandler.
struct ViewFixture {
    Document document;
    TechniqueRegistry registry;
    Workbench workbench{document, registry};
    RecordingHandler handler{document};

    ViewFixture() { setPoseEditHandler(workbench, &handler); }
    ~ViewFixture() { setPoseEditHandler(workbench, nullptr); }

    // Adds a shipped clip (tests/data/mocap) through the undo stack, as an
    // import does; returns its id.
    ClipId addClip(const char* file, const QString& name)
    {
        const std::vector<ClipId> before = document.clipIds();
        document.undoStack().push(
            new AddClipCommand(document, prepareClip(loadClip(file), name, QString::fromStdString(mocapPath(file)))));
        for (ClipId id : document.clipIds())
            if (std::find(before.begin(), before.end(), id) == before.end())
                return id;
        return kNoClip;
    }
};

}  // namespace kinema::test
