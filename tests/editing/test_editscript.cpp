// Edit script files: the round trip, both accepted shapes, and errors that say
// where and what.

#include <editing/editscript.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

using namespace kinema;

Q_DECLARE_METATYPE(kinema::EditScriptError::Kind)

namespace {

QJsonArray sampleOperations()
{
    return QJsonArray{
        QJsonObject{{"technique", "pose-propagation"},
                    {"keyFrame", 120},
                    {"threshold", 0.7},
                    {"select", "auto"},
                    {"joint", "RightArm"},
                    {"rotation", QJsonArray{0.0, 0.0, -15.5}},
                    {"order", "XYZ"},
                    {"interval", QJsonObject{{"before", 20}, {"after", 25}}}},
        QJsonObject{{"technique", "test-rotate"},
                    {"joint", "LeftUpLeg"},
                    {"quaternion", QJsonArray{0.9238795325112867, 0.3826834323650898, 0.0, 0.0}},
                    {"first", 10},
                    {"last", 90}},
    };
}

QString writeText(const QTemporaryDir& dir, const char* name, const QByteArray& text)
{
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::WriteOnly))
        return {};
    file.write(text);
    return file.fileName();
}

}  // namespace

class TestEditScript : public QObject {
    Q_OBJECT

private slots:
    void roundTrip();
    void writesTheFileForm();
    void readsABareArray();
    void acceptsAByteOrderMark();
    void errors_data();
    void errors();
    void messageNamesFileLineAndColumn();
    void columnCountsCharactersNotBytes();
    void missingFileIsAnIoError();
    void failedWriteIsReported();
    void parseOperation_data();
    void parseOperation();
};

void TestEditScript::roundTrip()
{
    QTemporaryDir dir;
    const EditScript script(sampleOperations());
    const QString path = dir.filePath("walk-edit.json");
    EditScriptError error;
    QVERIFY2(script.writeFile(path, &error), qPrintable(error.message()));

    const std::optional<EditScript> back = EditScript::readFile(path, &error);
    QVERIFY2(back, qPrintable(error.message()));
    QCOMPARE(back->size(), 2);
    QVERIFY(*back == script);
    // Doubles survive exactly: a replayed edit must be the recorded one.
    QCOMPARE(back->operations()[1].toObject()["quaternion"].toArray()[0].toDouble(), 0.9238795325112867);

    // Writing again replaces the file (QSaveFile) and reads back the same.
    EditScript shorter;
    shorter.append(sampleOperations()[1].toObject());
    QVERIFY(shorter.writeFile(path, &error));
    QCOMPARE(EditScript::readFile(path)->operations(), shorter.operations());
}

void TestEditScript::writesTheFileForm()
{
    const QJsonObject root = QJsonDocument::fromJson(EditScript(sampleOperations()).toJson()).object();
    QCOMPARE(root["format"].toString(), QString("kinema-edit-script"));
    QCOMPARE(root["version"].toInt(), 1);
    QCOMPARE(root["operations"].toArray(), sampleOperations());
}

void TestEditScript::readsABareArray()
{
    const QByteArray text = QJsonDocument(sampleOperations()).toJson();
    const std::optional<EditScript> script = EditScript::fromJson(text, "hand-written.json");
    QVERIFY(script);
    QCOMPARE(script->operations(), sampleOperations());

    const std::optional<EditScript> empty = EditScript::fromJson("[]", "empty.json");
    QVERIFY(empty);
    QVERIFY(empty->isEmpty());
}

void TestEditScript::acceptsAByteOrderMark()
{
    const std::optional<EditScript> script =
        EditScript::fromJson("\xEF\xBB\xBF[{\"technique\": \"test-rotate\"}]", "bom.json");
    QVERIFY(script);
    QCOMPARE(script->size(), 1);
}

void TestEditScript::errors_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<kinema::EditScriptError::Kind>("kind");
    QTest::addColumn<int>("line");        // 0: no position expected
    QTest::addColumn<QString>("reason");  // a part of the reason

    using Kind = EditScriptError::Kind;
    QTest::newRow("trailing comma") << QByteArray("{\n  \"format\": \"kinema-edit-script\",\n  \"version\": 1,\n"
                                                  "  \"operations\": [\n    {\"technique\": \"x\",}\n  ]\n}\n")
                                    << Kind::Syntax << 5 << "object is missing after a comma";
    QTest::newRow("missing separator") << QByteArray("[\n  {\"technique\": \"a\"}\n  {\"technique\": \"b\"}\n]")
                                       << Kind::Syntax << 3 << "missing value separator";
    QTest::newRow("garbage after") << QByteArray("[]\n\nnonsense") << Kind::Syntax << 3 << "garbage";
    QTest::newRow("empty file") << QByteArray("  \n") << Kind::Syntax << 0 << "empty";
    QTest::newRow("a number") << QByteArray("42") << Kind::Syntax << 1 << "illegal value";
    QTest::newRow("no format") << QByteArray(R"({"version": 1, "operations": []})") << Kind::Content << 0
                               << "no \"format\"";
    QTest::newRow("other format") << QByteArray(R"({"format": "kinema-project", "version": 1, "operations": []})")
                                  << Kind::Content << 0 << "\"kinema-project\" file is not a Kinema edit script";
    QTest::newRow("newer version") << QByteArray(R"({"format": "kinema-edit-script", "version": 2, "operations": []})")
                                   << Kind::NewerVersion << 0 << "newer Kinema (edit script version 2";
    QTest::newRow("version text") << QByteArray(R"({"format": "kinema-edit-script", "version": "1", "operations": []})")
                                  << Kind::Content << 0 << "\"version\" must be a whole number";
    QTest::newRow("version fraction") << QByteArray(
                                             R"({"format": "kinema-edit-script", "version": 1.5, "operations": []})")
                                      << Kind::Content << 0 << "\"version\" must be a whole number";
    QTest::newRow("no operations") << QByteArray(R"({"format": "kinema-edit-script", "version": 1})") << Kind::Content
                                   << 0 << "no \"operations\" array";
    QTest::newRow("operation not an object")
        << QByteArray(R"([{"technique": "a"}, 7])") << Kind::Content << 0 << "operation 2 of 2 is not a JSON object";
    QTest::newRow("operation without technique")
        << QByteArray(R"([{"joint": "RightArm"}])") << Kind::Content << 0 << "operation 1 of 1 has no \"technique\"";
    QTest::newRow("technique not a string")
        << QByteArray(R"([{"technique": 3}])") << Kind::Content << 0 << "operation 1 of 1 has no \"technique\"";
    QTest::newRow("technique blank") << QByteArray(R"([{"technique": "  "}])") << Kind::Content << 0
                                     << "has no \"technique\"";
}

