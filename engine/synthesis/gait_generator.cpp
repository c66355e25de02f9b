#include "synthesis/gait_generator.h"

#include <array>

namespace tdbn {

GaitGenerator::GaitGenerator(const GaitModel& model)
    : model_(&model), temperature_(model.config.generation.temperature), root_(model.layout.root) {
    const TopLayer& top = model.network.top;
    const int nh = model.network.hidden_count();
    history_.resize(top.history * nh);
    if (top.mode == TopLayerMode::kClamped) wsum_ = top.W.rowwise().sum();
    if (top.mode == TopLayerMode::kFree) {
        cond_.resize(top.A.cols());
        vbias_.resize(nh);
        hbias_.resize(top.c.size());
        h_.resize(top.c.size());
    }
    z_.resize(nh);
    p_.resize(nh);
    features_.resize(model.layout.feature_count());
    frame_ = model.fill;
    reset();
}

void GaitGenerator::reset() {
    const GaitModel& m = *model_;
    const Mat seed = m.normaliser.encode(m.seed_features).cast<Real>();
    const Mat hidden = tdbn_encode(m.network, seed, m.network.feature_temperature);
    const int nh = m.network.hidden_count();
    for (int k = 0; k < m.network.top.history; ++k) history_.segment(k * nh, nh) = hidden.col(k);
    p_ = hidden.col(hidden.cols() - 1);
    steps_ = 0;
    frame_ = m.fill;
    if (m.layout.has_root_motion()) {
        // Start over the origin, facing where the last seed frame faces.
        for (int k = 0; k < m.layout.feature_count(); ++k)
            if (m.layout.channel[k] != kRootMotionFeature) frame_[m.layout.channel[k]] = m.seed_features(k, m.seed_features.cols() - 1);
        root_.reset(0, 0, root_heading(m.layout.root, {frame_.data(), static_cast<std::size_t>(frame_.size())}));
        frame_ = m.fill;
    }
}

void GaitGenerator::step(double command) {
    const GaitModel& m = *model_;
    const TopLayer& top = m.network.top;
    const int nh = m.network.hidden_count();
    const Real y = static_cast<Real>(command);
    if (top.mode == TopLayerMode::kClamped) {
        z_.noalias() = top.A * history_;
        z_ += top.b + wsum_ * y;
        p_ = sigmoid(z_.array() / temperature_).matrix();
    } else {
        // top_layer_predict for one column, in the member buffers: conditioning [x; y ... y], then
        // mean-field iterations from the latest frame.
        cond_.head(history_.size()) = history_;
        cond_.tail(top.label_units).setConstant(y);
        vbias_.noalias() = top.A * cond_;
        vbias_ += top.b;
        hbias_.noalias() = top.B * cond_;
        hbias_ += top.c;
        p_ = history_.tail(nh);
        for (int k = 0; k < top.gibbs_steps; ++k) {
            h_.noalias() = top.V.transpose() * p_;
            h_ = sigmoid((hbias_ + h_).array() / temperature_).matrix();
            z_.noalias() = top.V * h_;
            p_ = sigmoid((vbias_ + z_).array() / temperature_).matrix();
        }
    }
    // Shift the history one step (oldest out) and append p_t.
    const int keep = (top.history - 1) * nh;
    for (int i = 0; i < keep; ++i) history_[i] = history_[i + nh];
    history_.tail(nh) = p_;
    // Decode part by part, de-normalise, write the modelled channels.
    int row = 0, hrow = 0;
    for (std::size_t part = 0; part < m.network.rbms.size(); ++part) {
        const Rbm& r = m.network.rbms[part];
        const int nv = m.network.part_sizes[part], h = r.hidden_count();
        features_.segment(row, nv).noalias() = r.W * p_.segment(hrow, h);
        features_.segment(row, nv) += r.b;
        row += nv;
        hrow += h;
    }
    std::array<double, kRootMotionChannels> root_motion{};
    for (int k = 0; k < m.layout.feature_count(); ++k) {
        const double mean = m.normaliser.mean[k];
        const double value = m.normaliser.is_constant(k) ? mean : static_cast<double>(features_[k]) * m.normaliser.sd[k] + mean;
        if (m.layout.channel[k] != kRootMotionFeature) frame_[m.layout.channel[k]] = value;
        else root_motion[static_cast<std::size_t>(k - m.layout.root_motion_begin)] = value;
    }
    if (m.layout.has_root_motion())
        root_.apply(root_motion, 1.0 / m.step_rate(), {frame_.data(), static_cast<std::size_t>(frame_.size())});
    ++steps_;
}

Motion generate_motion(const GaitModel& model, const std::vector<double>& commands) {
    GaitGenerator g(model);
    Motion out;
    out.fps = model.step_rate();
    out.values.resize(model.skeleton.channel_count(), static_cast<Eigen::Index>(commands.size()));
    for (std::size_t s = 0; s < commands.size(); ++s) {
        g.step(commands[s]);
        const auto f = g.frame();
        for (std::size_t c = 0; c < f.size(); ++c) out.values(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(s)) = f[c];
    }
    return out;
}

}  // namespace tdbn
