#pragma once

#include <motion/spline.h>
#include <posetree/posetreeexport.h>

#include <Eigen/Core>

#include <vector>

namespace kinema {

// Where a node's cursor is over time. Two curves, edited apart: the path
// (cursor positions at path times, a C2 cubic spline through them) and the
// timing (play time -> path time, a monotone cubic through (play, path)
// pairs; identity when empty). Retiming a motion edits the timing and keeps
// the path; reshaping the path keeps the timing.
//
// At a key's own time the path gives that key's position bit-exactly (an
// embedded clip relies on it: the cursor sits on each frame's target at that
// frame's time). Times are seconds; an embedded clip keys frame f at
// f * frameTime, computed as CursorTrack::frameTime(f, frameTime).
class KINEMA_POSETREE_EXPORT CursorTrack {
public:
    CursorTrack() = default;
    // Keys with non-increasing times or non-finite values are dropped.
    CursorTrack(std::vector<double> times, std::vector<Eigen::Vector3d> positions);

    static double frameTime(int frame, double secondsPerFrame) { return frame * secondsPerFrame; }

    bool empty() const { return m_times.empty(); }
    int keyCount() const { return static_cast<int>(m_times.size()); }
    const std::vector<double>& times() const { return m_times; }
    const std::vector<Eigen::Vector3d>& positions() const { return m_positions; }
    void setKeys(std::vector<double> times, std::vector<Eigen::Vector3d> positions);
    // Moves one key (path shape), keeping its time.
    void setKeyPosition(int key, const Eigen::Vector3d& position);

    const std::vector<double>& timingPlayTimes() const { return m_playTimes; }
    const std::vector<double>& timingPathTimes() const { return m_pathTimes; }
    // Both strictly increasing and finite, else the timing is left as it was
    // and false is returned. Empty vectors restore the identity.
    bool setTiming(std::vector<double> playTimes, std::vector<double> pathTimes);

    double pathTime(double playTime) const;
    // The inverse: the play time at which the timing reaches `pathTime`, to
    // the last bit at the timing's knots (a re-timing view places a key's
    // handle there).
    double playTime(double pathTime) const;
    Eigen::Vector3d at(double playTime) const;  // the path at pathTime(playTime)
    Eigen::Vector3d atPathTime(double pathTime) const;
    double startTime() const;  // play time of the first key (through the inverse timing)
    double endTime() const;

private:
    void rebuild();

    std::vector<double> m_times;
    std::vector<Eigen::Vector3d> m_positions;
    std::vector<double> m_playTimes, m_pathTimes;
    Vector3Spline m_path;
};

}  // namespace kinema
