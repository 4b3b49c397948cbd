#pragma once

#include <QJsonValue>

#include <string>
#include <string_view>
#include <vector>

namespace kinema::intern {

// JSON text for a pose tree file. QJsonDocument's indented output puts every
// number of every quaternion on a line of its own; this keeps arrays of
// numbers on one line, puts "format" and "version" first, and writes doubles
// as the shortest decimal that reads back to the same bits (std::to_chars).
std::string treeJson(const QJsonValue& value);

// 1-based lines of byte offsets, by binary search over the line starts
// (found in one pass when the index is made): a message about the last of
// 100,000 nodes costs what one about the first does.
class LineIndex {
public:
    LineIndex() = default;
    explicit LineIndex(std::string_view text);
    // npos (a value not found in the text) gives 0, "no line".
    int lineAt(size_t offset) const;

private:
    std::vector<size_t> m_starts;  // of lines 2, 3, ...
};

// Where values sit in the text of a document QJsonDocument parsed, as byte
// offsets of their first character (npos where the text has no such value),
// for messages about one entry of a long list: QJsonValue keeps no
// positions. Each call scans only the value it is given.
size_t jsonRoot(std::string_view text);
size_t jsonMember(std::string_view text, size_t object, std::string_view key);
std::vector<size_t> jsonElements(std::string_view text, size_t array);

}  // namespace kinema::intern
