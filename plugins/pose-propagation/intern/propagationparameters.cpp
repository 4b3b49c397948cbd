#include "propagationparameters.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace kinema::intern {

namespace {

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

// The parameters of pose propagation's own shape (the key pose set and the
// chosen key, the selection, the bars); the common ones come from the kit's
// ParameterReader. Its tr() context is the one the translations know the
// technique's messages by.
class Reader {
    Q_DECLARE_TR_FUNCTIONS(PosePropagation)
public:
    Reader(ParameterReader& reader, const DragContext& drag)
        : m_reader(reader), m_document(reader.document()), m_clipId(reader.clipId()), m_json(reader.json()),
          m_drag(drag), m_clip(&reader.clip()), m_frameCount(reader.frameCount())
    {
    }

    std::optional<Parameters> read(quint64 dragId);

private:
    bool fail(const QString& message) { return m_reader.fail(message); }
    bool readNumber(const QJsonValue& value, const QString& what, double* number)
    {
        return m_reader.readNumber(value, what, number);
    }
    bool readFrame(const QJsonValue& value, const QString& what, int* frame)
    {
        return m_reader.readFrame(value, what, frame);
    }
    bool readFrameArray(const QJsonValue& value, const QString& what, std::vector<int>* frames)
    {
        return m_reader.readFrameArray(value, what, frames);
    }
    bool readKeyPoses(Parameters& p);
    bool readSelection(Parameters& p);
    bool readIntervals(Parameters& p);
    bool addBar(Parameters& p, int key, double before, double after);
    bool isKeyPose(const Parameters& p, int frame) const
    {
        return std::binary_search(p.keyPoses.begin(), p.keyPoses.end(), frame);
    }

    ParameterReader& m_reader;
    const Document& m_document;
    ClipId m_clipId;
    const QJsonObject& m_json;
    DragContext m_drag;
    const Clip* m_clip;
    int m_frameCount;
    QJsonObject m_op;  // what this reader records; merged into the reader's at the end
};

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

std::optional<Parameters> Reader::read(quint64 dragId)
{
    Parameters p;
    if (!readKeyPoses(p))
        return std::nullopt;
    p.threshold = m_reader.threshold();
    p.joint = m_reader.joint(QStringLiteral("joint"), tr("the name of the joint to rotate"));
    p.offset = m_reader.rotation(p.joint);
    if (!m_reader.ok() || !readSelection(p) || !readIntervals(p))
        return std::nullopt;
    for (auto it = m_op.begin(); it != m_op.end(); ++it)
        m_reader.record(it.key(), it.value());
    p.dragId = dragId;
    p.operation = m_reader.operation();
    return p;
}

}  // namespace

const QStringList& parameterNames()
{
    static const QStringList names = {"keyFrame", "keyPoses", "threshold",  "select",   "joint",
                                      "rotation", "order",    "quaternion", "interval", "dragId"};
    return names;
}

std::optional<Parameters> parse(ParameterReader& reader, quint64 dragId, const DragContext& drag)
{
    if (!reader.ok())
        return std::nullopt;
    return Reader(reader, drag).read(dragId);
}

}  // namespace kinema::intern
