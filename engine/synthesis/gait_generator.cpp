#include "synthesis/gait_generator.h"

#include <array>

namespace tdbn {

GaitGenerator::GaitGenerator(const GaitModel& model)
    : model_(&model),
      temperature_(model.config.generation.temperature),
      scratch_(top_layer_scratch(model.network.top)),
      root_(model.layout.root) {
    const TopLayer& top = model.network.top;
    const int nh = model.network.hidden_count();
    history_.resize(top.history * nh);
    controls_.setZero(top.control_channels);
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
    turn_.reset();
    heading_rate_ = 0;
    frame_ = m.fill;
    if (m.layout.has_root_motion()) {
        // Start over the origin, facing where the last seed frame faces.
        for (int k = 0; k < m.layout.feature_count(); ++k)
            if (m.layout.channel[k] != kRootMotionFeature)
                frame_[m.layout.channel[k]] = m.seed_features(k, m.seed_features.cols() - 1);
        relative_angles_to_channels(m.layout,
                                    {frame_.data(), static_cast<std::size_t>(frame_.size())});
        root_.reset(
            0, 0,
            root_heading(m.layout.root, {frame_.data(), static_cast<std::size_t>(frame_.size())}));
        frame_ = m.fill;
    }
}

void GaitGenerator::step(const GaitCommand& command) {
    const GaitModel& m = *model_;
    const TopLayer& top = m.network.top;
    const int nh = m.network.hidden_count();
    if (m.config.turn_input) {
        GaitCommand fed = command;
        fed.turn_rate = turn_.input(command.turn_rate);
        m.command_controls(fed, controls_);
    } else {
        m.command_controls(command, controls_);
    }
    top_layer_predict_into(top, history_, controls_, temperature_, scratch_, p_);
    // Shift the history one step (oldest out) and append p_t.
    const int keep = (top.history - 1) * nh;
    for (int i = 0; i < keep; ++i) history_[i] = history_[i + nh];
    history_.tail(nh) = p_;
    tdbn_decode_into(m.network, p_, features_);
    write_frame();
    if (m.config.turn_input) turn_.update(command.turn_rate, heading_rate_, 1.0 / m.step_rate());
    ++steps_;
}

// De-normalises the features into the modelled channels and places a travelling root.
void GaitGenerator::write_frame() {
    const GaitModel& m = *model_;
    std::array<double, kRootMotionChannels> root_motion{};
    for (int k = 0; k < m.layout.feature_count(); ++k) {
        const double mean = m.normaliser.mean[k];
        const double value = m.normaliser.is_constant(k)
                                 ? mean
                                 : static_cast<double>(features_[k]) * m.normaliser.sd[k] + mean;
        if (m.layout.channel[k] != kRootMotionFeature)
            frame_[m.layout.channel[k]] = value;
        else
            root_motion[static_cast<std::size_t>(k - m.layout.root_motion_begin)] = value;
    }
    relative_angles_to_channels(m.layout, {frame_.data(), static_cast<std::size_t>(frame_.size())});
    heading_rate_ = root_motion[2];
    if (m.layout.has_root_motion())
        root_.apply(root_motion, 1.0 / m.step_rate(),
                    {frame_.data(), static_cast<std::size_t>(frame_.size())});
}

Motion generate_motion(const GaitModel& model, const std::vector<GaitCommand>& commands) {
    GaitGenerator g(model);
    Motion out;
    out.fps = model.step_rate();
    out.values.resize(model.skeleton.channel_count(), static_cast<Eigen::Index>(commands.size()));
    for (std::size_t s = 0; s < commands.size(); ++s) {
        g.step(commands[s]);
        const auto f = g.frame();
        for (std::size_t c = 0; c < f.size(); ++c)
            out.values(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(s)) = f[c];
    }
    return out;
}

}  // namespace tdbn
