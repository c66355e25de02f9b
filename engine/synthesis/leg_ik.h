#pragma once
// Leg inverse kinematics on a skeleton's own channels: the knee, the hip's rotations
// and the foot are adjusted, least change first, so that the toe joint reaches a target while
// the foot keeps the orientation it has in the pose, the rest of the pose untouched:
//   1. the ankle's target is the toe's target plus the pose's ankle-from-toe vector;
//   2. the knee bends (a one-dimensional search on its flexion channel, so a near-straight leg
//      is no singularity) until hip and ankle are as far apart as hip and ankle target;
//   3. the hip turns by the shortest arc that points the hip-to-ankle line at the target
//      (its channels from an Euler decomposition in the file's order, on the pose's branch);
//   4. the foot turns back to its pose orientation, and its channels are polished by damped
//      least squares so the toe lands on the target.
// Any axis frames and DOF orders of the file are respected, and ASF limits are kept.
// Allocates nothing.

#include <array>
#include <span>

#include "core/result.h"
#include "mocap/skeleton.h"

namespace tdbn {

// Most joints from a hip to its toe, both included (the rig's four and twist or helper joints).
inline constexpr int kMaxLegJoints = 8;

// The joints of one leg from the rig's roles (hip, knee, ankle, toe; CMU lfemur, ltibia, lfoot,
// ltoes), and every joint between them, root side first.
struct LegChain {
    int femur = -1, tibia = -1, foot = -1, toe = -1;  // the hip, knee, ankle and toe joints
    std::array<int, kMaxLegJoints> path{};            // hip .. toe
    int path_length = 0;
    int knee_channel = -1;  // the knee's flexion channel (rig_flexion_channel)
    double length_m = 0;    // hip to ankle, fully stretched
};

// The left and right legs of the skeleton's rig; fails naming a missing role, a leg whose joints
// are not one chain hip .. knee .. ankle .. toe (of at most kMaxLegJoints), or a hip without
// three rotation channels or a knee without one.
Result<std::array<LegChain, 2>> leg_chains_find(const Skeleton& skeleton);

// Moves the toe joint of `leg` to `toe_target` (world, metres). `positions` and `rotations`
// hold the frame's forward kinematics (fk_pose) on entry and the leg's new joints on return.
// Returns the toe's remaining distance from its target (metres): non-zero when out of reach.
double leg_ik_solve(const Skeleton& skeleton, const LegChain& leg, const Vec3& toe_target,
                    std::span<double> frame, std::span<Vec3> positions, std::span<Mat3> rotations);

}  // namespace tdbn
