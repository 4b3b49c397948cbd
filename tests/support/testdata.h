#pragma once

#include <formats/bvhreader.h>
#include <motion/jointroles.h>

#include "testpaths.h"

#include <QString>
#include <QTest>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>

namespace kinema::test {

inline std::string mocapPath(const char* fileName)
{
    return dataDir() + "/mocap/" + fileName;
}

inline std::string dataPath(const char* relative)
{
    return dataDir() + "/" + relative;
}

inline Motion loadClip(const char* fileName)
{
    return BvhReader::readFile(mocapPath(fileName));
}

inline Motion loadClip(const QString& fileName)
{
    return loadClip(fileName.toUtf8().constData());
}

// Every shipped clip, for tests that must hold on all four skeletons.
inline const char* const kAllClips[] = {
    "walk_cmu_05_01.bvh",
    "run_cmu_02_03_iclone.bvh",
    "jump_cmu_01_01.bvh",
    "punch_cmu_02_05_iclone.bvh",
    "armgesture_cmu_02_10_iclone.bvh",
    "dance_cmu_05_02.bvh",
    "long_basketball_cmu_06_13.bvh",
    "walk_cmu_131_01_3dsmax.bvh",
    "runleap_cmu_49_04_makehuman.bvh",
};

// The same clip in units `factor` times larger: offsets and translations scaled.
inline Motion scaledCopy(const Motion& motion, double factor)
{
    Skeleton scaled;
    for (Joint j : motion.skeleton().joints()) {
        j.offset *= factor;
        scaled.addJoint(j);
    }
    for (EndSite e : motion.skeleton().endSites()) {
        e.offset *= factor;
        scaled.addEndSite(e);
    }
    for (int r = 0; r < kJointRoleCount; ++r)
        scaled.setRoleJoint(static_cast<JointRole>(r), motion.skeleton().roleJoint(static_cast<JointRole>(r)));
    Motion big(scaled, motion.frameCount(), motion.frameTime());
    big.rotations() = motion.rotations();
    for (size_t i = 0; i < big.translations().size(); ++i)
        big.translations()[i] = factor * motion.translations()[i];
    return big;
}

// Two joints, 120 fps: a still root "Hips" and an "Arm" swinging about X as
// amplitude * sin(2 pi t / period) degrees, plus uniform jitter: a motion
// whose turning points are known exactly (extremes at period/4 + k period/2).
inline Motion swingMotion(int frames, double periodSeconds, double amplitudeDegrees, double jitterDegrees = 0.0)
{
    constexpr double kPi = 3.14159265358979323846;
    constexpr double kFps = 120.0;
    Skeleton skeleton;
    Joint root;
    root.name = "Hips";
    skeleton.addJoint(root);
    Joint arm;
    arm.name = "Arm";
    arm.parent = 0;
    arm.offset = Eigen::Vector3d(0, 1, 0);
    skeleton.addJoint(arm);
    Motion motion(skeleton, frames, 1.0 / kFps);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> noise(-jitterDegrees, jitterDegrees);
    for (int f = 0; f < frames; ++f) {
        const double degrees = amplitudeDegrees * std::sin(2.0 * kPi * (f / kFps) / periodSeconds) +
                               (jitterDegrees > 0.0 ? noise(random) : 0.0);
        motion.rotation(f, 0) = Eigen::Quaterniond::Identity();
        motion.rotation(f, 1) = Eigen::Quaterniond(Eigen::AngleAxisd(degrees * kPi / 180.0, Eigen::Vector3d::UnitX()));
    }
    return motion;
}

// A `clip` column with one row per shipped clip, for `_data` functions.
inline void addClipRows()
{
    QTest::addColumn<QString>("clip");
    for (const char* clip : kAllClips)
        QTest::newRow(clip) << QString(clip);
}

}  // namespace kinema::test
