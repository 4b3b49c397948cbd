#pragma once

#include "treejson.h"

#include <formats/formaterror.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <Eigen/Core>

#include <string>

namespace kinema::intern {

// One pose tree file being read: its text and name for messages, and typed
// access to its values that refuses with a message (file, line, what)
// instead of guessing. Lines come from offsets into the text through one
// line index, so a message costs a binary search, not a scan.
struct FileScope {
    std::string name;  // as the user or the referring file names it
    std::string absolutePath;
    std::string directory;
    std::string text;
    LineIndex lines;

    [[noreturn]] void fail(int line, const std::string& what) const;
    // 0 for npos (a value the text scan did not find).
    int lineAt(size_t offset) const { return lines.lineAt(offset); }

    // A finite number within kMaxTreeMagnitude.
    double number(const QJsonValue& v, int line, const std::string& what) const;
    int integer(const QJsonValue& v, int line, const std::string& what) const;
    std::string string(const QJsonValue& v, int line, const std::string& what) const;
    QJsonArray array(const QJsonValue& v, int line, const std::string& what) const;
    QJsonObject object(const QJsonValue& v, int line, const std::string& what) const;
    // `count` numbers (2 or 3) into a vector, the rest 0.
    Eigen::Vector3d vector(const QJsonValue& v, int count, int line, const std::string& what) const;
};

}  // namespace kinema::intern
