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

// 1-based line of a byte offset in the text.
int lineAt(std::string_view text, size_t offset);
// Line of the first match of `"key"` followed by `:` and `value` (e.g. the
// `"id": 3` of a node), or 0 when absent; for messages about values that
// parsed fine but mean something wrong.
// `occurrence` 2 finds the second match (a duplicate).
int lineOfKeyValue(std::string_view text, std::string_view key, std::string_view value, int occurrence = 1);
int lineOfKey(std::string_view text, std::string_view key);

// Where values sit in the text of a document QJsonDocument parsed, as byte
// offsets of their first character (npos where the text has no such value),
// for messages about one entry of a long list: QJsonValue keeps no
// positions. Each call scans only the value it is given.
size_t jsonRoot(std::string_view text);
size_t jsonMember(std::string_view text, size_t object, std::string_view key);
std::vector<size_t> jsonElements(std::string_view text, size_t array);
// 1-based lines of ascending offsets, in one pass over the text.
std::vector<int> linesAt(std::string_view text, const std::vector<size_t>& offsets);

}  // namespace kinema::intern
