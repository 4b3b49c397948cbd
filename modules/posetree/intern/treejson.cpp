#include "treejson.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

namespace kinema::intern {

namespace {

void appendNumber(std::string& out, double d)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, std::isfinite(d) ? d : 0.0);
    out.append(buffer, result.ptr);
}

void appendString(std::string& out, const QString& s)
{
    out += '"';
    for (char c : s.toStdString()) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20) {
            static const char* hex = "0123456789abcdef";
            out += "\\u00";
            out += hex[u >> 4];
            out += hex[u & 15];
        } else {
            out += c;
        }
    }
    out += '"';
}

bool allNumbers(const QJsonArray& array)
{
    return std::all_of(array.begin(), array.end(), [](const QJsonValue& v) { return v.isDouble(); });
}

int keyRank(const QString& key)
{
    static const char* first[] = {"format", "version", "id", "name"};
    for (int i = 0; i < 4; ++i)
        if (key == QLatin1String(first[i]))
            return i;
    // Long lists last, so a node's settings read before its targets.
    if (key == QLatin1String("targets") || key == QLatin1String("nodes"))
        return 6;
    return 5;
}

void append(std::string& out, const QJsonValue& value, int indent)
{
    const std::string pad(static_cast<size_t>(indent) * 2, ' '), inner(static_cast<size_t>(indent + 1) * 2, ' ');
    switch (value.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined:
        out += "null";
        break;
    case QJsonValue::Bool:
        out += value.toBool() ? "true" : "false";
        break;
    case QJsonValue::Double:
        appendNumber(out, value.toDouble());
        break;
    case QJsonValue::String:
        appendString(out, value.toString());
        break;
    case QJsonValue::Array: {
        const QJsonArray array = value.toArray();
        if (array.isEmpty()) {
            out += "[]";
        } else if (allNumbers(array)) {
            out += '[';
            for (qsizetype i = 0; i < array.size(); ++i) {
                if (i)
                    out += ", ";
                appendNumber(out, array[i].toDouble());
            }
            out += ']';
        } else {
            out += "[\n";
            for (qsizetype i = 0; i < array.size(); ++i) {
                out += inner;
                append(out, array[i], indent + 1);
                out += i + 1 < array.size() ? ",\n" : "\n";
            }
            out += pad + "]";
        }
        break;
    }
    case QJsonValue::Object: {
        const QJsonObject object = value.toObject();
        if (object.isEmpty()) {
            out += "{}";
            break;
        }
        QStringList keys = object.keys();
        std::stable_sort(keys.begin(), keys.end(),
                         [](const QString& a, const QString& b) { return keyRank(a) < keyRank(b); });
        out += "{\n";
        for (qsizetype i = 0; i < keys.size(); ++i) {
            out += inner;
            appendString(out, keys[i]);
            out += ": ";
            append(out, object.value(keys[i]), indent + 1);
            out += i + 1 < keys.size() ? ",\n" : "\n";
        }
        out += pad + "}";
        break;
    }
    }
}

}  // namespace

std::string treeJson(const QJsonValue& value)
{
    std::string out;
    append(out, value, 0);
    out += '\n';
    return out;
}

LineIndex::LineIndex(std::string_view text)
{
    for (size_t at = text.find('\n'); at != std::string_view::npos; at = text.find('\n', at + 1))
        m_starts.push_back(at + 1);
}

int LineIndex::lineAt(size_t offset) const
{
    if (offset == std::string_view::npos)
        return 0;
    return 1 + static_cast<int>(std::upper_bound(m_starts.begin(), m_starts.end(), offset) - m_starts.begin());
}

namespace {

size_t skipSpace(std::string_view text, size_t p)
{
    while (p < text.size() && (text[p] == ' ' || text[p] == '\t' || text[p] == '\r' || text[p] == '\n'))
        ++p;
    return p;
}

// `p` at the opening quote; the offset past the closing one.
size_t skipString(std::string_view text, size_t p)
{
    for (++p; p < text.size(); ++p) {
        if (text[p] == '\\')
            ++p;
        else if (text[p] == '"')
            return p + 1;
    }
    return std::string_view::npos;
}

size_t skipValue(std::string_view text, size_t p)
{
    p = skipSpace(text, p);
    if (p >= text.size())
        return std::string_view::npos;
    if (text[p] == '"')
        return skipString(text, p);
    if (text[p] != '{' && text[p] != '[') {
        while (p < text.size() && text[p] != ',' && text[p] != ']' && text[p] != '}' && text[p] != ' ' &&
               text[p] != '\t' && text[p] != '\r' && text[p] != '\n')
            ++p;
        return p;
    }
    int depth = 0;
    while (p < text.size()) {
        const char c = text[p];
        if (c == '"') {
            p = skipString(text, p);
            if (p == std::string_view::npos)
                return p;
            continue;
        }
        if (c == '{' || c == '[')
            ++depth;
        else if ((c == '}' || c == ']') && --depth == 0)
            return p + 1;
        ++p;
    }
    return std::string_view::npos;
}

}  // namespace

size_t jsonRoot(std::string_view text)
{
    const size_t p = skipSpace(text, 0);
    return p < text.size() ? p : std::string_view::npos;
}

size_t jsonMember(std::string_view text, size_t object, std::string_view key)
{
    constexpr size_t npos = std::string_view::npos;
    if (object >= text.size() || text[object] != '{')
        return npos;
    size_t p = object + 1;
    while (true) {
        p = skipSpace(text, p);
        if (p >= text.size() || text[p] != '"')
            return npos;
        const size_t end = skipString(text, p);
        if (end == npos)
            return npos;
        const bool match = text.substr(p + 1, end - p - 2) == key;
        p = skipSpace(text, end);
        if (p >= text.size() || text[p] != ':')
            return npos;
        p = skipSpace(text, p + 1);
        if (match)
            return p < text.size() ? p : npos;
        p = skipSpace(text, skipValue(text, p));
        if (p >= text.size() || text[p] != ',')
            return npos;
        ++p;
    }
}

std::vector<size_t> jsonElements(std::string_view text, size_t array)
{
    std::vector<size_t> out;
    if (array >= text.size() || text[array] != '[')
        return out;
    size_t p = skipSpace(text, array + 1);
    if (p < text.size() && text[p] == ']')
        return out;
    while (p < text.size()) {
        out.push_back(p);
        p = skipSpace(text, skipValue(text, p));
        if (p >= text.size() || text[p] != ',')
            break;
        p = skipSpace(text, p + 1);
    }
    return out;
}

}  // namespace kinema::intern
