#pragma once
// The viewer's simulation: the characters, the command they all follow, and the clock.
// Model steps run at the model's rate on a fixed timestep (rendering interpolates between the
// last two), or one per displayed frame when a script drives the run (for reproducible
// captures). The command is a weighting over the first character's gaits: a script sets it
// outright; buttons and keys set a target the command moves towards by at most `blend_rate`
// per step, along the straight line between the two, so a blend stays a blend. Other
// characters follow it gait by gait by name. Allocates nothing per step once running.

#include <memory>
#include <string>
#include <vector>

#include "app/character.h"
#include "synthesis/command_script.h"
#include "synthesis/heading_script.h"

namespace tdbn::viewer {

// How the clock runs this frame.
struct Playback {
    double speed = 1.0;  // 0.1x .. 4x
    bool paused = false;
    bool step_once = false;
    int scrub = 0;           // steps behind live (0: live); no stepping while scrubbing
    bool per_frame = false;  // one step per displayed frame (scripted captures), unless paused
};

class Simulation {
  public:
    explicit Simulation(int history_capacity) : capacity_(history_capacity) {}

    // Adds a character, its recogniser fitted on the model's own steady gaits (nothing but the
    // model is read). It catches up with the others' step count, so their histories line up.
    void add(GaitModel model, const std::string& label);
    int count() const { return static_cast<int>(characters_.size()); }
    Character& character(int i) { return *characters_[static_cast<std::size_t>(i)]; }
    const Character& character(int i) const { return *characters_[static_cast<std::size_t>(i)]; }
    // The gaits commands are given in: the first character's.
    const GaitVocabulary& gaits() const { return characters_.front()->model().gaits; }
    // The first character's styles (empty when its model has none).
    const GaitVocabulary& styles() const { return characters_.front()->model().styles; }

    // A script that sets the command at given steps (empty: none, the target rules).
    void set_script(std::vector<CommandChange> script);
    void set_target(const GaitCommand& target) { target_ = target; }
    void set_blend_rate(double rate) { blend_rate_ = rate; }
    // The heading every character steers towards (degrees about +y from its starting facing;
    // positive turns left). Turning is edited at a bounded rate (synthesis/locomotion.h); a model
    // with a learned turn is asked the turn instead (Locomotion::learned_turn_rate).
    void set_target_heading(double degrees);
    // A script that sets the target heading at given steps (empty: none, the keys and slider rule).
    void set_heading_script(std::vector<HeadingChange> script) {
        heading_script_ = std::move(script);
    }
    double target_heading() const { return target_heading_; }
    const GaitCommand& target() const { return target_; }
    const GaitCommand& command() const { return command_; }
    // Steps taken (by every character).
    int steps() const { return characters_.empty() ? 0 : characters_.front()->step_count(); }

    // Advances the clock by `dt` seconds and poses every character (interpolated, or the
    // scrubbed step).
    void advance(double dt, const Playback& playback);
    // Mean wall time of one character's model step, microseconds.
    double step_microseconds() const;
    // Wall time of all the model steps timed so far, seconds.
    double step_seconds() const { return step_seconds_; }
    // The first time a character's motion is found not finite (Character::finite): a notice
    // naming it and the step; "" before and after.
    std::string non_finite_notice();

  private:
    void step_all();

    int capacity_;
    std::vector<std::unique_ptr<Character>> characters_;
    std::vector<CommandChange> script_;
    std::vector<HeadingChange> heading_script_;
    GaitCommand command_ = GaitCommand::single(0), target_ = GaitCommand::single(0);
    double blend_rate_ = 0.1;
    double target_heading_ = 0;
    double accumulator_ = 0;
    double step_seconds_ = 0;
    long steps_timed_ = 0;
    bool non_finite_said_ = false;
};

}  // namespace tdbn::viewer
