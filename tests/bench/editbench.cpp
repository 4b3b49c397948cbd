// Pose propagation on the long clip: one edit's apply (run + push, which is
// the redo) and undo, its undo memory, and how the cost follows the frames
// inside the bars rather than the clip's length.

#include "benchsupport.h"

#include <posepropagation.h>

#include <document/document.h>
#include <document/documentcommand.h>
#include <formats/bvhreader.h>

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace kinema::bench {

namespace {

using Clock = std::chrono::steady_clock;

struct EditFigures {
    double applyBest = 0.0, applyMedian = 0.0;
    double undoBest = 0.0, undoMedian = 0.0;
    int barFrames = 0;
    int keyPoses = 0;
    int joints = 0;
    std::size_t undoBytes = 0;
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

const MotionEditCommand* topEdit(const Document& document)
{
    const QUndoStack& stack = document.undoStack();
    return dynamic_cast<const MotionEditCommand*>(stack.command(stack.index() - 1));
}

// Runs `op` `repeats` times, undoing each: apply = PosePropagation::run (it
// builds the command and pushes it, and the push is the redo), undo = the
// stack's undo. Every run after the first also frees the undone command the
// push replaces, as an editing session does.
EditFigures measure(Document& document, ClipId clip, const QJsonObject& op, int repeats)
{
    std::vector<double> apply, undo;
    EditFigures figures;
    for (int i = 0; i < repeats; ++i) {
        const auto start = Clock::now();
        const RunResult r = PosePropagation::run(document, clip, op);
        const auto applied = Clock::now();
        if (!r.ok)
            throw std::runtime_error(r.message.toStdString());
        const MotionEditCommand* command = topEdit(document);
        figures.barFrames = command->delta().coveredFrames();
        figures.joints = command->delta().maskedJointCount();
        figures.undoBytes = command->delta().byteSize();
        figures.keyPoses = static_cast<int>(command->operation()["select"].toArray().size());
        const auto undoStart = Clock::now();
        document.undoStack().undo();
        const auto undone = Clock::now();
        apply.push_back(std::chrono::duration<double>(applied - start).count());
        undo.push_back(std::chrono::duration<double>(undone - undoStart).count());
    }
    figures.applyBest = *std::min_element(apply.begin(), apply.end());
    figures.applyMedian = median(apply);
    figures.undoBest = *std::min_element(undo.begin(), undo.end());
    figures.undoMedian = median(undo);
    return figures;
}

std::string kilobytes(std::size_t bytes)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f KB", bytes / 1024.0);
    return text;
}

std::string describe(const EditFigures& f)
{
    char text[160];
    std::snprintf(text, sizeof text, "%d key poses, %d bar frames, %d joint(s), undo memory %s, median %.3f ms",
                  f.keyPoses, f.barFrames, f.joints, kilobytes(f.undoBytes).c_str(), f.applyMedian * 1000.0);
    return text;
}

QJsonArray toJson(const std::vector<int>& frames)
{
    QJsonArray a;
    for (int f : frames)
        a.append(f);
    return a;
}

}  // namespace

void runEditBench()
{
    const Motion longMotion = BvhReader::readFile(longClipPath());
    const Motion shortMotion = BvhReader::readFile(dataPath("mocap/long_basketball_cmu_06_13.bvh"));
    Document document;
    const auto prepareStart = Clock::now();
    auto* add = new AddClipCommand(document, prepareClip(longMotion, QStringLiteral("long"), QString()));
    const double prepareTime = std::chrono::duration<double>(Clock::now() - prepareStart).count();
    document.undoStack().push(add);
    const ClipId clip = add->clipId();
    const Clip& c = *document.clip(clip);
    const std::vector<int>& keys = c.keyPoses.frames;

    char heading[160];
    std::snprintf(heading, sizeof heading,
                  "pose propagation on the long clip (%d frames, %zu key poses; clip prepared in %s)",
                  c.motion.frameCount(), keys.size(), seconds(prepareTime).c_str());
    printHeading(heading);

    // The chosen pose and its similar ones, as the timeline's click selects
    // them (the similarity of every frame is the document's, computed once).
    const int chosen = keys[keys.size() / 2];
    const auto similarStart = Clock::now();
    const PoseSimilarity similarity = document.similarity(clip);
    const double similarityTime = std::chrono::duration<double>(Clock::now() - similarStart).count();
    std::vector<int> similar;
    for (int index : similarity.similarKeyPoses(keys, static_cast<int>(keys.size() / 2), 0.7, true))
        similar.push_back(keys[index]);
    auto op = [&](const char* joint, const QJsonArray& rotation, const QJsonValue& select) {
        return QJsonObject{{"keyFrame", chosen}, {"joint", joint}, {"rotation", rotation}, {"select", select}};
    };

    // The GUI path: explicit selection (the pose editor sends the selection).
    const EditFigures shoulder = measure(document, clip, op("RightArm", {0, 0, 15}, toJson(similar)), 15);
    printRow(BenchRow::atMost("shoulder edit, similar key poses: apply", {shoulder.applyBest, Unit::FineSeconds}, 0.016,
                              describe(shoulder)));
    printRow(BenchRow::atMost("shoulder edit, similar key poses: undo", {shoulder.undoBest, Unit::FineSeconds}, 0.016,
                              "median " + fineSeconds(shoulder.undoMedian)));

    // Feet chains and root lift: a hip extension that sinks feet.
    const EditFigures hip = measure(document, clip, op("RightUpLeg", {-30, 0, 0}, toJson(similar)), 15);
    printRow(
        BenchRow::atMost("hip edit with floor lift: apply", {hip.applyBest, Unit::FineSeconds}, 0.016, describe(hip)));
    printRow(BenchRow::atMost("hip edit with floor lift: undo", {hip.undoBest, Unit::FineSeconds}, 0.016,
                              "median " + fineSeconds(hip.undoMedian)));

    // A pose editor drag: every step recomputed from where the drag began
    // and merged into the one command (the operation editPose builds).
    {
        const int arm = c.motion.skeleton().findJoint("RightArm");
        document.selection().setClip(clip);
        document.selection().chooseKeyPose(chosen);
        const quint64 dragId = newDragId();
        std::vector<double> steps;
        for (int i = 1; i <= 30; ++i) {
            const Eigen::Quaterniond q(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()));
            const QJsonObject step = PosePropagation::poseEditOperation(document, clip, chosen, arm, q, dragId);
            const auto start = Clock::now();
            const RunResult r = PosePropagation::run(document, clip, step);
            steps.push_back(std::chrono::duration<double>(Clock::now() - start).count());
            if (!r.ok)
                throw std::runtime_error(r.message.toStdString());
        }
        const int commands = document.undoStack().count();
        document.undoStack().undo();
        char note[96];
        std::snprintf(note, sizeof note, "30 steps, %zu key poses, %d command(s) after it, median %.3f ms",
                      document.selection().keyFrames().size(), commands - 1, median(steps) * 1000.0);
        const double best = *std::min_element(steps.begin() + 1, steps.end());
        printRow(BenchRow::atMost("shoulder drag, one merged step", {best, Unit::FineSeconds}, 0.016, note));
    }

    // Headless "auto": eq. 1 against every key pose, from the document's
    // features, which the previous edit left dirty over its frames.
    const EditFigures automatic = measure(document, clip, op("RightArm", {0, 0, 15}, QStringLiteral("auto")), 9);
    printRow(BenchRow::shown("shoulder edit, select \"auto\": apply", fineSeconds(automatic.applyBest),
                             describe(automatic) + "; first similarity " + seconds(similarityTime)));

    // Cost against bar frames: one key pose, the similar ones, every key pose.
    printHeading("cost follows the frames inside the bars (shoulder edit, long clip)");
    const EditFigures one = measure(document, clip, op("RightArm", {0, 0, 15}, QJsonArray{chosen}), 25);
    std::vector<int> every(keys.begin(), keys.end());
    const EditFigures all = measure(document, clip, op("RightArm", {0, 0, 15}, toJson(every)), 5);
    for (const auto& [name, f] : {std::pair<const char*, const EditFigures&>{"1 key pose", one},
                                  {"similar key poses", shoulder},
                                  {"every key pose (whole clip)", all}}) {
        char perFrame[64];
        std::snprintf(perFrame, sizeof perFrame, "%.3f us per bar frame", f.applyBest * 1e6 / std::max(1, f.barFrames));
        printRow(BenchRow::shown(std::string(name) + ": apply / undo",
                                 fineSeconds(f.applyBest) + " / " + fineSeconds(f.undoBest),
                                 describe(f) + ", " + perFrame));
    }

    // The same one-key edit on the clip a tenth as long: the same cost.
    Document shortDocument;
    auto* addShort = new AddClipCommand(shortDocument, prepareClip(shortMotion, QStringLiteral("short"), QString()));
    shortDocument.undoStack().push(addShort);
    const Clip& shortClip = *shortDocument.clip(addShort->clipId());
    const int shortChosen = shortClip.keyPoses.frames[shortClip.keyPoses.frames.size() / 2];
    const EditFigures shortOne = measure(shortDocument, addShort->clipId(),
                                         QJsonObject{{"keyFrame", shortChosen},
                                                     {"joint", "RightArm"},
                                                     {"rotation", QJsonArray{0, 0, 15}},
                                                     {"select", QJsonArray{shortChosen}}},
                                         25);
    char shortName[96];
    std::snprintf(shortName, sizeof shortName, "1 key pose, %d-frame clip", shortClip.motion.frameCount());
    printRow(BenchRow::shown(std::string(shortName) + ": apply / undo",
                             fineSeconds(shortOne.applyBest) + " / " + fineSeconds(shortOne.undoBest),
                             describe(shortOne)));
    double sink = 0.0;
    const double copyTime = bestOf(5, [&] {
        const Motion copy = c.motion;
        sink += copy.rotations()[copy.rotations().size() / 2].w();
    });
    // Printed so the copy cannot be optimised away.
    const std::string copyNote = "what a command holding a clip copy would pay per edit (checksum " +
                                 std::to_string(static_cast<int>(sink)) + ")";
    printRow(BenchRow::shown("peer: copying the long clip once", seconds(copyTime), copyNote));
}

}  // namespace kinema::bench
