#pragma once

namespace kinema {

// QUndoCommand::id() values, one block of 100 per owner, so commands of two
// plugins never merge by accident. A new plugin takes the next free block and
// adds it here.
namespace mergeid {
inline constexpr int kCoreBlock = 1000;  // commands of modules/document
inline constexpr int kIntervalBarDrag = kCoreBlock + 1;
inline constexpr int kJointLimitEdit = kCoreBlock + 2;
inline constexpr int kTestMotionEdit = kCoreBlock + 99;  // tests only

inline constexpr int kPosePropagationBlock = 1100;  // plugins/pose-propagation
inline constexpr int kPosePropagationDrag = kPosePropagationBlock + 1;
}  // namespace mergeid

}  // namespace kinema
