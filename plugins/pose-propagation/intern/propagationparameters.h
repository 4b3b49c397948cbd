#pragma once

#include <document/document.h>
#include <editing/parameterreader.h>
#include <motion/displacementcurve.h>

#include <Eigen/Geometry>

#include <QJsonObject>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace kinema::intern {

// One operation's parameters, validated against the clip and resolved to what
// the edit needs: every default filled in from the document, so `operation`
// (the explicit JSON form) replays the same edit on any document holding the
// same clip, whatever its key poses, bars or selection are by then.
struct Parameters {
    int keyFrame = -1;
    std::vector<int> keyPoses;  // sorted, unique
    double threshold = 0.7;
    std::vector<int> selected;  // sorted key frames, keyFrame included
    int joint = -1;
    Eigen::Quaterniond offset = Eigen::Quaterniond::Identity();  // unit
    std::vector<DisplacementKey> bars;                           // one per selected key, same order
    quint64 dragId = 0;
    QJsonObject operation;
};

// What the continued drag (if any) already decided, so a step of a drag keeps
// the selection its first step made even while the features move under it.
struct DragContext {
    const QJsonObject* firstOperation = nullptr;
    // The clip's local rotations as the drag found them (empty without a
    // drag): automatic bar ends are measured on these, so each step blends
    // over the frames the first one did.
    std::function<Eigen::Quaterniond(int frame, int joint)> originRotation;
};

// Reads and checks the operation through `reader` (which already checked the
// clip, the technique and the parameter names); on failure returns nothing
// and the reader holds a message naming the parameter and what is wrong.
std::optional<Parameters> parse(ParameterReader& reader, quint64 dragId, const DragContext& drag);

// The parameters an operation may have.
const QStringList& parameterNames();

}  // namespace kinema::intern
