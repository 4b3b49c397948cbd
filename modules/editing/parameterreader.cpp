#include "parameterreader.h"

#include <motion/rotation.h>

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

// Frame counts and joint indices beyond this are not ints a clip can have.
constexpr double kLargestInt = 2147483647.0;
// dragId travels as a JSON number (a double): integers up to 2^53 are exact.
constexpr double kLargestExactInteger = 9007199254740992.0;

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

QStringList quoted(const QStringList& names, int limit)
{
    QStringList out;
    for (int i = 0; i < names.size() && i < limit; ++i)
        out << QStringLiteral("\"%1\"").arg(names[i]);
    if (names.size() > limit)
        out << QStringLiteral("…");
    return out;
}

QString bodyPartString(BodyPart part)
{
    const std::string_view name = bodyPartName(part);
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

}  // namespace

ParameterReader::ParameterReader(const Document& document, ClipId clip, const QJsonObject& json,
                                 const QString& technique, const QStringList& known)
    : m_document(document), m_clipId(clip), m_json(json), m_clip(document.clip(clip))
{
    m_operation[QStringLiteral("technique")] = technique;
    if (!m_clip) {
        fail(tr("there is no clip %1 in the document").arg(clip));
        return;
    }
    m_frameCount = m_clip->motion.frameCount();
    checkKeys(technique, known);
    if (ok() && m_frameCount <= 0)
        fail(tr("clip \"%1\" has no frames").arg(m_clip->name));
}

ParameterReader::ParameterReader(const Document& document, const QJsonObject& json, const QString& technique,
                                 const QStringList& known)
    : m_document(document), m_clipId(kNoClip), m_json(json)
{
    m_operation[QStringLiteral("technique")] = technique;
    checkKeys(technique, known);
}

void ParameterReader::checkKeys(const QString& technique, const QStringList& known)
{
    QStringList allowed = known;
    if (!allowed.contains(QStringLiteral("technique")))
        allowed.prepend(QStringLiteral("technique"));
    for (const QString& key : m_json.keys()) {
        if (allowed.contains(key))
            continue;
        const QStringList close = closeNames(allowed, key, 1);
        if (!close.isEmpty())
            fail(tr("unknown parameter \"%1\" (did you mean %2? known: %3)")
                     .arg(key, close.front(), allowed.join(QStringLiteral(", "))));
        else
            fail(tr("unknown parameter \"%1\" (known: %2)").arg(key, allowed.join(QStringLiteral(", "))));
        return;
    }
    if (m_json.contains(QStringLiteral("technique")) && m_json[QStringLiteral("technique")] != QJsonValue(technique))
        fail(tr("\"technique\" is \"%1\", not \"%2\"")
                 .arg(m_json[QStringLiteral("technique")].toVariant().toString(), technique));
}

bool ParameterReader::fail(const QString& message)
{
    if (m_error.isEmpty())
        m_error = message;
    return false;
}

bool ParameterReader::missing(const QString& key, const QString& what)
{
    return fail(what.isEmpty() ? tr("\"%1\" is missing").arg(key) : tr("\"%1\" (%2) is missing").arg(key, what));
}

bool ParameterReader::readNumber(const QJsonValue& value, const QString& label, double* number)
{
    if (!ok())
        return false;
    if (!value.isDouble())
        return fail(tr("%1 must be a number").arg(label));
    const double v = value.toDouble();
    if (!std::isfinite(v))
        return fail(tr("%1 must be a finite number").arg(label));
    *number = v;
    return true;
}

bool ParameterReader::readFrame(const QJsonValue& value, const QString& label, int* frame)
{
    double v = 0.0;
    if (!readNumber(value, label, &v))
        return false;
    if (v != std::floor(v) || std::abs(v) > kLargestInt)
        return fail(tr("%1 must be a whole frame number, not %2").arg(label).arg(v));
    if (v < 0 || v >= m_frameCount)
        return fail(tr("%1 is frame %2, outside the clip (frames 0 to %3)").arg(label).arg(v).arg(m_frameCount - 1));
    *frame = static_cast<int>(v);
    return true;
}

