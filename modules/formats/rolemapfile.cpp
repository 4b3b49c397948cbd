#include "rolemapfile.h"

#include <QByteArray>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <algorithm>
#include <vector>

namespace kinema {

namespace {

[[noreturn]] void badInput(const std::string& name, int line, const std::string& why)
{
    throw FormatError(FormatError::Kind::BadInput, name, line, why);
}

int lineAt(std::string_view text, size_t offset)
{
    offset = std::min(offset, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// Line of a key in the text, for messages about a key that parsed fine.
int lineOfKey(std::string_view text, const QString& key)
{
    const QByteArray quoted = "\"" + key.toUtf8() + "\"";
    const size_t at = text.find(std::string_view(quoted.constData(), static_cast<size_t>(quoted.size())));
    return at == std::string_view::npos ? 0 : lineAt(text, at);
}

std::string roleList()
{
    std::string out;
    for (int r = 0; r < kJointRoleCount; ++r)
        out += (r ? ", " : "") + std::string(jointRoleName(static_cast<JointRole>(r)));
    return out;
}

} // namespace

RoleMapFile::RoleMap RoleMapFile::read(const std::string& path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        throw FormatError(FormatError::Kind::Io, path, 0,
                          "cannot open the role map: " + file.errorString().toStdString());
    const QByteArray bytes = file.readAll();
    return parse(std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())), path);
}

RoleMapFile::RoleMap RoleMapFile::parse(std::string_view json, const std::string& name)
{
    QJsonParseError error;
    const QJsonDocument document =
        QJsonDocument::fromJson(QByteArray(json.data(), static_cast<qsizetype>(json.size())), &error);
    if (error.error != QJsonParseError::NoError)
        badInput(name, lineAt(json, static_cast<size_t>(std::max(0, error.offset))),
                 "not valid JSON: " + error.errorString().toStdString());
    if (!document.isObject())
        badInput(name, 1, "a role map is a JSON object of role names to joint names, like {\"pelvis\": \"Hips\"}");
    RoleMap roles;
    const QJsonObject object = document.object();
    for (auto it = object.begin(); it != object.end(); ++it) {
        const std::string key = it.key().toStdString();
        const int line = lineOfKey(json, it.key());
        const auto role = jointRoleFromName(key);
        if (!role)
            badInput(name, line, "unknown role \"" + key + "\"; the roles are " + roleList());
        if (!it.value().isString())
            badInput(name, line, "the joint for role \"" + key + "\" must be a string (a joint name)");
        const std::string joint = it.value().toString().toStdString();
        if (joint.empty())
            badInput(name, line, "the joint name for role \"" + key + "\" is empty");
        roles[*role] = joint;
    }
    return roles;
}

void RoleMapFile::apply(Skeleton& skeleton, const RoleMap& roles, const std::string& name)
{
    // Tried on a copy so that a map naming a missing joint changes nothing.
    Skeleton trial = skeleton;
    const std::vector<std::string> missing = trial.overrideRoles(roles);
    if (!missing.empty()) {
        std::string list;
        for (const std::string& joint : missing) {
            std::string roleNames;
            for (const auto& [role, mapped] : roles)
                if (mapped == joint)
                    roleNames += (roleNames.empty() ? "" : ", ") + std::string(jointRoleName(role));
            list += (list.empty() ? "\"" : ", \"") + joint + "\" (" + roleNames + ")";
        }
        badInput(name, 0, "the skeleton has no joint named " + list);
    }
    skeleton = std::move(trial);
}

} // namespace kinema
