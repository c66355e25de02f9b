#include "metrics/gait_metrics.h"

#include "mocap/forward_kinematics.h"

#include <cmath>
#include <numbers>

namespace tdbn {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

int find_labelled_channel(const Skeleton& s, const std::string& label) {
    const auto dot = label.find('.');
    if (dot == std::string::npos) return -1;
    const std::string bone = label.substr(0, dot), ch = label.substr(dot + 1);
    for (Channel c : {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz})
        if (channel_name(c) == ch) return s.find_channel(bone, c);
    return -1;
}

double sample_sd(const Eigen::ArrayXd& x) {
    if (x.size() < 2) return 0.0;
    return std::sqrt((x - x.mean()).square().sum() / static_cast<double>(x.size() - 1));
}

// Mean |step change| of each recogniser channel over frames (t - window, t].
Eigen::VectorXd window_feature(const GaitRecogniser& r, const Motion& m, int t) {
    Eigen::VectorXd f(static_cast<Eigen::Index>(r.channels.size()));
    for (std::size_t k = 0; k < r.channels.size(); ++k) {
        double sum = 0;
        for (int i = t - r.window + 1; i <= t; ++i) sum += std::abs(m.values(r.channels[k], i) - m.values(r.channels[k], i - 1));
        f[static_cast<Eigen::Index>(k)] = sum / r.window;
    }
    return f;
}

}  // namespace

std::vector<std::string> table1_channels() {
    return {"root.RX", "root.RY", "root.RZ", "lhand.RX", "lhand.RZ", "rhand.RX",
            "rhand.RZ", "lfoot.RX", "lfoot.RZ", "rfoot.RX", "rfoot.RZ"};
}