bool ParameterReader::readFrameArray(const QJsonValue& value, const QString& label, std::vector<int>* frames)
{
    if (!ok())
        return false;
    if (!value.isArray())
        return fail(tr("%1 must be an array of frame numbers").arg(label));
    const QJsonArray array = value.toArray();
    std::vector<int> read;
    read.reserve(array.size());
    for (qsizetype i = 0; i < array.size(); ++i) {
        int frame = 0;
        if (!readFrame(array[i], tr("%1[%2]").arg(label).arg(i), &frame))
            return false;
        read.push_back(frame);
    }
    std::sort(read.begin(), read.end());
    read.erase(std::unique(read.begin(), read.end()), read.end());
    *frames = std::move(read);
    return true;
}

double ParameterReader::number(const QString& key, std::optional<double> fallback, double min, double max,
                               const QString& what)
{
    double v = fallback.value_or(0.0);
    if (!ok())
        return v;
    if (!has(key)) {
        if (!fallback)
            missing(key, what);
    } else if (readNumber(m_json.value(key), label(key), &v) && (v < min || v > max)) {
        fail(tr("\"%1\" %2 is outside %3 to %4").arg(key).arg(v).arg(min).arg(max));
        return fallback.value_or(0.0);
    }
    if (ok())
        record(key, v);
    return v;
}

double ParameterReader::threshold(const QString& key, double fallback)
{
    double v = fallback;
    if (!ok())
        return v;
    if (has(key) && readNumber(m_json.value(key), label(key), &v) && (v < -1.0 || v > 1.0)) {
        fail(tr("\"%1\" %2 is not a correlation (it must lie in -1 to 1)").arg(key).arg(v));
        return fallback;
    }
    if (ok())
        record(key, v);
    return v;
}

int ParameterReader::frame(const QString& key, std::optional<int> fallback, const QString& what)
{
    int v = fallback.value_or(0);
    if (!ok())
        return v;
    if (!has(key)) {
        if (!fallback)
            missing(key, what);
    } else {
        readFrame(m_json.value(key), label(key), &v);
    }
    if (ok())
        record(key, v);
    return v;
}

std::vector<int> ParameterReader::frames(const QString& key, std::optional<std::vector<int>> fallback)
{
    std::vector<int> v = fallback.value_or(std::vector<int>());
    if (!ok())
        return v;
    if (!has(key)) {
        if (!fallback)
            missing(key, {});
    } else {
        readFrameArray(m_json.value(key), label(key), &v);
    }
    if (ok()) {
        QJsonArray array;
        for (int f : v)
            array.append(f);
        record(key, array);
    }
    return v;
}

FrameInterval ParameterReader::interval(const QString& key, std::optional<FrameInterval> fallback)
{
    FrameInterval v = fallback.value_or(FrameInterval());
    if (!ok())
        return v;
    if (!has(key)) {
        if (!fallback)
            missing(key, tr("the first and last frame, [first, last]"));
    } else {
        const QJsonValue value = m_json.value(key);
        QJsonValue first, last;
        if (value.isArray() && value.toArray().size() == 2) {
            first = value.toArray()[0];
            last = value.toArray()[1];
        } else if (value.isObject() && value.toObject().size() == 2 && value.toObject().contains("first") &&
                   value.toObject().contains("last")) {
            first = value.toObject()["first"];
            last = value.toObject()["last"];
        } else {
            fail(tr("\"%1\" must be [first, last] or {\"first\": F, \"last\": L}").arg(key));
            return v;
        }
        FrameInterval read;
        if (readFrame(first, tr("\"%1\" first").arg(key), &read.first) &&
            readFrame(last, tr("\"%1\" last").arg(key), &read.last)) {
            if (read.last < read.first)
                fail(tr("\"%1\" ends at frame %2, before it begins (%3)").arg(key).arg(read.last).arg(read.first));
            else
                v = read;
        }
    }
    if (ok())
        record(key, QJsonArray{v.first, v.last});
    return v;
}

