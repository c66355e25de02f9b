#pragma once
// Leg inverse kinematics on a skeleton's own channels: the knee, the hip's rotations
// and the foot are adjusted, least change first, so that the ankle and a point of the foot (the
// toe joint, or the toe tip) reach their targets, the rest of the pose untouched:
//   1. the ankle's target is given (leg_ik_solve_foot), or the toe's target plus the pose's
//      ankle-from-toe vector (leg_ik_solve: the foot keeps the orientation it has in the pose);
//   2. the knee bends (a one-dimensional search on its flexion channel, so a near-straight leg
//      is no singularity) until hip and ankle are as far apart as hip and ankle target;
//   3. the hip turns by the shortest arc that points the hip-to-ankle line at the target
//      (its channels from an Euler decomposition in the file's order, on the pose's branch);
//   4. the foot turns back to its pose orientation, and its channels are polished by damped
//      least squares so the toe (or the toe tip) lands on its target: with the ankle in place
//      the foot's two or three rotations set its pitch and yaw.
// Any axis frames and DOF orders of the file are respected, and ASF limits are kept.
// Allocates nothing.

#include <array>
#include <span>

#include "core/result.h"
#include "mocap/skeleton.h"

namespace tdbn {

// Most joints from a hip to its toe, both included (the rig's four and twist or helper joints).
inline constexpr int kMaxLegJoints = 8;

// The joints of one leg from the rig's roles (hip, knee, ankle, toe), and every joint between
// them, root side first.
struct LegChain {
    int femur = -1, tibia = -1, foot = -1, toe = -1;  // the hip, knee, ankle and toe joints
    std::array<int, kMaxLegJoints> path{};            // hip .. toe
    int path_length = 0;
    int knee_channel = -1;  // the knee's flexion channel (rig_flexion_channel)
    int toe_channel = -1;   // the toe's flexion channel, or -1
    double length_m = 0;    // hip to ankle, fully stretched
    // The toe tip from the toe joint, in the toe's frame (file units, as an offset): the toe's
    // end site, else its one child's offset, else zero (the tip is the toe joint).
    Vec3 tip = Vec3::Zero();
};

// World position (metres) of the leg's toe tip in a posed skeleton (fk_pose's outputs).
Vec3 leg_toe_tip(const Skeleton& skeleton, const LegChain& leg, std::span<const Vec3> positions,
                 std::span<const Mat3> rotations);

// The left and right legs of the skeleton's rig; fails naming a missing role, a leg whose joints
// are not one chain hip .. knee .. ankle .. toe (of at most kMaxLegJoints), or a hip without
// three rotation channels or a knee without one.
Result<std::array<LegChain, 2>> leg_chains_find(const Skeleton& skeleton);

// Moves the toe joint of `leg` to `toe_target` (world, metres). `positions` and `rotations`
// hold the frame's forward kinematics (fk_pose) on entry and the leg's new joints on return.
// Returns the toe's remaining distance from its target (metres): non-zero when out of reach.
double leg_ik_solve(const Skeleton& skeleton, const LegChain& leg, const Vec3& toe_target,
                    std::span<double> frame, std::span<Vec3> positions, std::span<Mat3> rotations);

// The point of the foot leg_ik_solve_foot turns onto its target.
enum class FootPoint { kToeTip, kToeJoint };

// Moves the ankle of `leg` to `ankle_target` and turns the foot so that its toe tip
// (leg_toe_tip), or its toe joint, reaches `point_target` (world, metres), the toe joint keeping
// its angle: the whole foot placed. The point's target should be as far from the ankle's as the
// pose's point is from its ankle. Same frame, positions and rotations as leg_ik_solve. Returns
// the larger of the ankle's and the point's remaining distances from their targets (metres).
double leg_ik_solve_foot(const Skeleton& skeleton, const LegChain& leg, const Vec3& ankle_target,
                         const Vec3& point_target, std::span<double> frame,
                         std::span<Vec3> positions, std::span<Mat3> rotations,
                         FootPoint point = FootPoint::kToeTip);

// Bends the toe joint of `leg` on its flexion channel (within its limits) until the toe tip is
// no lower than `floor_y` (world, metres), as the toes bend at the ball when the heel is up;
// nothing when it is not below. Same frame, positions and rotations as leg_ik_solve. Returns how
// far the tip is still below `floor_y` (metres, 0 when not).
double leg_toe_lift(const Skeleton& skeleton, const LegChain& leg, double floor_y,
                    std::span<double> frame, std::span<Vec3> positions, std::span<Mat3> rotations);

}  // namespace tdbn