void TestEditScript::errors()
{
    QFETCH(QByteArray, text);
    QFETCH(kinema::EditScriptError::Kind, kind);
    QFETCH(int, line);
    QFETCH(QString, reason);

    EditScriptError error;
    QVERIFY(!EditScript::fromJson(text, "script.json", &error));
    QCOMPARE(error.kind, kind);
    QCOMPARE(error.source, QString("script.json"));
    QCOMPARE(error.line, line);
    if (line > 0)
        QVERIFY(error.column >= 1);
    QVERIFY2(error.reason.contains(reason), qPrintable(error.reason));
    QVERIFY(error.message().startsWith("script.json"));
}

void TestEditScript::messageNamesFileLineAndColumn()
{
    QTemporaryDir dir;
    const QString path = writeText(dir, "broken.json", "[\n  {\"technique\": \"a\",}\n]\n");
    EditScriptError error;
    QVERIFY(!EditScript::readFile(path, &error));
    QCOMPARE(error.kind, EditScriptError::Kind::Syntax);
    QCOMPARE(error.line, 2);
    // Qt reports the offset just past the token where it noticed the problem:
    // here the brace after the comma, in column 21.
    QCOMPARE(error.column, 22);
    QCOMPARE(error.message(), path + ":2:22: " + error.reason);
}

void TestEditScript::columnCountsCharactersNotBytes()
{
    // "ü" and "ß" are two bytes each in UTF-8, one column each in an editor.
    EditScriptError error;
    QVERIFY(!EditScript::fromJson("[{\"technique\": \"Grüße\",}]", "utf8.json", &error));
    QCOMPARE(error.line, 1);
    QCOMPARE(error.column, 25);
}

void TestEditScript::missingFileIsAnIoError()
{
    EditScriptError error;
    QVERIFY(!EditScript::readFile("/nonexistent/script.json", &error));
    QCOMPARE(error.kind, EditScriptError::Kind::Io);
    QVERIFY(error.message().startsWith("/nonexistent/script.json: "));
}

void TestEditScript::failedWriteIsReported()
{
    EditScriptError error;
    QVERIFY(!EditScript(sampleOperations()).writeFile("/nonexistent/dir/script.json", &error));
    QCOMPARE(error.kind, EditScriptError::Kind::Io);
    QVERIFY(error.message().contains("/nonexistent/dir/script.json"));
    QVERIFY(!error.reason.isEmpty());
}

void TestEditScript::parseOperation_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<bool>("ok");
    QTest::addColumn<int>("column");  // of a syntax error, else 0
    QTest::addColumn<QString>("reason");
    QTest::newRow("good") << QByteArray(R"({"technique": "test-rotate", "joint": "RightArm"})") << true << 0
                          << QString();
    QTest::newRow("unquoted key") << QByteArray(R"({"technique": "test-rotate", joint: 1})") << false << 31 << "";
    QTest::newRow("unterminated") << QByteArray(R"({"technique": "test-rotate")") << false << 28 << "";
    QTest::newRow("array") << QByteArray(R"([{"technique": "test-rotate"}])") << false << 0 << "not a JSON object";
    QTest::newRow("no technique") << QByteArray(R"({"joint": "RightArm"})") << false << 0 << "no \"technique\"";
}

void TestEditScript::parseOperation()
{
    QFETCH(QByteArray, text);
    QFETCH(bool, ok);
    QFETCH(int, column);
    QFETCH(QString, reason);
    EditScriptError error;
    const std::optional<QJsonObject> operation = EditScript::parseOperation(text, "--op 1", &error);
    QCOMPARE(operation.has_value(), ok);
    if (ok) {
        QCOMPARE((*operation)["technique"].toString(), QString("test-rotate"));
        return;
    }
    QCOMPARE(error.source, QString("--op 1"));
    if (column > 0) {
        QCOMPARE(error.kind, EditScriptError::Kind::Syntax);
        QCOMPARE(error.line, 1);
        QCOMPARE(error.column, column);
    } else {
        QCOMPARE(error.kind, EditScriptError::Kind::Content);
        QVERIFY2(error.reason.contains(reason), qPrintable(error.reason));
    }
}

QTEST_GUILESS_MAIN(TestEditScript)
#include "test_editscript.moc"
