#include "core/rotation.h"

#include <cmath>
#include <numbers>

namespace tdbn {

Mat3 axis_rotation(int axis, double degrees) {
    const double a = degrees * (std::numbers::pi / 180.0);
    const double c = std::cos(a), s = std::sin(a);
    Mat3 r = Mat3::Identity();
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    r(i, i) = c;
    r(i, j) = -s;
    r(j, i) = s;
    r(j, j) = c;
    return r;
}

Mat3 euler_to_matrix(const std::array<int, 3>& axes, const Vec3& degrees) {
    return axis_rotation(axes[0], degrees[0]) * axis_rotation(axes[1], degrees[1]) *
           axis_rotation(axes[2], degrees[2]);
}

// For R = R_i(a) R_j(b) R_k(c) with (i,j,k) a permutation of axes and s = +1 for the cyclic
// orders (xyz, yzx, zxy), -1 otherwise: sin b = s R[i][k], tan a = -s R[j][k] / R[k][k],
// tan c = -s R[i][j] / R[i][i]. Near gimbal lock (|cos b| ~ 0) c is set to 0 and a absorbs it.
Vec3 euler_from_matrix(const std::array<int, 3>& axes, const Mat3& r) {
    const int i = axes[0], j = axes[1], k = axes[2];
    const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    const double sb = std::clamp(s * r(i, k), -1.0, 1.0);
    const double b = std::asin(sb);
    double a, c;
    if (std::abs(sb) < 1.0 - 1e-12) {
        a = std::atan2(-s * r(j, k), r(k, k));
        c = std::atan2(-s * r(i, j), r(i, i));
    } else {
        // Gimbal lock: R_i(a) R_j(+-90) has the same effect for a - (+-)c; put all of it in a.
        c = 0.0;
        a = std::atan2(s * r(k, j), r(j, j));
    }
    constexpr double kDeg = 180.0 / std::numbers::pi;
    return Vec3(a * kDeg, b * kDeg, c * kDeg);
}

double angle_unwrap_near(double degrees, double reference) {
    return degrees - 360.0 * std::round((degrees - reference) / 360.0);
}

Vec3 euler_nearest(const Vec3& d, const Vec3& ref) {
    Vec3 best;
    double best_distance = 1e300;
    for (const Vec3& candidate : {d, Vec3(d[0] + 180.0, 180.0 - d[1], d[2] + 180.0)}) {
        Vec3 u;
        for (int k = 0; k < 3; ++k) u[k] = angle_unwrap_near(candidate[k], ref[k]);
        if (const double dist = (u - ref).squaredNorm(); dist < best_distance) {
            best_distance = dist;
            best = u;
        }
    }
    return best;
}

}  // namespace tdbn
