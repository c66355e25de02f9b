#include "mocap/forward_kinematics.h"

#include <cassert>

namespace tdbn {

Mat3 joint_rotation(const Skeleton& s, int j, std::span<const double> frame) {
    Mat3 m = Mat3::Identity();
    const int begin = s.channel_begin(j), end = s.channel_begin(j + 1);
    const bool first_applied_first = s.convention() == EulerConvention::kFirstAppliedFirst;
    for (int c = begin; c < end; ++c) {
        const Channel ch = s.channel(c);
        if (!channel_is_rotation(ch)) continue;
        const Mat3 r = axis_rotation(channel_axis(ch), frame[c]);
        m = first_applied_first ? Mat3(r * m) : Mat3(m * r);
    }
    return m;
}

void fk_pose(const Skeleton& s, std::span<const double> frame, std::span<Vec3> positions,
             std::span<Mat3> rotations) {
    assert(static_cast<int>(frame.size()) >= s.channel_count());
    assert(static_cast<int>(positions.size()) >= s.joint_count());
    assert(static_cast<int>(rotations.size()) >= s.joint_count());
    const double unit = s.metres_per_unit();
    for (int j = 0; j < s.joint_count(); ++j) {
        const int begin = s.channel_begin(j), end = s.channel_begin(j + 1);
        Vec3 local = s.offset(j);
        for (int c = begin; c < end; ++c) {
            const Channel ch = s.channel(c);
            if (!channel_is_rotation(ch)) local[channel_axis(ch)] = frame[c];
        }
        const Mat3& axis = s.axis(j);
        const Mat3 m = joint_rotation(s, j, frame);
        const Mat3 local_rot = axis * m * axis.transpose();
        const int p = s.parent(j);
        if (p < 0) {
            positions[j] = local * unit;
            rotations[j] = local_rot;
        } else {
            positions[j] = positions[p] + rotations[p] * (local * unit);
            rotations[j] = rotations[p] * local_rot;
        }
    }
}

int end_site_count(const Skeleton& s) {
    int n = 0;
    for (int j = 0; j < s.joint_count(); ++j) n += s.has_end_site(j) ? 1 : 0;
    return n;
}

void fk_end_sites(const Skeleton& s, std::span<const Vec3> positions,
                  std::span<const Mat3> rotations, std::span<Vec3> out) {
    int k = 0;
    const double unit = s.metres_per_unit();
    for (int j = 0; j < s.joint_count(); ++j)
        if (s.has_end_site(j)) out[k++] = positions[j] + rotations[j] * (s.end_site(j) * unit);
}

Eigen::MatrixXd fk_motion_points(const Skeleton& s, const Motion& motion) {
    const int nj = s.joint_count(), ne = end_site_count(s);
    Eigen::MatrixXd out(3 * (nj + ne), motion.frame_count());
    std::vector<Vec3> pos(nj), ends(ne);
    std::vector<Mat3> rot(nj);
    for (int f = 0; f < motion.frame_count(); ++f) {
        fk_pose(s, motion.frame(f), pos, rot);
        fk_end_sites(s, pos, rot, ends);
        for (int j = 0; j < nj; ++j) out.block<3, 1>(3 * j, f) = pos[j];
        for (int e = 0; e < ne; ++e) out.block<3, 1>(3 * (nj + e), f) = ends[e];
    }
    return out;
}

std::vector<double> rest_frame(const Skeleton& s) {
    std::vector<double> frame(static_cast<std::size_t>(s.channel_count()), 0.0);
    for (int c = 0; c < s.channel_count(); ++c)
        if (!channel_is_rotation(s.channel(c)))
            frame[static_cast<std::size_t>(c)] =
                s.offset(s.channel_joint(c))[channel_axis(s.channel(c))];
    return frame;
}

}  // namespace tdbn
