#include "features/pose_features.h"

#include <set>

namespace tdbn {

std::vector<BodyPart> body_parts_reference() {
    return {
        {"trunk", {"root", "lowerback", "upperback", "thorax", "lowerneck", "upperneck", "head"}},
        {"right_arm", {"rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rfingers", "rthumb"}},
        {"left_arm", {"lclavicle", "lhumerus", "lradius", "lwrist", "lhand", "lfingers", "lthumb"}},
        {"right_leg", {"rfemur", "rtibia", "rfoot", "rtoes"}},
        {"left_leg", {"lfemur", "ltibia", "lfoot", "ltoes"}},
    };
}

Result<FeatureLayout> feature_layout_build(const Skeleton& s, const std::vector<BodyPart>& parts) {
    FeatureLayout out;
    std::set<std::string> used;
    if (parts.empty()) return Error{"no body parts defined"};
    for (const BodyPart& part : parts) {
        int count = 0;
        for (const std::string& bone : part.bones) {
            const int j = s.find_joint(bone);
            if (j < 0) return Error{"body part '" + part.name + "': bone '" + bone + "' is not in the skeleton"};
            if (!used.insert(bone).second) return Error{"bone '" + bone + "' is listed in two body parts"};
            for (int c = s.channel_begin(j); c < s.channel_begin(j + 1); ++c) {
                if (j == 0 && !channel_is_rotation(s.channel(c))) continue;
                out.channel.push_back(c);
                ++count;
            }
        }
        if (count == 0) return Error{"body part '" + part.name + "' has no DOFs"};
        out.part_sizes.push_back(count);
        out.part_names.push_back(part.name);
    }
    return out;
}

Eigen::MatrixXd features_from_motion(const FeatureLayout& l, const Motion& m) {
    Eigen::MatrixXd f(l.feature_count(), m.frame_count());
    for (int k = 0; k < l.feature_count(); ++k) f.row(k) = m.values.row(l.channel[k]);
    return f;
}

Motion motion_from_features(const FeatureLayout& l, const Eigen::MatrixXd& features, const Eigen::VectorXd& fill,
                            double fps) {
    Motion m;
    m.fps = fps;
    m.values = fill.replicate(1, features.cols());
    for (int k = 0; k < l.feature_count(); ++k) m.values.row(l.channel[k]) = features.row(k);
    return m;
}

Eigen::MatrixXd Normaliser::encode(const Eigen::MatrixXd& raw) const {
    Eigen::MatrixXd z(raw.rows(), raw.cols());
    for (Eigen::Index k = 0; k < raw.rows(); ++k) {
        if (is_constant(static_cast<int>(k))) z.row(k).setZero();
        else z.row(k) = (raw.row(k).array() - mean[k]) / sd[k];
    }
    return z;
}

Eigen::MatrixXd Normaliser::decode(const Eigen::MatrixXd& z) const {
    Eigen::MatrixXd raw(z.rows(), z.cols());
    for (Eigen::Index k = 0; k < z.rows(); ++k) {
        if (is_constant(static_cast<int>(k))) raw.row(k).setConstant(mean[k]);
        else raw.row(k) = z.row(k).array() * sd[k] + mean[k];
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
