#include "treefilescope.h"

#include "treechecks.h"

#include <cmath>

namespace kinema::intern {

void FileScope::fail(int line, const std::string& what) const
{
    throw FormatError(FormatError::Kind::BadInput, name, line, what);
}

double FileScope::number(const QJsonValue& v, int line, const std::string& what) const
{
    if (!v.isDouble())
        fail(line, what + " must be a number");
    const double d = v.toDouble();
    if (const std::string problem = numberProblem(d); !problem.empty())
        fail(line, what + " " + problem);
    return d;
}

int FileScope::integer(const QJsonValue& v, int line, const std::string& what) const
{
    if (!v.isDouble())
        fail(line, what + " must be an integer");
    const double d = v.toDouble();
    if (!std::isfinite(d) || d != std::floor(d) || d < -2147483648.0 || d > 2147483647.0)
        fail(line, what + " must be an integer");
    return static_cast<int>(d);
}

std::string FileScope::string(const QJsonValue& v, int line, const std::string& what) const
{
    if (!v.isString())
        fail(line, what + " must be a string");
    return v.toString().toStdString();
}

QJsonArray FileScope::array(const QJsonValue& v, int line, const std::string& what) const
{
    if (!v.isArray())
        fail(line, what + " must be an array");
    return v.toArray();
}

QJsonObject FileScope::object(const QJsonValue& v, int line, const std::string& what) const
{
    if (!v.isObject())
        fail(line, what + " must be an object");
    return v.toObject();
}

Eigen::Vector3d FileScope::vector(const QJsonValue& v, int count, int line, const std::string& what) const
{
    const QJsonArray a = array(v, line, what);
    if (a.size() != count)
        fail(line, what + " must have " + std::to_string(count) + " numbers, not " + std::to_string(a.size()));
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int i = 0; i < count; ++i)
        out[i] = number(a[i], line, what + " entry " + std::to_string(i));
    return out;
}

}  // namespace kinema::intern
