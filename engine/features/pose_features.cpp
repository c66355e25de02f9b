#include "features/pose_features.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <set>

#include "core/parallel.h"

namespace tdbn {

namespace {

bool is_below(const Skeleton& s, int ancestor, int j) {
    for (; j >= 0; j = s.parent(j))
        if (j == ancestor) return true;
    return false;
}

// Joint j's rotation channels, outermost first, and their axes; the number it has.
int rotation_channels(const Skeleton& s, int j, std::array<int, 3>& channel,
                      std::array<int, 3>& axes) {
    std::array<int, 3> listed{};
    int count = 0;
    for (int c = s.channel_begin(j); c < s.channel_begin(j + 1); ++c)
        if (channel_is_rotation(s.channel(c)) && count++ < 3) listed[count - 1] = c;
    if (count != 3) return count;
    // Acclaim: the first listed rotation is applied first (innermost); BVH: it is outermost.
    const bool reverse = s.convention() == EulerConvention::kFirstAppliedFirst;
    for (int k = 0; k < 3; ++k) {
        channel[k] = listed[reverse ? 2 - k : k];
        axes[k] = channel_axis(s.channel(channel[k]));
    }
    return count;
}

// The rotation a relative joint's channels give in `frame`, its heading removed for the root.
Mat3 joint_rotation(const FeatureLayout& l, const RelativeJoint& r, std::span<const double> frame) {
    const Vec3 angles(frame[r.channel[0]], frame[r.channel[1]], frame[r.channel[2]]);
    const Mat3 m = euler_to_matrix(r.axes, angles);
    if (!r.heading_free) return m;
    const Mat3& c = l.root.axis;
    return c.transpose() * axis_rotation(1, -root_heading(l.root, frame)) * c * m;
}

}  // namespace

Result<std::vector<BodyPart>> body_parts_from_rig(const Skeleton& s) {
    if (auto st = rig_require(s,
                              {Role::kPelvis, Role::kChest, Role::kLeftShoulder,
                               Role::kRightShoulder, Role::kLeftHip, Role::kRightHip},
                              "the body parts");
        !st)
        return st.error();
    const Rig& rig = s.rig();
    // part[j]: 0 trunk, 1 right arm, 2 left arm, 3 right leg, 4 left leg.
    std::vector<int> part(static_cast<std::size_t>(s.joint_count()), 0);
    for (int side = 0; side < 2; ++side) {
        const int arm = 2 - side, leg = 4 - side;
        const int shoulder = rig.joint(sided(Role::kLeftShoulder, side)),
                  hip = rig.joint(sided(Role::kLeftHip, side));
        const std::vector<int> clavicle = rig_chain(s, rig.joint(Role::kChest), shoulder);
        if (clavicle.empty())
            return Error{"skeleton '" + s.name() + "': the chest (" +
                         s.joint_name(rig.joint(Role::kChest)) + ") is not above the " +
                         std::string(role_name(sided(Role::kLeftShoulder, side))) + " (" +
                         s.joint_name(shoulder) + ")"};
        for (std::size_t k = 1; k < clavicle.size(); ++k)
            part[static_cast<std::size_t>(clavicle[k])] = arm;
        for (int j = 0; j < s.joint_count(); ++j) {
            if (is_below(s, shoulder, j)) part[static_cast<std::size_t>(j)] = arm;
            if (is_below(s, hip, j)) part[static_cast<std::size_t>(j)] = leg;
        }
    }
    part[static_cast<std::size_t>(rig.joint(Role::kPelvis))] = 0;
    std::vector<BodyPart> out = {
        {"trunk", {}}, {"right_arm", {}}, {"left_arm", {}}, {"right_leg", {}}, {"left_leg", {}}};
    const int root = rig_root_joint(s);
    for (int j = 0; j < s.joint_count(); ++j)
        if (s.joint_channel_count(j) > 0 && (j == root || !is_below(s, j, root)))
            out[static_cast<std::size_t>(part[static_cast<std::size_t>(j)])].bones.push_back(
                s.joint_name(j));
    return out;
}

Result<std::vector<BodyPart>> body_parts_resolve(const Skeleton& s,
                                                 const std::vector<BodyPart>& configured) {
    if (!configured.empty()) return configured;
    return body_parts_from_rig(s);
}

Result<FeatureLayout> feature_layout_build(const Skeleton& s,
                                           const std::vector<BodyPart>& configured,
                                           bool root_motion, int span, AngleEncoding angles) {
    auto resolved = body_parts_resolve(s, configured);
    if (!resolved) return resolved.error();
    const std::vector<BodyPart>& parts = resolved.value();
    FeatureLayout out;
    out.root_motion_span = std::max(1, span);
    out.angles = angles == AngleEncoding::kRelative ? angles : AngleEncoding::kEuler;
    const int root_joint = rig_root_joint(s);
    auto root = root_channels_find(s);
    if (root_motion && !root) return root.error();
    if (root) out.root = root.value();
    std::set<std::string> used;
    for (const BodyPart& part : parts) {
        int count = 0;
        for (const std::string& bone : part.bones) {
            const int j = s.find_joint(bone);
            if (j < 0)
                return Error{"body part '" + part.name + "': bone '" + bone +
                             "' is not in the skeleton"};
            if (!used.insert(bone).second)
                return Error{"bone '" + bone + "' is listed in two body parts"};
            RelativeJoint rel;
            rel.joint = j;
            const bool three = rotation_channels(s, j, rel.channel, rel.axes) == 3;
            for (int c = s.channel_begin(j); c < s.channel_begin(j + 1); ++c) {
                if (!channel_is_rotation(s.channel(c))) continue;
                for (int k = 0; k < 3; ++k)
                    if (rel.channel[k] == c) rel.feature[k] = static_cast<int>(out.channel.size());
                out.channel.push_back(c);
                ++count;
            }
            if (out.angles == AngleEncoding::kRelative && three) {
                rel.heading_free = j == root_joint && root.ok();
                out.relative.push_back(rel);
            }
        }
        const bool holds_root = std::find(part.bones.begin(), part.bones.end(),
                                          s.joint_name(root_joint)) != part.bones.end();
        if (root_motion && holds_root) {
            out.root_motion_begin = static_cast<int>(out.channel.size());
            out.channel.insert(out.channel.end(), kRootMotionChannels, kRootMotionFeature);
            count += kRootMotionChannels;
        }
        if (count == 0) return Error{"body part '" + part.name + "' has no DOFs"};
        out.part_sizes.push_back(count);
        out.part_names.push_back(part.name);
    }
    if (root_motion && !out.has_root_motion())
        return Error{"root motion is on, but no body part lists the root bone '" +
                     s.joint_name(root_joint) + "'"};
    return out;
}

std::string feature_label(const Skeleton& s, const FeatureLayout& l, int k) {
    if (l.channel[k] != kRootMotionFeature) return s.channel_label(l.channel[k]);
    static const char* kNames[kRootMotionChannels] = {"forward_speed", "lateral_speed",
                                                      "heading_rate", "height"};
    return s.joint_name(rig_root_joint(s)) + "." + kNames[k - l.root_motion_begin];
}

Eigen::MatrixXd features_from_motion(const FeatureLayout& l, const Motion& m) {
    Eigen::MatrixXd f(l.feature_count(), m.frame_count());
    for (int k = 0; k < l.feature_count(); ++k)
        if (l.channel[k] != kRootMotionFeature) f.row(k) = m.values.row(l.channel[k]);
    if (l.has_root_motion())
        f.middleRows(l.root_motion_begin, kRootMotionChannels) =
            root_motion_from_motion(l.root, m, l.root_motion_span);
    for (const RelativeJoint& r : l.relative)
        for (int t = 0; t < m.frame_count(); ++t) {
            const Mat3 relative = r.reference.transpose() * joint_rotation(l, r, m.frame(t));
            const Vec3 angles = euler_from_matrix(r.axes, relative);
            for (int k = 0; k < 3; ++k) f(r.feature[k], t) = angles[k];
        }
    return f;
}

void relative_references_fit(const FeatureLayout& l, const std::vector<Motion>& motions,
                             Eigen::VectorXd& frame, int threads) {
    parallel_for(static_cast<int>(l.relative.size()), threads, [&](int joint) {
        const RelativeJoint& r = l.relative[static_cast<std::size_t>(joint)];
        Mat3 sum = Mat3::Zero();
        for (const Motion& m : motions)
            for (int t = 0; t < m.frame_count(); ++t) sum += joint_rotation(l, r, m.frame(t));
        // The rotation nearest the mean matrix: U V^T, with a reflection turned into a rotation.
        const Eigen::JacobiSVD<Mat3> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Mat3 u = svd.matrixU();
        if ((u * svd.matrixV().transpose()).determinant() < 0) u.col(2) *= -1;
        const Vec3 angles = euler_from_matrix(r.axes, u * svd.matrixV().transpose());
        for (int k = 0; k < 3; ++k) frame[r.channel[k]] = angles[k];  // this joint's own channels
    });
}

void relative_references_set(FeatureLayout& l, std::span<const double> frame) {
    for (RelativeJoint& r : l.relative) {
        r.reference_angles = Vec3(frame[r.channel[0]], frame[r.channel[1]], frame[r.channel[2]]);
        r.reference = euler_to_matrix(r.axes, r.reference_angles);
    }
}

void relative_angles_to_channels(const FeatureLayout& l, std::span<double> frame) {
    for (const RelativeJoint& r : l.relative) {
        const Vec3 relative(frame[r.channel[0]], frame[r.channel[1]], frame[r.channel[2]]);
        const Mat3 m = r.reference * euler_to_matrix(r.axes, relative);
        const Vec3 angles = euler_nearest(euler_from_matrix(r.axes, m), r.reference_angles);
        for (int k = 0; k < 3; ++k) frame[r.channel[k]] = angles[k];
    }
}

std::string_view angle_encoding_name(AngleEncoding e) {
    switch (e) {
        case AngleEncoding::kEuler:
            return "euler";
        case AngleEncoding::kRelative:
            return "relative";
        default:
            return "auto";
    }
}

std::optional<AngleEncoding> angle_encoding_parse(std::string_view name) {
    for (AngleEncoding e : {AngleEncoding::kAuto, AngleEncoding::kEuler, AngleEncoding::kRelative})
        if (name == angle_encoding_name(e)) return e;
    return std::nullopt;
}

AngleEncoding angle_encoding_resolve(AngleEncoding configured, const Skeleton& s) {
    if (configured != AngleEncoding::kAuto) return configured;
    return s.convention() == EulerConvention::kFirstOutermost ? AngleEncoding::kRelative
                                                              : AngleEncoding::kEuler;
}

Eigen::MatrixXd Normaliser::encode(const Eigen::MatrixXd& raw) const {
    Eigen::MatrixXd z(raw.rows(), raw.cols());
    for (Eigen::Index k = 0; k < raw.rows(); ++k) {
        if (is_constant(static_cast<int>(k)))
            z.row(k).setZero();
        else
            z.row(k) = (raw.row(k).array() - mean[k]) / sd[k];
    }
    return z;
}

Eigen::MatrixXd Normaliser::decode(const Eigen::MatrixXd& z) const {
    Eigen::MatrixXd raw(z.rows(), z.cols());
    for (Eigen::Index k = 0; k < z.rows(); ++k) {
        if (is_constant(static_cast<int>(k)))
            raw.row(k).setConstant(mean[k]);
        else
            raw.row(k) = z.row(k).array() * sd[k] + mean[k];
    }
    return raw;
}

Normaliser normaliser_fit(const std::vector<Eigen::MatrixXd>& sets, double guard) {
    Normaliser n;
    n.guard = guard;
    const Eigen::Index rows = sets.empty() ? 0 : sets.front().rows();
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(rows);
    double count = 0;
    for (const auto& s : sets) {
        sum += s.rowwise().sum();
        count += static_cast<double>(s.cols());
    }
    n.mean = sum / std::max(count, 1.0);
    Eigen::VectorXd sq = Eigen::VectorXd::Zero(rows);
    for (const auto& s : sets) sq += (s.colwise() - n.mean).rowwise().squaredNorm();
    n.sd = (sq / std::max(count - 1.0, 1.0)).cwiseSqrt();
    return n;
}

}  // namespace tdbn
