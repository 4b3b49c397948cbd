#pragma once

#include <document/document.h>
#include <editing/editingexport.h>
#include <motion/skeleton.h>

#include <Eigen/Geometry>

#include <QCoreApplication>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <limits>
#include <optional>
#include <vector>

namespace kinema {

// A closed run of frames [first, last] of a clip, as operations name one.
struct FrameInterval {
    int first = 0;
    int last = 0;
    int count() const { return last - first + 1; }
    FrameSpan span() const { return {first, count()}; }
    bool operator==(const FrameInterval&) const = default;
};

// Reads one operation's JSON parameters against the clip it runs on, for any
// technique. Each reader checks its value (frames inside the clip, joints and
// body parts by name with "did you mean", rotations in any Euler order or as
// a quaternion, numbers in their range), and writes the value it settled on,
// defaults included, into operation(): the explicit form an edit script
// records, which replays the same edit on any document holding the clip.
//
// The first problem is kept and every later read returns its fallback and
// does nothing, so a technique reads all its parameters in a row and checks
// ok() once. Messages name the parameter and say what is wrong in one style:
//   "keyFrame" is frame 5000, outside the clip (frames 0 to 463)
//   unknown joint "RightArmm" (did you mean "RightArm"?)
class KINEMA_EDITING_EXPORT ParameterReader {
    Q_DECLARE_TR_FUNCTIONS(kinema::ParameterReader)
public:
    // Checks what every operation needs before any parameter is read: the
    // clip exists and has frames, "technique" (when given) names `technique`,
    // and every key is one of `known` ("technique" is always known).
    ParameterReader(const Document& document, ClipId clip, const QJsonObject& json, const QString& technique,
                    const QStringList& known);
    // For operations that act on no clip (pose tree edits): the same checks
    // of "technique" and the keys; the frame and joint readers then fail.
    ParameterReader(const Document& document, const QJsonObject& json, const QString& technique,
                    const QStringList& known);

    bool ok() const { return m_error.isEmpty(); }
    const QString& error() const { return m_error; }
    // Keeps the first message; returns false so a check can end with it.
    bool fail(const QString& message);

    const Document& document() const { return m_document; }
    ClipId clipId() const { return m_clipId; }
    // The clip; only while the reader was constructed ok().
    const Clip& clip() const { return *m_clip; }
    const Skeleton& skeleton() const { return m_clip->motion.skeleton(); }
    int frameCount() const { return m_frameCount; }
    const QJsonObject& json() const { return m_json; }
    bool has(const QString& key) const { return m_json.contains(key); }

    // The explicit operation: {"technique": id} and every value read so far.
    const QJsonObject& operation() const { return m_operation; }
    void record(const QString& key, const QJsonValue& value) { m_operation[key] = value; }

    // --- parameters; `what` says what a missing required one is for ---
    static constexpr double kUnbounded = std::numeric_limits<double>::infinity();
    double number(const QString& key, std::optional<double> fallback = std::nullopt, double min = -kUnbounded,
                  double max = kUnbounded, const QString& what = {});
    // An eq. 1 similarity threshold: a correlation in [-1, 1].
    double threshold(const QString& key = QStringLiteral("threshold"), double fallback = 0.7);
    int frame(const QString& key, std::optional<int> fallback = std::nullopt, const QString& what = {});
    // Sorted, duplicates dropped.
    std::vector<int> frames(const QString& key, std::optional<std::vector<int>> fallback = std::nullopt);
    // [first, last] or {"first": F, "last": L}, both inside the clip, first <= last.
    FrameInterval interval(const QString& key, std::optional<FrameInterval> fallback = std::nullopt);
    // A joint by name; -1 once failed.
    int joint(const QString& key = QStringLiteral("joint"), const QString& what = {});
    // A body part by name ("left-arm", "upper-body", ...), `fallback` when absent.
    BodyPart bodyPart(const QString& key = QStringLiteral("part"), std::optional<BodyPart> fallback = std::nullopt);
    // "rotation" [x, y, z] degrees in "order" (default: `joint`'s own channel
    // order, XYZ without a joint), or "quaternion" [w, x, y, z], exactly one
    // of the two. Unit; identity once failed. Records the form it was given in.
    Eigen::Quaterniond rotation(int joint = -1, const QString& key = QStringLiteral("rotation"),
                                const QString& quaternionKey = QStringLiteral("quaternion"),
                                const QString& orderKey = QStringLiteral("order"));
    // Another clip of the document: by id (a number) or by the path it was
    // imported from, or its name (a string). kNoClip once failed.
    ClipId clipReference(const QString& key);
    // Steps of one drag share a non-zero id (0: not a drag). Never recorded:
    // a script replays the drag's end as one edit.
    quint64 dragId(const QString& key = QStringLiteral("dragId"));

    // --- pieces, for parameters of a technique's own shape; `label` names
    // the value in messages ("\"interval\"[2].frame") ---
    static QString label(const QString& key) { return QStringLiteral("\"%1\"").arg(key); }
    bool readNumber(const QJsonValue& value, const QString& label, double* number);
    bool readFrame(const QJsonValue& value, const QString& label, int* frame);
    bool readFrameArray(const QJsonValue& value, const QString& label, std::vector<int>* frames);

    // Up to `count` of `candidates` closest to `name` (containment first, then
    // edit distance, case folded), quoted, for "did you mean" messages.
    static QStringList closeNames(const QStringList& candidates, const QString& name, int count = 4);
    static QStringList jointNames(const Skeleton& skeleton);

private:
    bool missing(const QString& key, const QString& what);
    void checkKeys(const QString& technique, const QStringList& known);

    const Document& m_document;
    ClipId m_clipId;
    const QJsonObject m_json;  // const: operator[] on a non-const one inserts the key
    const Clip* m_clip = nullptr;
    int m_frameCount = 0;
    QString m_error;
    QJsonObject m_operation;
};

}  // namespace kinema
