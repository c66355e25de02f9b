#pragma once
// Leg inverse kinematics on a skeleton's own channels: the knee (tibia), the femur's rotations
// and the foot are adjusted, least change first, so that the toe joint reaches a target while
// the foot keeps the orientation it has in the pose, the rest of the pose untouched:
//   1. the ankle's target is the toe's target plus the pose's ankle-from-toe vector;
//   2. the knee bends (a one-dimensional search on the tibia's channel, so a near-straight leg
//      is no singularity) until hip and ankle are as far apart as hip and ankle target;
//   3. the femur turns by the shortest arc that points the hip-to-ankle line at the target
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

// The joints of one leg, root side first (CMU names: lfemur, ltibia, lfoot, ltoes).
struct LegChain {
    int femur = -1, tibia = -1, foot = -1, toe = -1;
    double length_m = 0;  // hip to ankle, fully stretched
};

// The left and right legs of a skeleton with CMU bone names; fails naming a missing bone, or a
// femur without three rotation channels or a tibia without one.
Result<std::array<LegChain, 2>> leg_chains_find(const Skeleton& skeleton);

// Moves the toe joint of `leg` to `toe_target` (world, metres). `positions` and `rotations`
// hold the frame's forward kinematics (fk_pose) on entry and the leg's new joints on return.
// Returns the toe's remaining distance from its target (metres): non-zero when out of reach.
double leg_ik_solve(const Skeleton& skeleton, const LegChain& leg, const Vec3& toe_target,
                    std::span<double> frame, std::span<Vec3> positions, std::span<Mat3> rotations);

}  // namespace tdbn
