#pragma once
// Forward kinematics: world positions (metres) and orientations of every joint of a skeleton.
// The kinematic model is stated in skeleton.h. Caller-owned outputs; nothing is allocated.

#include <span>
#include <vector>

#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// World pose of one frame. `frame` holds skeleton.channel_count() values; `positions` and
// `rotations` hold skeleton.joint_count() entries. Positions are in metres.
void fk_pose(const Skeleton& skeleton, std::span<const double> frame, std::span<Vec3> positions,
             std::span<Mat3> rotations);

// World positions (metres) of every end site of a posed skeleton, in joint order; `out` holds
// one entry per joint with an end site.
void fk_end_sites(const Skeleton& skeleton, std::span<const Vec3> positions,
                  std::span<const Mat3> rotations, std::span<Vec3> out);

// The joint's rotation M_j in its own axis frame, from its channel values (degrees).
Mat3 joint_rotation(const Skeleton& skeleton, int joint, std::span<const double> frame);

// The skeleton's rest frame: every rotation 0 and every translation channel its joint's offset
// component (a BVH joint's position channels replace its offset: zeros would fold the body into a
// point). Allocates the frame.
std::vector<double> rest_frame(const Skeleton& skeleton);

// Number of end sites of a skeleton.
int end_site_count(const Skeleton& skeleton);

// Positions of all joints (then all end sites) for every frame: a (3 * points) x frames matrix.
Eigen::MatrixXd fk_motion_points(const Skeleton& skeleton, const Motion& motion);

}  // namespace tdbn
