#pragma once

#include <editing/editingexport.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace kinema {

// Why an edit script (or one operation given as text) could not be read.
struct KINEMA_EDITING_EXPORT EditScriptError {
    enum class Kind {
        Io,            // the file could not be opened, read or written
        Syntax,        // not JSON; line and column say where
        Content,       // JSON, but not an edit script (wrong shape, bad operation)
        NewerVersion,  // written by a newer Kinema
    };
    Kind kind = Kind::Content;
    QString source;  // the file name, or what the text came from ("--op 2")
    int line = 0;    // 1-based; 0 when the problem has no position
    int column = 0;  // 1-based, in characters
    QString reason;  // readable by a user

    // "source:line:column: reason", the parts that are known.
    QString message() const;
};

// A recorded sequence of headless operations ({"technique": ID, ...}) that
// replays edits on a clip, in the file form
//   {"format": "kinema-edit-script", "version": 1, "operations": [...]}.
// A bare array of operations is read too, so scripts can be written by hand.
// Every operation is an object with a non-empty string "technique", or a
// scripted gesture {"gesture": KIND, ...} (Gesture::toJson); what the
// technique does with the rest is checked when it runs.
class KINEMA_EDITING_EXPORT EditScript {
    Q_DECLARE_TR_FUNCTIONS(kinema::EditScript)

public:
    static constexpr int kVersion = 1;
    static constexpr const char* kFormat = "kinema-edit-script";
    // Larger files are refused before they are read: an edit script is a
    // handful of operations, not megabytes.
    static constexpr qint64 kMaxFileSize = 64LL * 1024 * 1024;

    EditScript() = default;
    explicit EditScript(QJsonArray operations) : m_operations(std::move(operations)) {}

    const QJsonArray& operations() const { return m_operations; }
    void setOperations(QJsonArray operations) { m_operations = std::move(operations); }
    void append(const QJsonObject& operation) { m_operations.append(operation); }
    qsizetype size() const { return m_operations.size(); }
    bool isEmpty() const { return m_operations.isEmpty(); }

    // Reads a script file. On failure returns nothing and fills *error.
    static std::optional<EditScript> readFile(const QString& path, EditScriptError* error = nullptr);
    // Parses script text; `source` names it in messages.
    static std::optional<EditScript> fromJson(const QByteArray& json, const QString& source,
                                              EditScriptError* error = nullptr);
    // Parses one operation (a command line's --op): a JSON object with a
    // string "technique".
    static std::optional<QJsonObject> parseOperation(const QByteArray& json, const QString& source,
                                                     EditScriptError* error = nullptr);

    // The file form, indented.
    QByteArray toJson() const;
    // Writes through QSaveFile, so a failed write leaves an old file intact.
    bool writeFile(const QString& path, EditScriptError* error = nullptr) const;

    bool operator==(const EditScript&) const = default;

private:
    QJsonArray m_operations;
};

}  // namespace kinema
