#include "metrics/gait_recogniser.h"

namespace tdbn {
namespace {

// Mean |step change| of each recogniser channel over frames (t - window, t].
Eigen::VectorXd window_feature(const GaitRecogniser& r, const Motion& m, int t) {
    Eigen::VectorXd f(static_cast<Eigen::Index>(r.channels.size()));
    for (std::size_t k = 0; k < r.channels.size(); ++k) {
        double sum = 0;
        for (int i = t - r.window + 1; i <= t; ++i)
            sum += std::abs(m.values(r.channels[k], i) - m.values(r.channels[k], i - 1));
        f[static_cast<Eigen::Index>(k)] = sum / r.window;
    }
    return f;
}

}  // namespace

std::vector<std::string> recogniser_channels_default(const Skeleton& s) {
    std::vector<std::string> out;
    for (Role r : {Role::kLeftHip, Role::kLeftKnee, Role::kLeftAnkle})
        for (int side = 0; side < 2; ++side) {
            const int c = rig_flexion_channel(s, s.rig().joint(sided(r, side)));
            out.push_back(c < 0 ? std::string() : s.channel_label(c));
        }
    return out;
}

Result<GaitRecogniser> gait_recogniser_fit(const Skeleton& s,
                                           const std::vector<std::vector<Motion>>& per_gait,
                                           int window, const std::vector<std::string>& chosen,
                                           const std::vector<std::string>& gait_names) {
    const std::vector<std::string> channels =
        chosen.empty() ? recogniser_channels_default(s) : chosen;
    if (auto st = rig_require(s,
                              {Role::kLeftHip, Role::kRightHip, Role::kLeftKnee, Role::kRightKnee,
                               Role::kLeftAnkle, Role::kRightAnkle},
                              "the gait recogniser");
        chosen.empty() && !st)
        return st.error();
    GaitRecogniser r;
    if (window < 1) return Error{"recogniser window must be at least one step"};
    if (per_gait.size() < 2) return Error{"recogniser needs clips of at least two gaits"};
    r.window = window;
    for (const std::string& label : channels) {
        const int c = s.find_channel(label);
        if (c < 0)
            return Error{"the gait recogniser needs channel " + label + ", which skeleton '" +
                         s.name() + "' lacks"};
        r.channels.push_back(c);
    }
    const Eigen::Index n = static_cast<Eigen::Index>(r.channels.size());
    std::vector<std::vector<Eigen::VectorXd>> features(per_gait.size());
    for (std::size_t g = 0; g < per_gait.size(); ++g) {
        for (const Motion& m : per_gait[g])
            for (int t = window; t < m.frame_count(); ++t)
                features[g].push_back(window_feature(r, m, t));
        if (features[g].empty())
            return Error{"the gait recogniser needs a clip of gait " +
                         (g < gait_names.size() ? "'" + gait_names[g] + "'" : std::to_string(g)) +
                         " longer than its window (" + std::to_string(window) + " steps)"};
    }
    Eigen::VectorXd var = Eigen::VectorXd::Zero(n);
    std::size_t total = 0;
    for (const auto& fs : features) {
        Eigen::VectorXd centre = Eigen::VectorXd::Zero(n);
        for (const auto& f : fs) centre += f / static_cast<double>(fs.size());
        for (const auto& f : fs) var += (f - centre).cwiseAbs2();
        total += fs.size();
        r.centroids.push_back(centre);
    }
    r.scale = (var / static_cast<double>(total)).cwiseSqrt().cwiseMax(1e-9).cwiseInverse();
    return r;
}

std::vector<int> gait_recognise(const GaitRecogniser& r, const Motion& m) {
    std::vector<int> labels(static_cast<std::size_t>(m.frame_count()), -1);
    const auto value = [&m](int channel, int step) { return m.values(channel, step); };
    for (int t = r.window; t < m.frame_count(); ++t)
        labels[static_cast<std::size_t>(t)] = gait_recognise_at(r, value, t);
    return labels;
}

int responsiveness_steps(const std::vector<int>& labels, int from, int target, int hold) {
    int run = 0;
    for (int t = from; t < static_cast<int>(labels.size()); ++t) {
        run = labels[static_cast<std::size_t>(t)] == target ? run + 1 : 0;
        if (run == hold) return t - hold + 1 - from;
    }
    return -1;
}

}  // namespace tdbn
