#include "editscript.h"

#include <formats/regularfile.h>

#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace kinema {

namespace {

EditScriptError makeError(EditScriptError::Kind kind, const QString& source, const QString& reason)
{
    EditScriptError e;
    e.kind = kind;
    e.source = source;
    e.reason = reason;
    return e;
}

void setError(EditScriptError* out, EditScriptError e)
{
    if (out)
        *out = std::move(e);
}

// Line and column (1-based, the column in characters) of a byte offset into
// UTF-8 text, the way an editor shows them.
void positionOf(const QByteArray& text, qsizetype offset, int* line, int* column)
{
    offset = std::clamp<qsizetype>(offset, 0, text.size());
    int l = 1, c = 1;
    for (qsizetype i = 0; i < offset; ++i) {
        const auto byte = static_cast<unsigned char>(text[i]);
        if (byte == '\n') {
            ++l;
            c = 1;
        } else if ((byte & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
            ++c;
        }
    }
    *line = l;
    *column = c;
}

// The offset of the first U+FEFF in `text`, raw or as a \ufeff escape; -1
// when there is none. Qt's JSON parser drops a raw one at the start of a
// string but keeps the key in the place of its raw form, so an object's keys
// fall out of order and a lookup may miss one; an escaped one reads, but is
// written back raw and so lost on the next read. Invisible either way, it is
// refused: what a script says is then what it does, and what is saved.
qsizetype byteOrderMark(const QByteArray& text)
{
    qsizetype at = text.indexOf("\xEF\xBB\xBF");
    for (qsizetype escape = text.indexOf("\\u"); escape >= 0; escape = text.indexOf("\\u", escape + 1)) {
        if (at >= 0 && escape > at)
            break;
        qsizetype slashes = 0;
        while (escape - slashes >= 0 && text[escape - slashes] == '\\')
            ++slashes;
        // An odd run of backslashes ends in one that escapes the u; in an
        // even run every backslash is escaped itself.
        if (slashes % 2 == 1 && text.mid(escape + 2, 4).toLower() == "feff")
            return escape;
    }
    return at;
}

std::optional<QJsonDocument> parse(const QByteArray& raw, const QString& source, EditScriptError* error)
{
    QByteArray text = raw;
    if (text.startsWith("\xEF\xBB\xBF"))  // a BOM some editors write
        text.remove(0, 3);
    if (const qsizetype mark = byteOrderMark(text); mark >= 0) {
        EditScriptError e = makeError(
            EditScriptError::Kind::Content, source,
            EditScript::tr("an invisible byte order mark (U+FEFF) inside the text, which a name or value would not "
                           "keep when the script is saved; remove it"));
        positionOf(text, mark, &e.line, &e.column);
        setError(error, std::move(e));
        return std::nullopt;
    }
    if (text.trimmed().isEmpty()) {
        setError(error,
                 makeError(EditScriptError::Kind::Syntax, source, EditScript::tr("it is empty (expected JSON)")));
        return std::nullopt;
    }
    QJsonParseError parseError;
    QJsonDocument document = QJsonDocument::fromJson(text, &parseError);
    if (parseError.error == QJsonParseError::NoError)
        return document;
    EditScriptError e = makeError(EditScriptError::Kind::Syntax, source, parseError.errorString());
    positionOf(text, parseError.offset, &e.line, &e.column);
    setError(error, std::move(e));
    return std::nullopt;
}

// Empty when `value`, operation `index` (0-based) of `count`, is usable.
QString checkOperation(const QJsonValue& value, qsizetype index, qsizetype count)
{
    const QString which =
        count > 0 ? EditScript::tr("operation %1 of %2").arg(index + 1).arg(count) : EditScript::tr("the operation");
    if (!value.isObject())
        return EditScript::tr("%1 is not a JSON object").arg(which);
    const QJsonValue technique = value.toObject().value(QLatin1String("technique"));
    // A scripted gesture ({"gesture": KIND, ...}) names no technique: the
    // registry routes it to the one that takes its kind.
    const QJsonValue gesture = value.toObject().value(QLatin1String("gesture"));
    if (technique.isUndefined() && gesture.isString() && !gesture.toString().trimmed().isEmpty())
        return {};
    if (!technique.isString() || technique.toString().trimmed().isEmpty())
        return EditScript::tr("%1 has no \"technique\" (a non-empty string naming the technique to run)").arg(which);
    return {};
}

}  // namespace

QString EditScriptError::message() const
{
    QString text = source;
    if (line > 0) {
        text += QStringLiteral(":%1").arg(line);
        if (column > 0)
            text += QStringLiteral(":%1").arg(column);
    }
    return text.isEmpty() ? reason : text + QStringLiteral(": ") + reason;
}

std::optional<EditScript> EditScript::readFile(const QString& path, EditScriptError* error)
{
    // A script may be someone else's: only a regular file is read, opened
    // without waiting on a pipe and never read past the size limit.
    RegularFileRead read = readRegularFile(QFile::encodeName(path).toStdString(), kMaxFileSize);
    using Outcome = RegularFileRead::Outcome;
    auto ioError = [&](const QString& reason) {
        setError(error, makeError(EditScriptError::Kind::Io, path, reason));
        return std::nullopt;
    };
    switch (read.outcome) {
    case Outcome::Read:
        break;
    case Outcome::Missing:
    case Outcome::CannotOpen:
    case Outcome::CannotRead:
        return ioError(QString::fromLocal8Bit(std::strerror(read.error ? read.error : ENOENT)));
    case Outcome::NotRegular:
        return ioError(tr("it is not a regular file (a pipe, a device or a folder), which is never read as an edit "
                          "script"));
    case Outcome::TooLarge:
        setError(
            error,
            makeError(EditScriptError::Kind::Content, path,
                      tr("%1 bytes is too large for an edit script (at most %2)").arg(read.size).arg(kMaxFileSize)));
        return std::nullopt;
    }
    return fromJson(QByteArray::fromStdString(read.text), path, error);
}

std::optional<EditScript> EditScript::fromJson(const QByteArray& json, const QString& source, EditScriptError* error)
{
    const std::optional<QJsonDocument> document = parse(json, source, error);
    if (!document)
        return std::nullopt;
    auto fail = [&](EditScriptError::Kind kind, const QString& reason) -> std::optional<EditScript> {
        setError(error, makeError(kind, source, reason));
        return std::nullopt;
    };

    QJsonArray operations;
    if (document->isArray()) {
        operations = document->array();
    } else {
        const QJsonObject root = document->object();
        const QJsonValue format = root.value(QLatin1String("format"));
        if (!format.isString())
            return fail(EditScriptError::Kind::Content,
                        tr("not a Kinema edit script: it has no \"format\": \"%1\"").arg(QLatin1String(kFormat)));
        if (format.toString() != QLatin1String(kFormat))
            return fail(EditScriptError::Kind::Content, tr("a \"%1\" file is not a Kinema edit script (\"%2\")")
                                                            .arg(format.toString(), QLatin1String(kFormat)));
        const QJsonValue version = root.value(QLatin1String("version"));
        const double v = version.toDouble(-1.0);
        if (!version.isDouble() || v < 1.0 || v != std::floor(v))
            return fail(EditScriptError::Kind::Content,
                        tr("its \"version\" must be a whole number from 1 (this Kinema writes %1)").arg(kVersion));
        if (v > kVersion)
            return fail(EditScriptError::Kind::NewerVersion,
                        tr("it was written by a newer Kinema (edit script version %1; this one reads up to %2)")
                            .arg(v, 0, 'f', 0)
                            .arg(kVersion));
        const QJsonValue list = root.value(QLatin1String("operations"));
        if (!list.isArray())
            return fail(EditScriptError::Kind::Content, tr("it has no \"operations\" array"));
        operations = list.toArray();
    }
    const qsizetype count = operations.size();
    for (qsizetype i = 0; i < count; ++i)
        if (const QString why = checkOperation(operations.at(i), i, count); !why.isEmpty())
            return fail(EditScriptError::Kind::Content, why);
    return EditScript(std::move(operations));
}

std::optional<QJsonObject> EditScript::parseOperation(const QByteArray& json, const QString& source,
                                                      EditScriptError* error)
{
    const std::optional<QJsonDocument> document = parse(json, source, error);
    if (!document)
        return std::nullopt;
    const QJsonValue value = document->isObject() ? QJsonValue(document->object()) : QJsonValue(document->array());
    if (const QString why = checkOperation(value, 0, 0); !why.isEmpty()) {
        setError(error, makeError(EditScriptError::Kind::Content, source, why));
        return std::nullopt;
    }
    return document->object();
}

QByteArray EditScript::toJson() const
{
    const QJsonObject root{{QStringLiteral("format"), QLatin1String(kFormat)},
                           {QStringLiteral("version"), kVersion},
                           {QStringLiteral("operations"), m_operations}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

bool EditScript::writeFile(const QString& path, EditScriptError* error) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        setError(error, makeError(EditScriptError::Kind::Io, path, file.errorString()));
        return false;
    }
    const QByteArray text = toJson();
    if (file.write(text) != text.size() || !file.commit()) {
        setError(error, makeError(EditScriptError::Kind::Io, path, file.errorString()));
        return false;
    }
    return true;
}

}  // namespace kinema
