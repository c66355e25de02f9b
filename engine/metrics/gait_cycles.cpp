#include "metrics/gait_cycles.h"

#include <algorithm>
#include <cmath>

namespace tdbn {
namespace {

// First autocorrelation peak past the first zero crossing, with at least 12 frames (and a third
// of the clip) overlapping; -1 if none.
double autocorrelation_period(const Eigen::VectorXd& signal) {
    const Eigen::VectorXd x = signal.array() - signal.mean();
    const int n = static_cast<int>(x.size());
    const int lags = n - std::max(12, n / 3);
    if (lags < 3) return -1;
    std::vector<double> r(static_cast<std::size_t>(lags));
    for (int lag = 0; lag < lags; ++lag)
        r[static_cast<std::size_t>(lag)] = x.head(n - lag).dot(x.tail(n - lag)) / (n - lag);
    int lag = 1;
    while (lag < lags && r[static_cast<std::size_t>(lag)] > 0) ++lag;
    for (int k = std::max(lag, 1); k + 1 < lags; ++k) {
        const double a = r[static_cast<std::size_t>(k - 1)], b = r[static_cast<std::size_t>(k)],
                     c = r[static_cast<std::size_t>(k + 1)];
        if (b > a && b >= c) {
            const double curvature = a - 2 * b + c;
            return k + (curvature < 0 ? 0.5 * (a - c) / curvature : 0.0);
        }
    }
    return -1;
}

// Row `c` of `m` with each value moved by whole turns to within 180 degrees of the one before:
// an Euler angle that swings about +-180 (Bandai's hips) jumps by 360 degrees as it wraps, which
// the autocorrelation would read as a cycle of its own.
Eigen::VectorXd unwrapped_degrees(const Motion& m, int c) {
    Eigen::VectorXd x = m.values.row(c).transpose();
    for (Eigen::Index t = 1; t < x.size(); ++t)
        x[t] -= 360.0 * std::round((x[t] - x[t - 1]) / 360.0);
    return x;
}

}  // namespace

double stride_period_steps(const Skeleton& s, const Motion& m) {
    double sum = 0;
    int n = 0;
    for (int side = 0; side < 2; ++side) {
        const int c = rig_flexion_channel(s, s.rig().joint(sided(Role::kLeftHip, side)));
        if (c < 0) return -1;
        const Eigen::VectorXd flexion = unwrapped_degrees(m, c);
        if (flexion.size() == 0 || flexion.maxCoeff() - flexion.minCoeff() < kMinStrideSwingDegrees)
            continue;
        const double p = autocorrelation_period(flexion);
        if (p > 0) sum += p, ++n;
    }
    return n ? sum / n : -1;
}

CadenceRules cadence_rules(const std::vector<double>& periods) {
    CadenceRules r;
    double fastest = 1e300, slowest = 0;
    for (double p : periods)
        if (p > 0) fastest = std::min(fastest, p), slowest = std::max(slowest, p);
    if (slowest == 0) return r;  // no cadence measured: subject 35's values
    r.recogniser_window = static_cast<int>(std::ceil(1.05 * fastest));
    r.settle_steps = static_cast<int>(std::lround(slowest));
    r.min_stride_steps = std::max(2, static_cast<int>(std::lround(2.0 / 3.0 * fastest)));
    return r;
}

std::vector<Cycle> cycle_amplitudes(const Motion& m, int channel, int cycle_channel, int min_period,
                                    int begin, int end) {
    if (end < 0) end = m.frame_count();
    std::vector<int> peaks;
    for (int t = begin + 1; t + 1 < end; ++t) {
        const double v = m.values(cycle_channel, t);
        if (v < m.values(cycle_channel, t - 1) || v < m.values(cycle_channel, t + 1)) continue;
        // A peak is the largest value within half a minimum period on each side.
        bool top = true;
        for (int k = std::max(begin, t - min_period / 2);
             k <= std::min(end - 1, t + min_period / 2) && top; ++k)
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

std::vector<Cycle> stride_foot_amplitudes(const Skeleton& s, const Motion& m, int begin,
                                          int min_period) {
    std::vector<Cycle> out;
    for (int side = 0; side < 2; ++side) {
        const int f = rig_flexion_channel(s, s.rig().joint(sided(Role::kLeftAnkle, side))),
                  h = rig_flexion_channel(s, s.rig().joint(sided(Role::kLeftHip, side)));
        if (f < 0 || h < 0) return {};
        const auto a = cycle_amplitudes(m, f, h, min_period, begin);
        out.insert(out.end(), a.begin(), a.end());
    }
    return out;
}

Stability stability_measure(const Skeleton& skeleton, const Motion& motion,
                            const std::vector<GaitCommand>& commands, double reference,
                            const CadenceRules& rules, int begin) {
    // Steps since the last command change, per step.
    constexpr int kNever = 1 << 30;
    std::vector<int> since(commands.size(), kNever);
    for (std::size_t t = 1; t < commands.size(); ++t)
        since[t] = !(commands[t] == commands[t - 1])
                       ? 0
                       : (since[t - 1] == kNever ? kNever : since[t - 1] + 1);
    Stability st;
    st.min = st.settled_min = 1e300;
    int within = 0, settled_within = 0;
    for (const Cycle& c : stride_foot_amplitudes(skeleton, motion, begin, rules.min_stride_steps)) {
        const double q = c.amplitude / reference;
        const bool ok = q >= 0.5 && q <= 1.5;
        ++st.strides;
        within += ok;
        st.min = std::min(st.min, q);
        st.max = std::max(st.max, q);
        if (static_cast<std::size_t>(c.begin) < since.size() &&
            since[static_cast<std::size_t>(c.begin)] >= rules.settle_steps) {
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

}  // namespace tdbn
