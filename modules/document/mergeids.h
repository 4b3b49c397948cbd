#pragma once

namespace kinema {

// QUndoCommand::id() values of the core's commands. Techniques never need
// one: their commands merge by technique id (MotionEditCommand), so this
// header is not edited for a plugin and plugins do not include it.
namespace mergeid {
inline constexpr int kCoreBlock = 1000;  // commands of modules/document
inline constexpr int kIntervalBarDrag = kCoreBlock + 1;
inline constexpr int kJointLimitEdit = kCoreBlock + 2;
// Every technique's drag steps; MotionEditCommand::mergeWith tells the
// techniques apart by id.
inline constexpr int kTechniqueDrag = kCoreBlock + 3;
inline constexpr int kPoseTreeTargetDrag = kCoreBlock + 4;
inline constexpr int kPoseTreeCursorDrag = kCoreBlock + 5;
inline constexpr int kPoseTreeEditDrag = kCoreBlock + 6;
inline constexpr int kTestMotionEdit = kCoreBlock + 99;  // tests only
}  // namespace mergeid

}  // namespace kinema
