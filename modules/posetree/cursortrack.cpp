#include "cursortrack.h"

#include "intern/treetiming.h"

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

// The key whose time is exactly t, or -1. The spline gives a knot's value
// exactly as well, but returning the stored key makes "bit-exact at key
// times" independent of how the spline arranges its arithmetic.
int exactKey(const std::vector<double>& times, double t)
{
    const auto it = std::lower_bound(times.begin(), times.end(), t);
    return it != times.end() && *it == t ? static_cast<int>(it - times.begin()) : -1;
}

}  // namespace

CursorTrack::CursorTrack(std::vector<double> times, std::vector<Eigen::Vector3d> positions)
{
    setKeys(std::move(times), std::move(positions));
}

void CursorTrack::setKeys(std::vector<double> times, std::vector<Eigen::Vector3d> positions)
{
    m_times.clear();
    m_positions.clear();
    const size_t n = std::min(times.size(), positions.size());
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(times[i]) || !positions[i].allFinite())
            continue;
        if (!m_times.empty() && !(times[i] > m_times.back()))
            continue;
        m_times.push_back(times[i]);
        m_positions.push_back(positions[i]);
    }
    rebuild();
}

void CursorTrack::setKeyPosition(int key, const Eigen::Vector3d& position)
{
    if (key < 0 || key >= keyCount() || !position.allFinite())
        return;
    m_positions[static_cast<size_t>(key)] = position;
    rebuild();
}

bool CursorTrack::setTiming(std::vector<double> playTimes, std::vector<double> pathTimes)
{
    if (!intern::MonotoneCubic::valid(playTimes, pathTimes))
        return false;
    m_playTimes = std::move(playTimes);
    m_pathTimes = std::move(pathTimes);
    return true;
}

double CursorTrack::pathTime(double playTime) const
{
    return intern::MonotoneCubic::value(m_playTimes, m_pathTimes, playTime);
}

double CursorTrack::playTime(double pathTime) const
{
    return intern::MonotoneCubic::inverse(m_playTimes, m_pathTimes, pathTime);
}

Eigen::Vector3d CursorTrack::atPathTime(double pathTime) const
{
    if (m_times.empty())
        return Eigen::Vector3d::Zero();
    const int key = exactKey(m_times, pathTime);
    if (key >= 0)
        return m_positions[static_cast<size_t>(key)];
    return m_path.value(pathTime);
}

Eigen::Vector3d CursorTrack::at(double playTime) const
{
    return atPathTime(pathTime(playTime));
}

double CursorTrack::startTime() const
{
    if (m_times.empty())
        return 0.0;
    return playTime(m_times.front());
}

double CursorTrack::endTime() const
{
    if (m_times.empty())
        return 0.0;
    return playTime(m_times.back());
}

void CursorTrack::rebuild()
{
    m_path = Vector3Spline(m_times, m_positions);
}

}  // namespace kinema
