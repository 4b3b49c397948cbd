#pragma once

// Typed access to the fields of a CBOR map for the project reader: each
// accessor refuses a missing or wrongly typed field by throwing a Refusal
// that names where in the file it is, which decode() turns into its message.

#include <QByteArray>
#include <QCborArray>
#include <QCborMap>
#include <QCborValue>
#include <QCoreApplication>
#include <QString>

#include <cmath>
#include <limits>

namespace kinema::intern {

struct Refusal {
    QString where;
    QString what;
};

// The reader's messages and ProjectFile's own share one context, so lupdate
// files them where the translator looks them up.
class ProjectFileText {
    Q_DECLARE_TR_FUNCTIONS(kinema::ProjectFile)
};

[[noreturn]] inline void refuse(const QString& where, const QString& what)
{
    throw Refusal{where, what};
}

inline QString joinWhere(const QString& where, const char* key)
{
    return where.isEmpty() ? QString::fromLatin1(key) : where + QLatin1Char('.') + QLatin1String(key);
}

inline QCborValue field(const QCborMap& map, const char* key, const QString& where)
{
    const QCborValue v = map.value(QLatin1String(key));
    if (v.isUndefined())
        refuse(joinWhere(where, key), ProjectFileText::tr("missing"));
    return v;
}

inline QCborMap asMap(const QCborValue& v, const QString& where)
{
    if (!v.isMap())
        refuse(where, ProjectFileText::tr("expected a map"));
    return v.toMap();
}

inline QCborArray asArray(const QCborValue& v, const QString& where)
{
    if (!v.isArray())
        refuse(where, ProjectFileText::tr("expected an array"));
    return v.toArray();
}

inline QByteArray asBytes(const QCborValue& v, const QString& where)
{
    if (!v.isByteArray())
        refuse(where, ProjectFileText::tr("expected a byte string"));
    return v.toByteArray();
}

inline QString asText(const QCborValue& v, const QString& where)
{
    if (!v.isString())
        refuse(where, ProjectFileText::tr("expected a text string"));
    return v.toString();
}

inline bool asBool(const QCborValue& v, const QString& where)
{
    if (!v.isBool())
        refuse(where, ProjectFileText::tr("expected true or false"));
    return v.toBool();
}

inline double asNumber(const QCborValue& v, const QString& where)
{
    double d = 0.0;
    if (v.isDouble())
        d = v.toDouble();
    else if (v.isInteger())
        d = static_cast<double>(v.toInteger());
    else
        refuse(where, ProjectFileText::tr("expected a number"));
    if (!std::isfinite(d))
        refuse(where, ProjectFileText::tr("not a finite number"));
    return d;
}

inline qint64 asInteger(const QCborValue& v, const QString& where, qint64 min, qint64 max)
{
    if (!v.isInteger())
        refuse(where, ProjectFileText::tr("expected an integer"));
    const qint64 i = v.toInteger();
    if (i < min || i > max)
        refuse(where, ProjectFileText::tr("%1 is out of range [%2, %3]").arg(i).arg(min).arg(max));
    return i;
}

inline int asInt(const QCborValue& v, const QString& where, int min = std::numeric_limits<int>::min(),
                 int max = std::numeric_limits<int>::max())
{
    return static_cast<int>(asInteger(v, where, min, max));
}

}  // namespace kinema::intern
