#include "mocap/skeleton_stats.h"

#include <algorithm>

#include "mocap/forward_kinematics.h"

namespace tdbn {

double skeleton_rest_height_m(const Skeleton& s) {
    Motion rest;
    rest.values = Eigen::MatrixXd::Zero(s.channel_count(), 1);
    const Eigen::MatrixXd pts = fk_motion_points(s, rest);
    double lo = pts(1, 0), hi = pts(1, 0);
    for (Eigen::Index i = 1; i < pts.rows(); i += 3) {
        lo = std::min(lo, pts(i, 0));
        hi = std::max(hi, pts(i, 0));
    }
    return hi - lo;
}

Eigen::MatrixXd motion_channel_ranges(const Motion& m) {
    Eigen::MatrixXd r(2, m.channel_count());
    if (m.frame_count() == 0) return r.setZero();
    r.row(0) = m.values.rowwise().minCoeff().transpose();
    r.row(1) = m.values.rowwise().maxCoeff().transpose();
    return r;
}

}  // namespace tdbn
