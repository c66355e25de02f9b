#include "features/pose_features.h"

#include <algorithm>
#include <set>

namespace tdbn {

std::vector<BodyPart> body_parts_reference() {
    return {
        {"trunk", {"root", "lowerback", "upperback", "thorax", "lowerneck", "upperneck", "head"}},
        {"right_arm",
         {"rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rfingers", "rthumb"}},
        {"left_arm", {"lclavicle", "lhumerus", "lradius", "lwrist", "lhand", "lfingers", "lthumb"}},
        {"right_leg", {"rfemur", "rtibia", "rfoot", "rtoes"}},
        {"left_leg", {"lfemur", "ltibia", "lfoot", "ltoes"}},
    };
}

Result<FeatureLayout> feature_layout_build(const Skeleton& s, const std::vector<BodyPart>& parts,
                                           bool root_motion, int span) {
    FeatureLayout out;
    out.root_motion_span = std::max(1, span);
    if (root_motion) {
        auto root = root_channels_find(s);
        if (!root) return root.error();
        out.root = root.value();
    }
    std::set<std::string> used;
    if (parts.empty()) return Error{"no body parts defined"};
    for (const BodyPart& part : parts) {
        int count = 0;
        for (const std::string& bone : part.bones) {
            const int j = s.find_joint(bone);
            if (j < 0)
                return Error{"body part '" + part.name + "': bone '" + bone +
                             "' is not in the skeleton"};
            if (!used.insert(bone).second)
                return Error{"bone '" + bone + "' is listed in two body parts"};
            for (int c = s.channel_begin(j); c < s.channel_begin(j + 1); ++c) {
                if (j == 0 && !channel_is_rotation(s.channel(c))) continue;
                out.channel.push_back(c);
                ++count;
            }
        }
        const bool holds_root =
            std::find(part.bones.begin(), part.bones.end(), s.joint_name(0)) != part.bones.end();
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
        return Error{"root motion is on, but no body part lists the root bone '" + s.joint_name(0) +
                     "'"};
    return out;
}

std::string feature_label(const Skeleton& s, const FeatureLayout& l, int k) {
    if (l.channel[k] != kRootMotionFeature) return s.channel_label(l.channel[k]);
    static const char* kNames[kRootMotionChannels] = {"forward_speed", "lateral_speed",
                                                      "heading_rate", "height"};
    return s.joint_name(0) + "." + kNames[k - l.root_motion_begin];
}

Eigen::MatrixXd features_from_motion(const FeatureLayout& l, const Motion& m) {
    Eigen::MatrixXd f(l.feature_count(), m.frame_count());
    for (int k = 0; k < l.feature_count(); ++k)
        if (l.channel[k] != kRootMotionFeature) f.row(k) = m.values.row(l.channel[k]);
    if (l.has_root_motion())
        f.middleRows(l.root_motion_begin, kRootMotionChannels) =
            root_motion_from_motion(l.root, m, l.root_motion_span);
    return f;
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
