#pragma once

#include <formats/bvhreader.h>

#include <QString>
#include <QTest>

#include <string>

namespace kinema::test {

inline std::string mocapPath(const char* fileName)
{
    return std::string(KINEMA_TEST_DATA) + "/mocap/" + fileName;
}

inline std::string dataPath(const char* relative)
{
    return std::string(KINEMA_TEST_DATA) + "/" + relative;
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
    "walk_cmu_05_01.bvh",           "run_cmu_02_03_iclone.bvh",      "jump_cmu_01_01.bvh",
    "punch_cmu_02_05_iclone.bvh",   "armgesture_cmu_02_10_iclone.bvh", "dance_cmu_05_02.bvh",
    "long_basketball_cmu_06_13.bvh", "walk_cmu_131_01_3dsmax.bvh",    "runleap_cmu_49_04_makehuman.bvh",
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

// A `clip` column with one row per shipped clip, for `_data` functions.
inline void addClipRows()
{
    QTest::addColumn<QString>("clip");
    for (const char* clip : kAllClips)
        QTest::newRow(clip) << QString(clip);
}

}  // namespace kinema::test
