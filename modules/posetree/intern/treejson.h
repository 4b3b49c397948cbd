#pragma once

#include <QJsonValue>

#include <string>
#include <string_view>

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

}  // namespace kinema::intern