int ParameterReader::joint(const QString& key, const QString& what)
{
    if (!ok())
        return -1;
    const QJsonValue value = m_json.value(key);
    if (value.isUndefined()) {
        missing(key, what.isEmpty() ? tr("a joint name") : what);
        return -1;
    }
    if (!value.isString()) {
        fail(tr("\"%1\" must be a joint name").arg(key));
        return -1;
    }
    const QString name = value.toString();
    if (!m_clip) {
        fail(tr("\"%1\": this operation acts on no clip, so it has no joints").arg(key));
        return -1;
    }
    const Skeleton& skeleton = this->skeleton();
    const int joint = skeleton.findJoint(name.toStdString());
    if (joint < 0) {
        const QStringList names = jointNames(skeleton);
        const QStringList close = closeNames(names, name);
        if (!close.isEmpty())
            fail(tr("unknown joint \"%1\" (did you mean %2?)").arg(name, close.join(QStringLiteral(", "))));
        else
            // Nothing alike: the first joints show how this skeleton names them.
            fail(tr("unknown joint \"%1\" (this skeleton's joints: %2)")
                     .arg(name, quoted(names, 8).join(QStringLiteral(", "))));
        return -1;
    }
    record(key, name);
    return joint;
}

BodyPart ParameterReader::bodyPart(const QString& key, std::optional<BodyPart> fallback)
{
    BodyPart v = fallback.value_or(BodyPart::Torso);
    if (!ok())
        return v;
    if (!has(key)) {
        if (!fallback)
            missing(key, tr("a body part"));
    } else if (!m_json.value(key).isString()) {
        fail(tr("\"%1\" must be the name of a body part").arg(key));
    } else {
        const QString name = m_json.value(key).toString();
        const auto part = bodyPartFromName(name.toLower().toStdString());
        if (part) {
            v = *part;
        } else {
            QStringList names;
            for (int p = 0; p < kBodyPartCount; ++p)
                names << bodyPartString(static_cast<BodyPart>(p));
            const QStringList close = closeNames(names, name, 2);
            fail(
                close.isEmpty()
                    ? tr("unknown body part \"%1\" (the parts: %2)").arg(name, quoted(names, kBodyPartCount).join(", "))
                    : tr("unknown body part \"%1\" (did you mean %2?)").arg(name, close.join(QStringLiteral(", "))));
        }
    }
    if (ok())
        record(key, bodyPartString(v));
    return v;
}

Eigen::Quaterniond ParameterReader::rotation(int joint, const QString& key, const QString& quaternionKey,
                                             const QString& orderKey)
{
    const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
    if (!ok())
        return identity;
    const bool hasRotation = has(key), hasQuaternion = has(quaternionKey);
    if (hasRotation == hasQuaternion) {
        fail(hasRotation ? tr("give either \"%1\" or \"%2\", not both").arg(key, quaternionKey)
                         : tr("the offset is missing: give \"%1\" [x, y, z] in degrees or \"%2\" [w, x, y, z]")
                               .arg(key, quaternionKey));
        return identity;
    }
    if (hasQuaternion && has(orderKey)) {
        fail(tr("\"%1\" belongs to \"%2\"; a \"%3\" has none").arg(orderKey, key, quaternionKey));
        return identity;
    }
    const QString used = hasRotation ? key : quaternionKey;
    const int size = hasRotation ? 3 : 4;
    const QJsonValue value = m_json.value(used);
    if (!value.isArray() || value.toArray().size() != size) {
        fail(hasRotation ? tr("\"%1\" must be an array of 3 angles in degrees [x, y, z]").arg(key)
                         : tr("\"%1\" must be an array of 4 numbers [w, x, y, z]").arg(quaternionKey));
        return identity;
    }
    const QJsonArray array = value.toArray();
    double c[4] = {};
    for (int i = 0; i < size; ++i)
        if (!readNumber(array[i], QStringLiteral("\"%1\"[%2]").arg(used).arg(i), &c[i]))
            return identity;
    if (hasRotation) {
        RotationOrder order =
            joint >= 0 && joint < skeleton().jointCount() ? skeleton().joint(joint).rotationOrder : RotationOrder::XYZ;
        if (has(orderKey)) {
            const QJsonValue o = m_json.value(orderKey);
            const auto parsed = o.isString() ? rotationOrderFromName(o.toString().toUpper().toStdString())
                                             : std::optional<RotationOrder>();
            if (!parsed) {
                fail(tr("\"%1\" must be one of XYZ, XZY, YXZ, YZX, ZXY, ZYX").arg(orderKey));
                return identity;
            }
            order = *parsed;
        }
        // Angles this large are typing errors, and they lose the precision a
        // replay needs (a degree is 1e-13 of 1e12 degrees).
        for (int i = 0; i < 3; ++i)
            if (std::abs(c[i]) > 1e6) {
                fail(tr("\"%1\"[%2] = %3 degrees is not a sensible angle").arg(key).arg(i).arg(c[i]));
                return identity;
            }
        record(key, QJsonArray{c[0], c[1], c[2]});
        record(orderKey, QString::fromLatin1(rotationOrderName(order).data(), 3));
        return quaternionFromEuler(Eigen::Vector3d(c[0], c[1], c[2]), order);
    }
    // A quaternion is read normalised, so its numbers need not be a unit
    // one's; but numbers this large are typing errors, and their length
    // overflows (which the check below would call a length of 0).
    for (int i = 0; i < 4; ++i)
        if (std::abs(c[i]) > 1e6) {
            fail(tr("\"%1\" %2 is outside %3 to %4")
                     .arg(QStringLiteral("%1[%2]").arg(quaternionKey).arg(i))
                     .arg(c[i])
                     .arg(-1e6)
                     .arg(1e6));
            return identity;
        }
    const Eigen::Quaterniond q(c[0], c[1], c[2], c[3]);
    const double norm = q.norm();
    if (!std::isfinite(norm) || norm < 1e-9) {
        fail(tr("\"%1\" must have a length other than 0").arg(quaternionKey));
        return identity;
    }
    // Recorded as given: a replay normalises the same numbers the same way.
    record(quaternionKey, QJsonArray{c[0], c[1], c[2], c[3]});
    return Eigen::Quaterniond(q.coeffs() / norm);
}

