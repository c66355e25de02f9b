#pragma once
// Rotation helpers shared by the motion formats: elementary axis rotations and Euler decomposition.
// Convention: column vectors, right-handed, angles in degrees at the API, v' = R v.

#include <Eigen/Core>
#include <array>

namespace tdbn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Rotation by `degrees` about axis 0 (x), 1 (y) or 2 (z).
Mat3 axis_rotation(int axis, double degrees);

// R = R_{axes[0]}(a0) * R_{axes[1]}(a1) * R_{axes[2]}(a2): axes[0] outermost, axes[2] applied
// first.
Mat3 euler_to_matrix(const std::array<int, 3>& axes, const Vec3& degrees);

// Inverse of euler_to_matrix for a permutation `axes` of {0,1,2}; the middle angle is in [-90, 90].
Vec3 euler_from_matrix(const std::array<int, 3>& axes, const Mat3& r);

// Of the two Euler triples of one rotation, (a, b, c) and (a + 180, 180 - b, c + 180), the one
// whose angles, each unwrapped, lie closest to `reference` (keeps a turning root continuous).
Vec3 euler_nearest(const Vec3& degrees, const Vec3& reference);

// Angle equal to `degrees` modulo 360 that is closest to `reference` (keeps curves continuous).
double angle_unwrap_near(double degrees, double reference);

}  // namespace tdbn
