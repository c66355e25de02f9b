#include "analysis/gait_prediction.h"

#include "analysis/gait_analysis.h"

namespace tdbn {

Motion predicted_frames(const GaitModel& m, const ObservedClip& clip, const std::vector<int>& gait,
                        const std::vector<int>& style) {
    Motion out = clip.frames;
    const TopLayer& top = m.network.top;
    const int nv = top.visible_count(), history = top.history;
    std::vector<int> steps;
    for (int s = history; s < clip.steps() && s < static_cast<int>(gait.size()); ++s)
        if (gait[static_cast<std::size_t>(s)] >= 0) steps.push_back(s);
    if (steps.empty()) return out;
    const int n = static_cast<int>(steps.size());
    Mat x(history * nv, n), controls(n, top.control_channels);
    Vec u(top.control_channels);
    const Mat turn = clip_turn_controls(m, clip);
    for (int i = 0; i < n; ++i) {
        const int s = steps[static_cast<std::size_t>(i)];
        for (int h = 0; h < history; ++h)
            x.block(h * nv, i, nv, 1) = clip.hidden.col(s - history + h);
        const std::size_t k = static_cast<std::size_t>(s);
        m.command_controls(GaitCommand::single(gait[k], k < style.size() ? style[k] : 0), u);
        controls.row(i) = u.transpose();
        if (turn.size()) controls.row(i) += turn.col(s).transpose();
    }
    const Mat q =
        top_layer_predict(top, x, controls, m.config.generation.temperature, x.bottomRows(nv));
    const Eigen::MatrixXd features = m.normaliser.decode(tdbn_decode(m.network, q).cast<double>());
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < m.layout.feature_count(); ++k)
            if (m.layout.channel[static_cast<std::size_t>(k)] != kRootMotionFeature)
                out.values(m.layout.channel[static_cast<std::size_t>(k)],
                           steps[static_cast<std::size_t>(i)]) = features(k, i);
    if (!m.layout.relative.empty())
        for (int i = 0; i < n; ++i)
            relative_angles_to_channels(m.layout,
                                        {out.values.col(steps[static_cast<std::size_t>(i)]).data(),
                                         static_cast<std::size_t>(out.values.rows())});
    return out;
}

}  // namespace tdbn
