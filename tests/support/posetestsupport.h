#pragma once

#include <motion/pose.h>

namespace kinema::test {

// Bit-for-bit equality of two poses (every quaternion coefficient and
// translation), for the places that promise exactness: a pose tree's play
// and evaluation, undo, replay. One definition, so every folder's tests hold
// those promises to the same standard.
inline bool samePose(const Pose& a, const Pose& b)
{
    if (a.rotations.size() != b.rotations.size() || a.translations.size() != b.translations.size())
        return false;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        if (a.rotations[j].coeffs() != b.rotations[j].coeffs())
            return false;
    return a.translations == b.translations;
}

}  // namespace kinema::test
