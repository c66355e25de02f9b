#include "metrics/smoothness.h"

#include <cmath>
#include <numbers>

namespace tdbn {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

double sample_sd(const Eigen::ArrayXd& x) {
    if (x.size() < 2) return 0.0;
    return std::sqrt((x - x.mean()).square().sum() / static_cast<double>(x.size() - 1));
}

}  // namespace

std::vector<std::string> table1_channels(const Skeleton& s) {
    std::vector<std::string> out;
    for (Role r : {Role::kPelvis, Role::kLeftWrist, Role::kRightWrist, Role::kLeftAnkle,
                   Role::kRightAnkle}) {
        const int j = s.rig().joint(r);
        if (j < 0) continue;
        for (int c = s.channel_begin(j); c < s.channel_begin(j + 1); ++c)
            if (channel_is_rotation(s.channel(c))) out.push_back(s.channel_label(c));
    }
    return out;
}

Result<Smoothness> smoothness_measure(const Skeleton& s, const Motion& m,
                                      const std::vector<std::string>& channels, int begin,
                                      int end) {
    if (end < 0) end = m.frame_count();
    if (begin < 0 || end > m.frame_count() || end - begin < 3)
        return Error{"smoothness needs at least 3 frames"};
    Smoothness out;
    out.channels = channels;
    for (const auto& label : channels) {
        const int c = s.find_channel(label);
        if (c < 0) return Error{"no channel '" + label + "' in the skeleton"};
        const Eigen::ArrayXd x =
            m.values.row(c).segment(begin, end - begin).transpose().array() * kRad;
        const Eigen::ArrayXd d = x.tail(x.size() - 1) - x.head(x.size() - 1);
        out.step_change_sd.push_back(sample_sd(d));
        out.angle_sd.push_back(sample_sd(x));
    }
    for (std::size_t k = 0; k < channels.size(); ++k) {
        out.mean_step_change_sd += out.step_change_sd[k] / static_cast<double>(channels.size());
        out.mean_angle_sd += out.angle_sd[k] / static_cast<double>(channels.size());
    }
    return out;
}

Smoothness smoothness_mean(const std::vector<Smoothness>& all) {
    Smoothness out;
    if (all.empty()) return out;
    out = all.front();
    for (std::size_t i = 1; i < all.size(); ++i) {
        for (std::size_t k = 0; k < out.channels.size(); ++k) {
            out.step_change_sd[k] += all[i].step_change_sd[k];
            out.angle_sd[k] += all[i].angle_sd[k];
        }
        out.mean_step_change_sd += all[i].mean_step_change_sd;
        out.mean_angle_sd += all[i].mean_angle_sd;
    }
    const double n = static_cast<double>(all.size());
    for (double& v : out.step_change_sd) v /= n;
    for (double& v : out.angle_sd) v /= n;
    out.mean_step_change_sd /= n;
    out.mean_angle_sd /= n;
    return out;
}

}  // namespace tdbn
