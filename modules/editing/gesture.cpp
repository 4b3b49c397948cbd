#include "gesture.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <array>
#include <cmath>

namespace kinema {

namespace {

constexpr std::array<const char*, kGestureKindCount> kNames = {"pose-edit", "interval-select", "bar-drag",
                                                               "copy",      "paste",           "cursor-drag"};

class GestureReader {
    Q_DECLARE_TR_FUNCTIONS(kinema::Gesture)
public:
    static std::optional<Gesture> read(const Document& document, ClipId clip, const QJsonObject& json, QString* error)
    {
        auto fail = [error](const QString& message) {
            if (error)
                *error = message;
            return std::nullopt;
        };
        const auto kind = gestureKindFromName(json["gesture"].toString());
        if (!kind) {
            QStringList names;
            for (const char* name : kNames)
                names << QString::fromLatin1(name);
            return fail(tr("\"gesture\" must be one of %1").arg(names.join(QStringLiteral(", "))));
        }
        // The fields are read by the same rules as a technique's parameters.
        QStringList known = {"gesture", "keyFrame", "joint",  "quaternion", "frames",
                             "before",  "after",    "cursor", "source",     "dragId"};
        QJsonObject fields = json;
        fields.remove(QStringLiteral("gesture"));
        ParameterReader p(document, clip, fields, QStringLiteral("gesture"), known);
        Gesture g;
        g.kind = *kind;
        g.clip = clip;
        if (p.has("keyFrame"))
            g.keyFrame = p.frame("keyFrame");
        if (p.has("joint"))
            g.joint = p.joint();
        if (p.has("quaternion"))
            g.offset = p.rotation(g.joint, QStringLiteral("rotation"), QStringLiteral("quaternion"));
        if (p.has("frames"))
            g.frames = p.interval("frames");
        g.before = p.number("before", -1.0);
        g.after = p.number("after", -1.0);
        if (p.has("cursor")) {
            const QJsonArray c = p.json()["cursor"].toArray();
            if (c.size() != 3)
                p.fail(tr("\"cursor\" must be [x, y, z]"));
            for (int i = 0; i < c.size() && i < 3; ++i) {
                double v = 0.0;
                p.readNumber(c[i], QStringLiteral("\"cursor\"[%1]").arg(i), &v);
                g.cursor[i] = v;
            }
        }
        if (p.has("source"))
            g.source = p.clipReference("source");
        g.dragId = p.dragId();
        if (!p.ok())
            return fail(p.error());
        return g;
    }
};

}  // namespace

QString gestureKindName(GestureKind kind)
{
    return QString::fromLatin1(kNames[static_cast<size_t>(kind)]);
}

std::optional<GestureKind> gestureKindFromName(const QString& name)
{
    for (size_t i = 0; i < kNames.size(); ++i)
        if (name == QLatin1String(kNames[i]))
            return static_cast<GestureKind>(i);
    return std::nullopt;
}

QJsonObject Gesture::toJson(const Document& document) const
{
    QJsonObject json{{"gesture", gestureKindName(kind)}};
    const Clip* c = document.clip(clip);
    if (keyFrame >= 0)
        json["keyFrame"] = keyFrame;
    if (c && joint >= 0 && joint < c->motion.jointCount())
        json["joint"] = QString::fromStdString(c->motion.skeleton().joint(joint).name);
    switch (kind) {
    case GestureKind::PoseEdit:
        json["quaternion"] = QJsonArray{offset.w(), offset.x(), offset.y(), offset.z()};
        break;
    case GestureKind::IntervalSelect:
    case GestureKind::Copy:
        json["frames"] = QJsonArray{frames.first, frames.last};
        break;
    case GestureKind::Paste:
        json["frames"] = QJsonArray{frames.first, frames.last};
        if (source != kNoClip)
            json["source"] = source;
        break;
    case GestureKind::BarDrag:
        json["before"] = before;
        json["after"] = after;
        break;
    case GestureKind::CursorDrag:
        json["cursor"] = QJsonArray{cursor.x(), cursor.y(), cursor.z()};
        break;
    }
    if (dragId != 0)
        json["dragId"] = static_cast<double>(dragId);
    return json;
}

std::optional<Gesture> Gesture::fromJson(const Document& document, ClipId clip, const QJsonObject& json, QString* error)
{
    return GestureReader::read(document, clip, json, error);
}

}  // namespace kinema
