#include "metrics/foot_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mocap/forward_kinematics.h"

namespace tdbn {

FootSkating foot_skating(const Skeleton& s, const Motion& motion, bool in_place,
                         double contact_height, double toe_clearance) {
    Motion m = motion;
    if (in_place)
        for (const Channel c : {Channel::kTx, Channel::kTz})
            if (const int k = s.find_channel(s.joint_name(rig_root_joint(s)), c);
                k >= 0 && m.frame_count() > 0)
                m.values.row(k).setConstant(m.values(k, 0));
    const Eigen::MatrixXd p = fk_motion_points(s, m);
    double sum = 0;
    long contact = 0, frames = 0;
    std::vector<double> heights;
    for (int side = 0; side < 2; ++side) {
        const int j = s.rig().joint(sided(Role::kLeftToe, side));
        if (j < 0 || m.frame_count() < 2) continue;
        // Lowest height within a second either way: the ground level for this toe at this time,
        // which a change of gait (the body dips when running) does not shift.
        const int n = m.frame_count(), w = std::max(1, static_cast<int>(std::lround(m.fps)));
        std::vector<double> lowest(static_cast<std::size_t>(n));
        for (int t = 0; t < n; ++t)
            lowest[static_cast<std::size_t>(t)] =
                p.row(3 * j + 1)
                    .segment(std::max(0, t - w), std::min(n, t + w + 1) - std::max(0, t - w))
                    .minCoeff();
        const auto up = [&](int t) {
            return p(3 * j + 1, t) > lowest[static_cast<std::size_t>(t)] + contact_height;
        };
        for (int t = 1; t < n; ++t) {
            ++frames;
            if (up(t) || up(t - 1)) continue;
            ++contact;
            sum +=
                std::hypot(p(3 * j, t) - p(3 * j, t - 1), p(3 * j + 2, t) - p(3 * j + 2, t - 1)) *
                m.fps;
            heights.push_back(p(3 * j + 1, t) - toe_clearance);
        }
    }
    FootSkating f;
    f.speed = contact ? sum / static_cast<double>(contact) : 0;
    f.contact_fraction = frames ? static_cast<double>(contact) / static_cast<double>(frames) : 0;
    if (!heights.empty()) {
        std::sort(heights.begin(), heights.end());
        f.toe_median = heights[heights.size() / 2];
        f.toe_lowest = heights.front();
        f.toe_highest = heights.back();
    }
    return f;
}

double ground_speed(const Skeleton& s, const Motion& m, int begin, int end) {
    const int tx = s.find_channel(s.joint_name(rig_root_joint(s)), Channel::kTx),
              tz = s.find_channel(s.joint_name(rig_root_joint(s)), Channel::kTz);
    end = std::min(end, m.frame_count() - 1);
    if (tx < 0 || tz < 0 || begin < 0 || end <= begin) return 0;
    const double d = std::hypot(m.values(tx, end) - m.values(tx, begin),
                                m.values(tz, end) - m.values(tz, begin));
    return d * s.metres_per_unit() * m.fps / (end - begin);
}

double ground_direction(const Skeleton& s, const Motion& m, int begin, int end) {
    const int tx = s.find_channel(s.joint_name(rig_root_joint(s)), Channel::kTx),
              tz = s.find_channel(s.joint_name(rig_root_joint(s)), Channel::kTz);
    end = std::min(end, m.frame_count() - 1);
    if (tx < 0 || tz < 0 || begin < 0 || end <= begin)
        return std::numeric_limits<double>::quiet_NaN();
    const double dx = m.values(tx, end) - m.values(tx, begin),
                 dz = m.values(tz, end) - m.values(tz, begin);
    if (std::hypot(dx, dz) < 1e-9) return std::numeric_limits<double>::quiet_NaN();
    return std::atan2(dx, dz) * 180.0 / std::numbers::pi;
}

}  // namespace tdbn