ClipId ParameterReader::clipReference(const QString& key)
{
    if (!ok())
        return kNoClip;
    const QJsonValue value = m_json.value(key);
    QStringList names;
    for (ClipId id : m_document.clipIds())
        names << m_document.clip(id)->name;
    if (value.isUndefined()) {
        missing(key, tr("a clip's id, file or name"));
        return kNoClip;
    }
    if (value.isDouble()) {
        const double d = value.toDouble();
        if (d == std::floor(d) && std::abs(d) <= kLargestInt && m_document.clip(static_cast<ClipId>(d))) {
            record(key, d);
            return static_cast<ClipId>(d);
        }
        fail(tr("\"%1\" is %2, which is not a clip of the document (its clips: %3)")
                 .arg(key)
                 .arg(d)
                 .arg(quoted(names, 8).join(QStringLiteral(", "))));
        return kNoClip;
    }
    if (!value.isString()) {
        fail(tr("\"%1\" must be a clip's id, file or name").arg(key));
        return kNoClip;
    }
    const QString wanted = value.toString();
    for (ClipId id : m_document.clipIds()) {
        const Clip* c = m_document.clip(id);
        if ((!c->sourcePath.isEmpty() && c->sourcePath == wanted) || c->name == wanted) {
            record(key, wanted);
            return id;
        }
    }
    const QStringList close = closeNames(names, wanted, 3);
    fail(
        close.isEmpty()
            ? tr("no clip of the document is \"%1\" (its clips: %2)")
                  .arg(wanted, quoted(names, 8).join(QStringLiteral(", ")))
            : tr("no clip of the document is \"%1\" (did you mean %2?)").arg(wanted, close.join(QStringLiteral(", "))));
    return kNoClip;
}

quint64 ParameterReader::dragId(const QString& key)
{
    if (!ok() || !has(key))
        return 0;
    const QJsonValue v = m_json.value(key);
    const double d = v.isDouble() ? v.toDouble() : -1.0;
    if (!(d >= 0.0) || d > kLargestExactInteger || d != std::floor(d)) {
        fail(tr("\"%1\" must be a whole number from 0 to 2^53").arg(key));
        return 0;
    }
    return static_cast<quint64>(d);
}

QStringList ParameterReader::jointNames(const Skeleton& skeleton)
{
    QStringList names;
    names.reserve(skeleton.jointCount());
    for (const Joint& joint : skeleton.joints())
        names << QString::fromStdString(joint.name);
    return names;
}

QStringList ParameterReader::closeNames(const QStringList& candidates, const QString& name, int count)
{
    const QString wanted = name.toLower();
    std::vector<std::pair<int, QString>> scored;
    for (const QString& candidate : candidates) {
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

}  // namespace kinema
