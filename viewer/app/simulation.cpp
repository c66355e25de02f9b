#include "app/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tdbn::viewer {

void Simulation::add(GaitModel model, const std::string& label) {
    // Showing a model reads nothing but the model: its recogniser is fitted on the model's own
    // steady generation of each gait, never on training clips from a data folder; a model its
    // own analysis names (app/live_analysis.h) needs none.
    Result<ModelRecogniser> recogniser =
        LiveAnalysis::suits(model, capacity_)
            ? Result<ModelRecogniser>(Error{"its own analysis names its gait"})
            : model_recogniser_fit(model, "");
    auto c = std::make_unique<Character>(std::move(model), label, capacity_, std::move(recogniser));
    c->set_target_heading(target_heading_);
    const GaitCommand own = gait_command_translate(
        command_, characters_.empty() ? c->model().gaits : gaits(), c->model().gaits);
    while (c->step_count() < steps()) c->step(own);
    characters_.push_back(std::move(c));
}

void Simulation::set_target_heading(double degrees) {
    target_heading_ = degrees;
    for (auto& c : characters_) c->set_target_heading(degrees);
}

void Simulation::set_script(std::vector<CommandChange> script) {
    script_ = std::move(script);
    if (!script_.empty()) command_ = target_ = script_.front().command;
}

void Simulation::step_all() {
    if (!script_.empty()) {
        command_ = target_ = command_at(script_, steps());
    } else {
        // Towards the target along the straight line, no weight moving more than blend_rate.
        double largest = 0;
        for (std::size_t g = 0; g < command_.weight.size(); ++g)
            largest = std::max(largest, std::abs(target_.weight[g] - command_.weight[g]));
        command_ = largest <= blend_rate_
                       ? target_
                       : gait_command_blend(command_, target_, blend_rate_ / largest);
    }
    if (!heading_script_.empty()) set_target_heading(heading_at(heading_script_, steps()));
    const auto t0 = std::chrono::steady_clock::now();
    for (auto& c : characters_)
        c->step(gait_command_translate(command_, gaits(), c->model().gaits));
    step_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    steps_timed_ += static_cast<long>(characters_.size());
}

void Simulation::advance(double dt, const Playback& p) {
    const double step_dt = 1.0 / characters_.front()->model().step_rate();
    const bool running = !p.paused && p.scrub == 0;
    if (p.per_frame) {
        if (running || p.step_once) step_all();
        accumulator_ = 0;
        // A scripted capture is the same on every run: each analysis of a window is done before
        // the frame shows it (and none is passed over).
        for (auto& c : characters_) c->wait_for_analysis();
    } else if (running) {
        accumulator_ += dt * p.speed;
        for (int guard = 0; accumulator_ >= step_dt && guard < 8; ++guard) {
            step_all();
            accumulator_ -= step_dt;
        }
        accumulator_ = std::min(accumulator_, step_dt);
    } else if (p.step_once) {
        step_all();
    }
    const double alpha = p.per_frame || p.paused ? 1.0 : accumulator_ / step_dt;
    for (auto& c : characters_) {
        if (p.scrub > 0)
            c->pose_history(p.scrub);
        else
            c->pose(alpha);
    }
}

double Simulation::step_microseconds() const {
    return steps_timed_ ? step_seconds_ / static_cast<double>(steps_timed_) * 1e6 : 0;
}

std::string Simulation::non_finite_notice() {
    if (non_finite_said_) return "";
    for (const auto& c : characters_)
        if (!c->finite()) {
            non_finite_said_ = true;
            return c->label() + ": the model generated a value that is not finite at step " +
                   std::to_string(c->step_count()) + "; its motion is meaningless from here";
        }
    return "";
}

}  // namespace tdbn::viewer
