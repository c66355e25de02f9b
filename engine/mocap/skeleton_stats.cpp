#include "mocap/skeleton_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mocap/forward_kinematics.h"

namespace tdbn {

double skeleton_rest_height_m(const Skeleton& s) {
    Motion rest;
    const std::vector<double> frame = rest_frame(s);
    rest.values = Eigen::Map<const Eigen::VectorXd>(frame.data(), s.channel_count());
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

FloorFit motion_floor_fit(const Skeleton& s, const Motion& m) {
    FloorFit fit;
    const int n = m.frame_count();
    if (n == 0) return fit;
    std::vector<Vec3> pos(static_cast<std::size_t>(s.joint_count())),
        ends(static_cast<std::size_t>(end_site_count(s)));
    std::vector<Mat3> rot(static_cast<std::size_t>(s.joint_count()));
    std::vector<int> end_joint;
    for (int j = 0; j < s.joint_count(); ++j)
        if (s.has_end_site(j)) end_joint.push_back(j);
    std::vector<double> lows(static_cast<std::size_t>(n));
    double lowest = 1e300;
    int lowest_joint = 0;
    for (int f = 0; f < n; ++f) {
        fk_pose(s, m.frame(f), pos, rot);
        fk_end_sites(s, pos, rot, ends);
        double low = 1e300;
        int joint = 0;
        for (int j = 0; j < s.joint_count(); ++j)
            if (pos[static_cast<std::size_t>(j)].y() < low)
                low = pos[static_cast<std::size_t>(j)].y(), joint = j;
        for (std::size_t e = 0; e < ends.size(); ++e)
            if (ends[e].y() < low) low = ends[e].y(), joint = end_joint[e];
        lows[static_cast<std::size_t>(f)] = low;
        if (low < lowest) lowest = low, lowest_joint = joint;
    }
    std::nth_element(lows.begin(), lows.begin() + n / 20, lows.end());
    fit.low_m = lows[static_cast<std::size_t>(n / 20)];
    for (int j = lowest_joint; j >= 0; j = s.parent(j)) fit.chain.insert(fit.chain.begin(), j);
    return fit;
}

std::string motion_fit_warning(const Skeleton& s, const Motion& m, const std::string& source) {
    const FloorFit fit = motion_floor_fit(s, m);
    if (fit.low_m >= -0.02 && fit.low_m <= 0.03) return "";
    std::string bones;
    for (int j : fit.chain)
        if (j != 0) bones += (bones.empty() ? "" : ", ") + s.joint_name(j);
    char figure[96];
    std::snprintf(figure, sizeof figure, "its feet %s %.1f cm %s the floor",
                  fit.low_m < 0 ? "sink" : "hover", std::abs(fit.low_m) * 100,
                  fit.low_m < 0 ? "below" : "above");
    return source + ": warning: the motion does not fit skeleton '" + s.name() + "': " + figure +
           "; the bones " + bones + " look too " + (fit.low_m < 0 ? "long" : "short") +
           " for it (was it captured on another subject's skeleton?)";
}

}  // namespace tdbn
