#include "propagationparameters.h"

#include <motion/rotation.h>

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace kinema::propagation {

namespace {

// Frame counts and joint indices beyond this are not ints a clip can have.
constexpr double kLargestInt = 2147483647.0;
// dragId travels as a JSON number (a double): integers up to 2^53 are exact.
constexpr double kLargestExactInteger = 9007199254740992.0;

const QStringList& knownKeys()
{
    static const QStringList keys = {"technique", "keyFrame", "keyPoses",   "threshold", "select", "joint",
                                     "rotation",  "order",    "quaternion", "interval",  "dragId"};
    return keys;
}

int editDistance(const QString& a, const QString& b)
{
    std::vector<int> row(b.size() + 1);
    for (int j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (int i = 1; i <= a.size(); ++i) {
        int diagonal = row[0];
        row[0] = i;
        for (int j = 1; j <= b.size(); ++j) {
            const int up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

QString frameList(const std::vector<int>& frames, int limit = 12)
{
    QStringList parts;
    for (size_t i = 0; i < frames.size() && static_cast<int>(i) < limit; ++i)
        parts << QString::number(frames[i]);
    if (static_cast<int>(frames.size()) > limit)
        parts << QStringLiteral("…");
    return parts.join(QStringLiteral(", "));
}

// The key poses Document::similarity(clip).similarKeyPoses(keyPoses, chosen,
// threshold, true) selects, computed without that call: it returns a copy of
// the clip's standardised features (7 MB on the 49,060-frame bench clip, and
// rebuilt after every edit), which costs 50 ms or more where the edit itself
// costs under one. The statistics here are PoseSimilarity's, summed in the
// same order, so the selection is the same to the last bit; only the key
// poses' vectors are standardised.
std::vector<int> similarKeyFrames(const Document& document, ClipId clip, const std::vector<int>& keyPoses, int keyFrame,
                                  double threshold)
{
    const std::vector<PoseFeatureVector>& features = document.frameFeatures(clip);
    const Clip* c = document.clip(clip);
    std::vector<int> out;
    if (!c || features.size() != static_cast<size_t>(c->motion.frameCount())) {
        const auto it = std::lower_bound(keyPoses.begin(), keyPoses.end(), keyFrame);
        const int chosen = static_cast<int>(it - keyPoses.begin());
        for (int index : document.similarity(clip).similarKeyPoses(keyPoses, chosen, threshold, true))
            out.push_back(keyPoses[index]);
        return out;
    }
    std::array<double, kPoseFeatureCount> sum{}, count{}, mean{}, ss{}, sd{};
    std::array<bool, kPoseFeatureCount> constant{};
    for (const PoseFeatureVector& f : features)
        for (int k = 0; k < kPoseFeatureCount; ++k)
            if (std::isfinite(f[k])) {
                sum[k] += f[k];
                count[k] += 1.0;
            }
    for (int k = 0; k < kPoseFeatureCount; ++k)
        mean[k] = count[k] > 0.0 ? sum[k] / count[k] : 0.0;
    for (const PoseFeatureVector& f : features)
        for (int k = 0; k < kPoseFeatureCount; ++k)
            if (std::isfinite(f[k]))
                ss[k] += (f[k] - mean[k]) * (f[k] - mean[k]);
    for (int k = 0; k < kPoseFeatureCount; ++k) {
        sd[k] = count[k] > 0.0 ? std::sqrt(ss[k] / count[k]) : 0.0;
        constant[k] = !(sd[k] > 1e-12 * (std::abs(mean[k]) + 1.0));
    }
    auto standardized = [&](int frame) {
        PoseFeatureVector v = features[frame];
        for (int k = 0; k < kPoseFeatureCount; ++k)
            v[k] = (constant[k] || !std::isfinite(v[k])) ? 0.0 : (v[k] - mean[k]) / sd[k];
        return v;
    };
    const PoseFeatureVector chosen = standardized(keyFrame);
    for (int frame : keyPoses) {
        if (frame == keyFrame) {
            out.push_back(frame);
            continue;
        }
        const double s = PoseSimilarity::correlation(chosen, standardized(frame));
        if (s > 0.0 && s >= threshold)
            out.push_back(frame);
    }
    return out;
}

// The reader keeps the clip and the error sink so each check is one line; its
// tr() context is the one the translations know the technique's messages by.
class Reader {
    Q_DECLARE_TR_FUNCTIONS(PosePropagation)
public:
    Reader(const Document& document, ClipId clipId, const QJsonObject& json, const DragContext& drag, QString* error)
        : m_document(document), m_clipId(clipId), m_json(json), m_drag(drag), m_error(error)
    {
    }

    std::optional<Parameters> read();

private:
    bool fail(const QString& message)
    {
        if (m_error)
            *m_error = message;  // whoever runs the operation names the technique
        return false;
    }
    bool readFrame(const QJsonValue& value, const QString& what, int* frame);
    bool readFrameArray(const QJsonValue& value, const QString& what, std::vector<int>* frames);
    bool readNumber(const QJsonValue& value, const QString& what, double* number);
    bool readKeyPoses(Parameters& p);
    bool readJoint(Parameters& p);
    bool readOffset(Parameters& p);
    bool readSelection(Parameters& p);
    bool readIntervals(Parameters& p);
    bool addBar(Parameters& p, int key, double before, double after);
    bool isKeyPose(const Parameters& p, int frame) const
    {
        return std::binary_search(p.keyPoses.begin(), p.keyPoses.end(), frame);
    }

    const Document& m_document;
    ClipId m_clipId;
    const QJsonObject& m_json;
    DragContext m_drag;
    QString* m_error;
    const Clip* m_clip = nullptr;
    int m_frameCount = 0;
    QJsonObject m_op;
};

bool Reader::readNumber(const QJsonValue& value, const QString& what, double* number)
{
    if (!value.isDouble())
        return fail(tr("%1 must be a number").arg(what));
    const double v = value.toDouble();
    if (!std::isfinite(v))
        return fail(tr("%1 must be a finite number").arg(what));
    *number = v;
    return true;
}

bool Reader::readFrame(const QJsonValue& value, const QString& what, int* frame)
{
    double v = 0.0;
    if (!readNumber(value, what, &v))
        return false;
    if (v != std::floor(v) || std::abs(v) > kLargestInt)
        return fail(tr("%1 must be a whole frame number, not %2").arg(what).arg(v));
    if (v < 0 || v >= m_frameCount)
        return fail(tr("%1 is frame %2, outside the clip (frames 0 to %3)").arg(what).arg(v).arg(m_frameCount - 1));
    *frame = static_cast<int>(v);
    return true;
}

bool Reader::readFrameArray(const QJsonValue& value, const QString& what, std::vector<int>* frames)
{
    if (!value.isArray())
        return fail(tr("%1 must be an array of frame numbers").arg(what));
    const QJsonArray array = value.toArray();
    frames->clear();
    frames->reserve(array.size());
    for (qsizetype i = 0; i < array.size(); ++i) {
        int frame = 0;
        if (!readFrame(array[i], tr("%1[%2]").arg(what).arg(i), &frame))
            return false;
        frames->push_back(frame);
    }
    std::sort(frames->begin(), frames->end());
    frames->erase(std::unique(frames->begin(), frames->end()), frames->end());
    return true;
}

bool Reader::readKeyPoses(Parameters& p)
{
    if (m_json.contains("keyPoses")) {
        if (!readFrameArray(m_json["keyPoses"], QStringLiteral("\"keyPoses\""), &p.keyPoses))
            return false;
        if (p.keyPoses.empty())
            return fail(tr("\"keyPoses\" is empty"));
    } else {
        p.keyPoses = m_clip->keyPoses.frames;
        if (p.keyPoses.empty())
            return fail(tr("clip \"%1\" has no key poses; extract them or give \"keyPoses\"").arg(m_clip->name));
    }
    if (!m_json.contains("keyFrame"))
        return fail(tr("\"keyFrame\" (the key pose being edited) is missing"));
    if (!readFrame(m_json["keyFrame"], QStringLiteral("\"keyFrame\""), &p.keyFrame))
        return false;
    if (!isKeyPose(p, p.keyFrame)) {
        // The nearest key poses are what the user most likely meant.
        std::vector<int> near = p.keyPoses;
        std::sort(near.begin(), near.end(),
                  [&](int a, int b) { return std::abs(a - p.keyFrame) < std::abs(b - p.keyFrame); });
        near.resize(std::min<size_t>(near.size(), 3));
        std::sort(near.begin(), near.end());
        return fail(
            tr("\"keyFrame\" %1 is not a key pose (nearest key poses: %2)").arg(p.keyFrame).arg(frameList(near)));
    }
    m_op["keyFrame"] = p.keyFrame;
    return true;
}

bool Reader::readJoint(Parameters& p)
{
    const QJsonValue value = m_json["joint"];
    if (value.isUndefined())
        return fail(tr("\"joint\" (the name of the joint to rotate) is missing"));
    if (!value.isString())
        return fail(tr("\"joint\" must be a joint name"));
    const QString name = value.toString();
    const Skeleton& skeleton = m_clip->motion.skeleton();
    p.joint = skeleton.findJoint(name.toStdString());
    if (p.joint < 0) {
        const QStringList close = closeJointNames(skeleton, name);
        if (!close.isEmpty())
            return fail(tr("unknown joint \"%1\" (did you mean %2?)").arg(name, close.join(QStringLiteral(", "))));
        // Nothing alike: the first joints show how this skeleton names them.
        QStringList some;
        for (int j = 0; j < skeleton.jointCount() && j < 8; ++j)
            some << QStringLiteral("\"%1\"").arg(QString::fromStdString(skeleton.joint(j).name));
        if (skeleton.jointCount() > 8)
            some << QStringLiteral("…");
        return fail(tr("unknown joint \"%1\" (this skeleton's joints: %2)").arg(name, some.join(QStringLiteral(", "))));
    }
    m_op["joint"] = name;
    return true;
}

bool Reader::readOffset(Parameters& p)
{
    const bool hasRotation = m_json.contains("rotation"), hasQuaternion = m_json.contains("quaternion");
    if (hasRotation == hasQuaternion)
        return fail(hasRotation ? tr("give either \"rotation\" or \"quaternion\", not both")
                                : tr("the offset is missing: give \"rotation\" [x, y, z] in degrees or "
                                     "\"quaternion\" [w, x, y, z]"));
    if (hasQuaternion && m_json.contains("order"))
        return fail(tr("\"order\" belongs to \"rotation\"; a \"quaternion\" has none"));
    const QString key = hasRotation ? QStringLiteral("rotation") : QStringLiteral("quaternion");
    const int size = hasRotation ? 3 : 4;
    const QJsonValue value = m_json[key];
    if (!value.isArray() || value.toArray().size() != size)
        return fail(hasRotation ? tr("\"rotation\" must be an array of 3 angles in degrees [x, y, z]")
                                : tr("\"quaternion\" must be an array of 4 numbers [w, x, y, z]"));
    const QJsonArray array = value.toArray();
    double c[4] = {};
    for (int i = 0; i < size; ++i)
        if (!readNumber(array[i], QStringLiteral("\"%1\"[%2]").arg(key).arg(i), &c[i]))
            return false;
    if (hasRotation) {
        const Joint& joint = m_clip->motion.skeleton().joint(p.joint);
        RotationOrder order = joint.rotationOrder;
        if (m_json.contains("order")) {
            const QJsonValue o = m_json["order"];
            const auto parsed = o.isString() ? rotationOrderFromName(o.toString().toUpper().toStdString())
                                             : std::optional<RotationOrder>();
            if (!parsed)
                return fail(tr("\"order\" must be one of XYZ, XZY, YXZ, YZX, ZXY, ZYX"));
            order = *parsed;
        }
        // Angles this large are typing errors, and they lose the precision a
        // replay needs (a degree is 1e-13 of 1e12 degrees).
        for (int i = 0; i < 3; ++i)
            if (std::abs(c[i]) > 1e6)
                return fail(tr("\"rotation\"[%1] = %2 degrees is not a sensible angle").arg(i).arg(c[i]));
        p.offset = quaternionFromEuler(Eigen::Vector3d(c[0], c[1], c[2]), order);
        m_op["rotation"] = QJsonArray{c[0], c[1], c[2]};
        m_op["order"] = QString::fromLatin1(rotationOrderName(order).data(), 3);
    } else {
        const Eigen::Quaterniond q(c[0], c[1], c[2], c[3]);
        const double norm = q.norm();
        if (!std::isfinite(norm) || norm < 1e-9)
            return fail(tr("\"quaternion\" must have a length other than 0"));
        p.offset = Eigen::Quaterniond(q.coeffs() / norm);
        // Recorded as given: a replay normalises the same numbers the same way.
        m_op["quaternion"] = QJsonArray{c[0], c[1], c[2], c[3]};
    }
    return true;
}

bool Reader::readSelection(Parameters& p)
{
    const QJsonValue select = m_json.contains("select") ? m_json["select"] : QJsonValue(QStringLiteral("auto"));
    if (select.isString() && select.toString() == QLatin1String("auto")) {
        const QJsonObject* first = m_drag.firstOperation;
        if (first && (*first)["select"].isArray() && (*first)["keyFrame"] == m_op["keyFrame"]) {
            // The drag's first step chose; later steps must not re-select as
            // the edit itself moves the features they compare.
            if (!readFrameArray((*first)["select"], QStringLiteral("\"select\""), &p.selected))
                return false;
        } else {
            p.selected = similarKeyFrames(m_document, m_clipId, p.keyPoses, p.keyFrame, p.threshold);
        }
    } else if (select.isArray()) {
        if (!readFrameArray(select, QStringLiteral("\"select\""), &p.selected))
            return false;
    } else {
        return fail(tr("\"select\" must be \"auto\" or an array of key frames"));
    }
    for (int f : p.selected)
        if (!isKeyPose(p, f))
            return fail(tr("\"select\" names frame %1, which is not a key pose").arg(f));
    // The chosen key is always edited, whatever the threshold left out.
    if (!std::binary_search(p.selected.begin(), p.selected.end(), p.keyFrame))
        p.selected.insert(std::lower_bound(p.selected.begin(), p.selected.end(), p.keyFrame), p.keyFrame);
    QJsonArray array;
    for (int f : p.selected)
        array.append(f);
    m_op["select"] = array;
    // With the selection and the bars written out, the selected key poses are
    // all a replay needs of the key pose set; the whole set (2,453 frames on
    // the bench clip) would make every recorded step cost what the clip is long.
    m_op["keyPoses"] = array;
    return true;
}

bool Reader::addBar(Parameters& p, int key, double before, double after)
{
    if (!(before >= 0.0) || !(after >= 0.0) || !std::isfinite(before) || !std::isfinite(after))
        return fail(tr("the interval bar of key pose %1 does not contain it (before %2, after %3; both must be "
                       "0 or more)")
                        .arg(key)
                        .arg(before)
                        .arg(after));
    // Bars are kept as distances and the ends recomputed from them, so the
    // recorded operation gives back these very ends when replayed.
    const double start = std::max(0.0, key - before), end = std::min(m_frameCount - 1.0, key + after);
    p.bars.push_back({start, static_cast<double>(key), end});
    return true;
}

bool Reader::readIntervals(Parameters& p)
{
    const QJsonValue interval = m_json["interval"];
    QJsonArray recorded;
    auto record = [&](int key, double before, double after) {
        recorded.append(QJsonObject{{"frame", key}, {"before", before}, {"after", after}});
    };
    if (interval.isUndefined() || (interval.isString() && interval.toString() == QLatin1String("auto"))) {
        // The document's bars (the user's moved ends) unless "auto" asks for
        // the default ends, which follow the edited joint's movement.
        const bool ownKeys = !m_json.contains("keyPoses");
        KeyPoseSet local;
        if (!ownKeys || !interval.isUndefined()) {
            local.frames = p.keyPoses;
            if (interval.isUndefined())
                local.bars = m_clip->keyPoses.bars;
        }
        const KeyPoseSet& set = ownKeys && interval.isUndefined() ? m_clip->keyPoses : local;
        // Automatic ends follow the joint's movement, which a drag itself
        // changes: its steps measure on the motion as the drag found it.
        JointRotations asWas;
        if (m_drag.originRotation)
            asWas = [this, joint = p.joint](int frame) { return m_drag.originRotation(frame, joint); };
        const std::vector<DisplacementKey> bars =
            set.editBars(p.selected, m_clip->motion, p.joint, asWas ? &asWas : nullptr);
        for (size_t i = 0; i < bars.size(); ++i)
            if (!(bars[i].start <= bars[i].key && bars[i].key <= bars[i].end))
                return fail(tr("the interval bar of key pose %1 (%2 to %3) does not contain it")
                                .arg(p.selected[i])
                                .arg(bars[i].start)
                                .arg(bars[i].end));
        for (size_t i = 0; i < bars.size(); ++i) {
            const int key = p.selected[i];
            if (!addBar(p, key, key - bars[i].start, bars[i].end - key))
                return false;
            record(key, key - bars[i].start, bars[i].end - key);
        }
    } else if (interval.isObject()) {
        const QJsonObject o = interval.toObject();
        for (const QString& k : o.keys())
            if (k != QLatin1String("before") && k != QLatin1String("after"))
                return fail(tr("\"interval\" has an unknown entry \"%1\" (it takes \"before\" and \"after\")").arg(k));
        double before = 0.0, after = 0.0;
        if (!o.contains("before") || !o.contains("after"))
            return fail(tr("\"interval\" needs both \"before\" and \"after\" (frames on each side of a key pose)"));
        if (!readNumber(o["before"], QStringLiteral("\"interval\".before"), &before) ||
            !readNumber(o["after"], QStringLiteral("\"interval\".after"), &after))
            return false;
        for (int key : p.selected) {
            if (!addBar(p, key, before, after))
                return false;
            record(key, before, after);
        }
    } else if (interval.isArray()) {
        const QJsonArray array = interval.toArray();
        std::map<int, std::pair<double, double>> byKey;
        for (qsizetype i = 0; i < array.size(); ++i) {
            const QString what = QStringLiteral("\"interval\"[%1]").arg(i);
            if (!array[i].isObject())
                return fail(tr("%1 must be an object {\"frame\", \"before\", \"after\"}").arg(what));
            const QJsonObject o = array[i].toObject();
            int frame = 0;
            double before = 0.0, after = 0.0;
            if (!o.contains("frame") || !o.contains("before") || !o.contains("after"))
                return fail(tr("%1 needs \"frame\", \"before\" and \"after\"").arg(what));
            if (!readFrame(o["frame"], what + QStringLiteral(".frame"), &frame) ||
                !readNumber(o["before"], what + QStringLiteral(".before"), &before) ||
                !readNumber(o["after"], what + QStringLiteral(".after"), &after))
                return false;
            if (!std::binary_search(p.selected.begin(), p.selected.end(), frame))
                return fail(tr("%1 is for frame %2, which is not a selected key pose").arg(what).arg(frame));
            if (!byKey.emplace(frame, std::make_pair(before, after)).second)
                return fail(tr("\"interval\" gives key pose %1 twice").arg(frame));
        }
        for (int key : p.selected) {
            const auto it = byKey.find(key);
            if (it == byKey.end())
                return fail(tr("\"interval\" has no bar for the selected key pose %1").arg(key));
            if (!addBar(p, key, it->second.first, it->second.second))
                return false;
            record(key, it->second.first, it->second.second);
        }
    } else {
        return fail(tr("\"interval\" must be \"auto\", {\"before\": B, \"after\": A} or an array of "
                       "{\"frame\", \"before\", \"after\"}"));
    }
    m_op["interval"] = recorded;
    return true;
}

std::optional<Parameters> Reader::read()
{
    m_clip = m_document.clip(m_clipId);
    if (!m_clip) {
        fail(tr("there is no clip %1 in the document").arg(m_clipId));
        return std::nullopt;
    }
    m_frameCount = m_clip->motion.frameCount();
    for (const QString& key : m_json.keys())
        if (!knownKeys().contains(key)) {
            fail(tr("unknown parameter \"%1\" (known: %2)").arg(key, knownKeys().join(QStringLiteral(", "))));
            return std::nullopt;
        }
    if (m_json.contains("technique") && m_json["technique"] != QJsonValue(QStringLiteral("pose-propagation"))) {
        fail(tr("\"technique\" is \"%1\", not \"pose-propagation\"").arg(m_json["technique"].toVariant().toString()));
        return std::nullopt;
    }
    if (m_frameCount <= 0) {
        fail(tr("clip \"%1\" has no frames").arg(m_clip->name));
        return std::nullopt;
    }
    Parameters p;
    m_op["technique"] = QStringLiteral("pose-propagation");
    if (!readKeyPoses(p))
        return std::nullopt;
    if (m_json.contains("threshold")) {
        if (!readNumber(m_json["threshold"], QStringLiteral("\"threshold\""), &p.threshold))
            return std::nullopt;
        if (p.threshold < -1.0 || p.threshold > 1.0) {
            fail(tr("\"threshold\" %1 is not a correlation (it must lie in -1 to 1)").arg(p.threshold));
            return std::nullopt;
        }
    }
    m_op["threshold"] = p.threshold;
    if (!readJoint(p) || !readOffset(p) || !readSelection(p) || !readIntervals(p))
        return std::nullopt;
    QString dragError;
    const auto dragId = parseDragId(m_json, &dragError);
    if (!dragId) {
        if (m_error)
            *m_error = dragError;
        return std::nullopt;
    }
    p.dragId = *dragId;
    p.operation = m_op;
    return p;
}

class DragIdReader {
    Q_DECLARE_TR_FUNCTIONS(PosePropagation)
public:
    static std::optional<quint64> read(const QJsonObject& json, QString* error)
    {
        if (!json.contains("dragId"))
            return quint64(0);
        const QJsonValue v = json["dragId"];
        const double d = v.isDouble() ? v.toDouble() : -1.0;
        if (!(d >= 0.0) || d > kLargestExactInteger || d != std::floor(d)) {
            if (error)
                *error = tr("\"dragId\" must be a whole number from 0 to 2^53");
            return std::nullopt;
        }
        return static_cast<quint64>(d);
    }
};

}  // namespace

std::optional<quint64> parseDragId(const QJsonObject& json, QString* error)
{
    return DragIdReader::read(json, error);
}

std::optional<Parameters> parse(const Document& document, ClipId clipId, const QJsonObject& json,
                                const DragContext& drag, QString* error)
{
    return Reader(document, clipId, json, drag, error).read();
}

QStringList closeJointNames(const Skeleton& skeleton, const QString& name, int count)
{
    const QString wanted = name.toLower();
    std::vector<std::pair<int, QString>> scored;
    for (const Joint& joint : skeleton.joints()) {
        const QString candidate = QString::fromStdString(joint.name);
        const QString lower = candidate.toLower();
        // Containment ranks first ("arm" -> "RightArm"), then edit distance.
        const bool contains = !wanted.isEmpty() && (lower.contains(wanted) || wanted.contains(lower));
        const int distance = editDistance(wanted, lower);
        if (contains || distance <= std::max<int>(2, wanted.size() / 3))
            scored.emplace_back(contains ? distance - 1000 : distance, candidate);
    }
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    QStringList out;
    for (const auto& [score, candidate] : scored) {
        if (out.size() >= count)
            break;
        out << QStringLiteral("\"%1\"").arg(candidate);
    }
    return out;
}

}  // namespace kinema::propagation
