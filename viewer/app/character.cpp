#include "app/character.h"

#include <algorithm>
#include <cmath>

#include "mocap/forward_kinematics.h"

namespace tdbn::viewer {

Character::Character(GaitModel model, std::string label, int capacity,
                     Result<ModelRecogniser> recogniser)
    : model_(std::make_unique<GaitModel>(std::move(model))),
      generator_(*model_),
      label_(std::move(label)),
      capacity_(capacity) {
    const Skeleton& s = model_->skeleton;
    const int nj = s.joint_count(), nc = s.channel_count();
    root_joint_ = static_cast<std::size_t>(rig_root_joint(s));
    rest_.resize(nj);
    positions_.resize(nj);
    rotations_.resize(nj);
    fk_pose(s, rest_frame(s), rest_, rotations_);
    std::vector<Vec3> ends(static_cast<std::size_t>(end_site_count(s)));
    fk_end_sites(s, rest_, rotations_, ends);
    mesh_ = body_mesh_build(s, rest_, ends);
    coarse_mesh_ = body_mesh_build(s, rest_, ends, BodyDetail::kCoarse);
    skin_.assign(static_cast<std::size_t>(16 * nj), 0.0f);
    previous_.assign(static_cast<std::size_t>(nc), 0.0);
    current_ = previous_;
    blended_ = previous_;
    history_.assign(static_cast<std::size_t>(capacity_) * nc, 0.0);
    model_history_ = history_;
    commands_.assign(static_cast<std::size_t>(capacity_), GaitCommand::single(0));
    if (recogniser) {
        recogniser_ = std::move(recogniser.value().recogniser);
        recogniser_source_ = "the gait recogniser, " + recogniser.value().source;
    } else {
        recogniser_source_ = "no gait recogniser: " + recogniser.error().message;
    }
    if (LiveAnalysis::suits(*model_, capacity_)) {
        live_ = std::make_unique<LiveAnalysis>(*model_);
        recogniser_source_ = "the model's own analysis of its last " +
                             std::to_string(LiveAnalysis::kWindow) + " steps, every " +
                             std::to_string(LiveAnalysis::kEvery) + " steps (gait and style)";
    }
    // Ground: the lowest point reached while walking from the seed (then start afresh).
    double low = 1e9;
    std::vector<Vec3> e(ends.size());
    for (int t = 0; t < 120; ++t) {
        generator_.step(GaitCommand::single(0));
        fk_pose(s, generator_.frame(), positions_, rotations_);
        fk_end_sites(s, positions_, rotations_, e);
        for (const Vec3& p : positions_) low = std::min(low, p.y());
        for (const Vec3& p : e) low = std::min(low, p.y());
    }
    ground_ = low - 0.02;  // the capsules' radius below the toe joints
    generator_.reset();
    LocomotionOptions walking;
    walking.travel = travel_mode_default(*model_);
    walking.edit_turn = !model_->config.turn_input;
    if (auto l = Locomotion::create(*model_, walking)) {
        locomotion_ = std::move(l).value();
        ground_ = 0.0;
    }
    step(GaitCommand::single(0));
    previous_ = current_;
    pose(1.0);
}

void Character::step(const GaitCommand& asked) {
    std::copy(current_.begin(), current_.end(), previous_.begin());
    GaitCommand command = asked;
    if (model_->config.turn_input && locomotion_ && steps_ > 0)
        command.turn_rate = locomotion_->learned_turn_rate();
    generator_.step(command);
    const auto f = generator_.frame();
    if (locomotion_) {
        if (steps_ == 0) {
            locomotion_->reset(f);
            facing_ = locomotion_->heading();
            locomotion_->set_target_heading(facing_);
        }
        locomotion_->apply(f, 1.0 / model_->step_rate(), current_);
    } else {
        std::copy(f.begin(), f.end(), current_.begin());
    }
    const std::size_t nc = current_.size();
    const std::size_t slot = static_cast<std::size_t>(steps_ % capacity_);
    std::copy(current_.begin(), current_.end(),
              history_.begin() + static_cast<std::ptrdiff_t>(slot * nc));
    std::copy(f.begin(), f.end(), model_history_.begin() + static_cast<std::ptrdiff_t>(slot * nc));
    commands_[slot] = command;
    ++steps_;
    const int t = steps_ - 1;
    if (live_) live_->offer(t, history_, capacity_, static_cast<int>(nc));
    const auto value = [this, nc](int channel, int at) {
        const std::size_t s = static_cast<std::size_t>(((at % capacity_) + capacity_) % capacity_);
        return model_history_[s * nc + static_cast<std::size_t>(channel)];
    };
    recognised_ =
        !live_ && recogniser_ && t >= recogniser_->window && recogniser_->window < capacity_
            ? gait_recognise_at(*recogniser_, value, t)
            : -1;
}

void Character::pose(double alpha) {
    const Skeleton& s = model_->skeleton;
    for (std::size_t c = 0; c < blended_.size(); ++c)
        blended_[c] = previous_[c] + alpha * (current_[c] - previous_[c]);
    fk_pose(s, blended_, positions_, rotations_);
    skin_matrices(positions_, rotations_, rest_, skin_.data());
}

void Character::pose_history(int steps_back) {
    const int back = std::clamp(steps_back, 0, std::min(steps_ - 1, capacity_ - 1));
    const int step = steps_ - 1 - back;
    for (std::size_t c = 0; c < blended_.size(); ++c)
        blended_[c] = history(step, static_cast<int>(c));
    fk_pose(model_->skeleton, blended_, positions_, rotations_);
    skin_matrices(positions_, rotations_, rest_, skin_.data());
}

double Character::history(int step, int channel) const {
    const std::size_t slot = static_cast<std::size_t>(((step % capacity_) + capacity_) % capacity_);
    return history_[slot * current_.size() + static_cast<std::size_t>(channel)];
}

void Character::set_target_heading(double degrees) {
    if (locomotion_) locomotion_->set_target_heading(facing_ + degrees);
}

double Character::heading() const { return locomotion_ ? locomotion_->heading() - facing_ : 0.0; }

double Character::ground_speed(int steps) const {
    const GaitModel& m = *model_;
    if (!(travels() || (!locomotion_ && m.layout.has_root_motion())) || steps_ < 2) return -1.0;
    const auto root = root_channels_find(m.skeleton);
    if (!root) return -1.0;
    const int n = std::min({steps, steps_ - 1, capacity_ - 1}), last = steps_ - 1,
              tx = root.value().tx, tz = root.value().tz;
    const double d = std::hypot(history(last, tx) - history(last - n, tx),
                                history(last, tz) - history(last - n, tz));
    return d * m.skeleton.metres_per_unit() * m.step_rate() / n;
}

Motion Character::recorded(std::vector<GaitCommand>& commands) const {
    const int n = std::min(steps_, capacity_), first = steps_ - n,
              nc = static_cast<int>(current_.size());
    Motion m;
    m.fps = model_->step_rate();
    m.values.resize(nc, n);
    commands.resize(static_cast<std::size_t>(n));
    for (int t = 0; t < n; ++t) {
        for (int c = 0; c < nc; ++c) m.values(c, t) = history(first + t, c);
        commands[static_cast<std::size_t>(t)] = command_history(first + t);
    }
    return m;
}

const GaitCommand& Character::command_history(int step) const {
    return commands_[static_cast<std::size_t>(((step % capacity_) + capacity_) % capacity_)];
}

bool Character::finite() const {
    return std::all_of(current_.begin(), current_.end(),
                       [](double v) { return std::isfinite(v); }) &&
           std::all_of(positions_.begin(), positions_.end(),
                       [](const Vec3& p) { return p.allFinite(); }) &&
           std::isfinite(ground_);
}

}  // namespace tdbn::viewer
