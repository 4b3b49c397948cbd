#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kinema::intern {

// What a joint name says about the joint, independent of the naming style:
// "LeftUpLeg", "CC_Base_L_Thigh", "thigh.l", "lhand" and "mixamorig:LeftHand"
// all reduce to a side and a list of lowercase words.
struct JointNameInfo {
    int side = 0;  // +1 left, -1 right, 0 none
    std::vector<std::string> words;  // lowercase, without side words and numbers
    bool helper = false;             // twist, share-bone, roll, "__" and end helpers

    bool has(std::string_view word) const;
    // A word that contains `part` ("lowerneck" contains "neck").
    bool hasPart(std::string_view part) const;

    bool isFinger() const;
    bool isHand() const;
    bool isElbow() const;
    bool isKnee() const;
    bool isFoot() const;
    bool isToe() const;
    bool isHead() const;
    bool isNeck() const;
};

JointNameInfo parseJointName(std::string_view name);

}  // namespace kinema::intern