Result<Smoothness> smoothness_measure(const Skeleton& s, const Motion& m, const std::vector<std::string>& channels,
                                      int begin, int end) {
    if (end < 0) end = m.frame_count();
    if (begin < 0 || end > m.frame_count() || end - begin < 3) return Error{"smoothness needs at least 3 frames"};
    Smoothness out;
    out.channels = channels;
    for (const auto& label : channels) {
        const int c = find_labelled_channel(s, label);
        if (c < 0) return Error{"no channel '" + label + "' in the skeleton"};
        const Eigen::ArrayXd x = m.values.row(c).segment(begin, end - begin).transpose().array() * kRad;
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

Result<GaitRecogniser> gait_recogniser_fit(const Skeleton& s, const std::vector<Motion>& walks,
                                           const std::vector<Motion>& runs, int window) {
    GaitRecogniser r;
    r.window = window;
    for (const char* label : {"lfemur.RX", "rfemur.RX", "ltibia.RX", "rtibia.RX", "lfoot.RX", "rfoot.RX"}) {
        const int c = find_labelled_channel(s, label);
        if (c < 0) return Error{std::string("recogniser needs channel ") + label};
        r.channels.push_back(c);
    }
    auto features = [&](const std::vector<Motion>& ms) {
        std::vector<Eigen::VectorXd> out;
        for (const Motion& m : ms)
            for (int t = window; t < m.frame_count(); ++t) out.push_back(window_feature(r, m, t));
        return out;
    };
    const auto fw = features(walks), fr = features(runs);
    if (fw.empty() || fr.empty()) return Error{"recogniser needs walk and run motions longer than its window"};
    const Eigen::Index n = static_cast<Eigen::Index>(r.channels.size());
    r.walk_centroid = Eigen::VectorXd::Zero(n);
    r.run_centroid = Eigen::VectorXd::Zero(n);
    for (const auto& f : fw) r.walk_centroid += f / static_cast<double>(fw.size());
    for (const auto& f : fr) r.run_centroid += f / static_cast<double>(fr.size());
    Eigen::VectorXd var = Eigen::VectorXd::Zero(n);
    for (const auto& f : fw) var += (f - r.walk_centroid).cwiseAbs2();
    for (const auto& f : fr) var += (f - r.run_centroid).cwiseAbs2();
    r.scale = (var / static_cast<double>(fw.size() + fr.size())).cwiseSqrt().cwiseMax(1e-9).cwiseInverse();
    return r;
}

std::vector<int> gait_recognise(const GaitRecogniser& r, const Motion& m) {
    std::vector<int> labels(static_cast<std::size_t>(m.frame_count()), -1);
    const auto value = [&m](int channel, int step) { return m.values(channel, step); };
    for (int t = r.window; t < m.frame_count(); ++t) labels[static_cast<std::size_t>(t)] = gait_recognise_at(r, value, t);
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

std::vector<Cycle> cycle_amplitudes(const Motion& m, int channel, int cycle_channel, int min_period, int begin, int end) {
    if (end < 0) end = m.frame_count();
    std::vector<int> peaks;
    for (int t = begin + 1; t + 1 < end; ++t) {
        const double v = m.values(cycle_channel, t);
        if (v < m.values(cycle_channel, t - 1) || v < m.values(cycle_channel, t + 1)) continue;
        // A peak is the largest value within half a minimum period on each side.
        bool top = true;
        for (int k = std::max(begin, t - min_period / 2); k <= std::min(end - 1, t + min_period / 2) && top; ++k)
            top = m.values(cycle_channel, k) <= v;
        if (top && (peaks.empty() || t - peaks.back() >= min_period)) peaks.push_back(t);
    }
    std::vector<Cycle> cycles;
    for (std::size_t k = 1; k < peaks.size(); ++k) {
        const auto seg = m.values.row(channel).segment(peaks[k - 1], peaks[k] - peaks[k - 1] + 1);
        cycles.push_back({peaks[k - 1], peaks[k], seg.maxCoeff() - seg.minCoeff()});
    }
    return cycles;
}

std::vector<Cycle> stride_foot_amplitudes(const Skeleton& s, const Motion& m, int begin) {
    std::vector<Cycle> out;
    for (const auto& [foot, femur] : {std::pair{"lfoot", "lfemur"}, std::pair{"rfoot", "rfemur"}}) {
        const int f = s.find_channel(foot, Channel::kRx), h = s.find_channel(femur, Channel::kRx);
        if (f < 0 || h < 0) return {};
        const auto a = cycle_amplitudes(m, f, h, 20, begin);
        out.insert(out.end(), a.begin(), a.end());
    }
    return out;
}

Stability stability_measure(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& commands,
                            double reference, int begin, int settle) {
    // Steps since the last command change, per step.
    std::vector<int> since(commands.size(), 1 << 30);
    for (std::size_t t = 1; t < commands.size(); ++t)
        since[t] = commands[t] != commands[t - 1] ? 0 : (since[t - 1] == (1 << 30) ? since[t - 1] : since[t - 1] + 1);
    Stability st;
    st.min = st.settled_min = 1e300;
    int within = 0, settled_within = 0;
    for (const Cycle& c : stride_foot_amplitudes(skeleton, motion, begin)) {
        const double q = c.amplitude / reference;
        const bool ok = q >= 0.5 && q <= 1.5;
        ++st.strides;
        within += ok;
        st.min = std::min(st.min, q);
        st.max = std::max(st.max, q);
        if (static_cast<std::size_t>(c.begin) < since.size() && since[static_cast<std::size_t>(c.begin)] >= settle) {
            ++st.settled;
            settled_within += ok;
            st.settled_min = std::min(st.settled_min, q);
            st.settled_max = std::max(st.settled_max, q);
        }
    }
    if (st.strides == 0) st.min = 0;
    if (st.settled == 0) st.settled_min = 0;
    st.within = st.strides ? static_cast<double>(within) / st.strides : 0;
    st.settled_within = st.settled ? static_cast<double>(settled_within) / st.settled : 0;
    return st;
}

FootSkating foot_skating(const Skeleton& s, const Motion& motion, bool in_place, double contact_height) {
    Motion m = motion;
    if (in_place)
        for (const Channel c : {Channel::kTx, Channel::kTz})
            if (const int k = s.find_channel("root", c); k >= 0 && m.frame_count() > 0) m.values.row(k).setConstant(m.values(k, 0));
    const Eigen::MatrixXd p = fk_motion_points(s, m);
    double sum = 0;
    long contact = 0, frames = 0;
    for (const char* toe : {"ltoes", "rtoes"}) {
        const int j = s.find_joint(toe);
        if (j < 0 || m.frame_count() < 2) continue;
        // Lowest height within a second either way: the ground level for this toe at this time,
        // which a change of gait (the body dips when running) does not shift.
        const int n = m.frame_count(), w = std::max(1, static_cast<int>(std::lround(m.fps)));
        std::vector<double> lowest(static_cast<std::size_t>(n));
        for (int t = 0; t < n; ++t)
            lowest[static_cast<std::size_t>(t)] = p.row(3 * j + 1).segment(std::max(0, t - w), std::min(n, t + w + 1) - std::max(0, t - w)).minCoeff();
        const auto up = [&](int t) { return p(3 * j + 1, t) > lowest[static_cast<std::size_t>(t)] + contact_height; };
        for (int t = 1; t < n; ++t) {
            ++frames;
            if (up(t) || up(t - 1)) continue;
            ++contact;
            sum += std::hypot(p(3 * j, t) - p(3 * j, t - 1), p(3 * j + 2, t) - p(3 * j + 2, t - 1)) * m.fps;
        }
    }
    FootSkating f;
    f.speed = contact ? sum / static_cast<double>(contact) : 0;
    f.contact_fraction = frames ? static_cast<double>(contact) / static_cast<double>(frames) : 0;
    return f;
}

double ground_speed(const Skeleton& s, const Motion& m, int begin, int end) {
    const int tx = s.find_channel(s.joint_name(0), Channel::kTx), tz = s.find_channel(s.joint_name(0), Channel::kTz);
    end = std::min(end, m.frame_count() - 1);
    if (tx < 0 || tz < 0 || begin < 0 || end <= begin) return 0;
    const double d = std::hypot(m.values(tx, end) - m.values(tx, begin), m.values(tz, end) - m.values(tz, begin));
    return d * s.metres_per_unit() * m.fps / (end - begin);
}

double heldout_prediction_error(const GaitModel& model, const std::vector<Motion>& motions,
                                const std::vector<double>& labels) {
    std::vector<LabelledSequence> seqs;
    for (std::size_t i = 0; i < motions.size(); ++i) {
        const Motion& m = motions[i];
        const Mat z = model.normaliser.encode(features_from_motion(model.layout, m)).cast<Real>();
        seqs.push_back({tdbn_encode(model.network, z, model.network.feature_temperature), static_cast<Real>(labels[i])});
    }
    const TopLayer& top = model.network.top;
    WindowBatch batch;
    window_fill(seqs, top.history, top.frame_step, window_all(seqs, top.history, top.frame_step), batch);
    return top_layer_evaluate(model.network.top, batch, model.config.generation.temperature, SesmTerms{}).recon_error;
}

}  // namespace tdbn
