#pragma once
// One steered character: a gait model, its generator, the last two generated frames (for
// interpolation at the display rate), the pose, skin matrices, a history of steps for plots
// and scrubbing, and the gait a recogniser names in its motion. All buffers are sized at
// creation; stepping and posing allocate nothing.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/live_analysis.h"
#include "evaluation/model_recogniser.h"
#include "gait/gait_model.h"
#include "render/body_mesh.h"
#include "synthesis/gait_generator.h"
#include "synthesis/locomotion.h"

namespace tdbn::viewer {

class Character {
  public:
    // Takes the model by value (it must outlive the generator, which points into it), and the
    // recogniser that names its gait (evaluation/model_recogniser.h), if one could be fitted.
    Character(GaitModel model, std::string label, int history_capacity,
              Result<ModelRecogniser> recogniser);
    Character(const Character&) = delete;
    Character& operator=(const Character&) = delete;

    // One model step under `command` (over this model's gaits), placed on the ground by the
    // character's locomotion (travel, steering, planted feet) when its skeleton allows. A model
    // with a learned turn is steered by its turn input (Locomotion::learned_turn_rate), which
    // replaces the command's turn rate; the history keeps the command as fed.
    void step(const GaitCommand& command);
    // The heading (degrees about +y from the start's facing) the character steers towards.
    void set_target_heading(double degrees);
    // Its facing now (degrees, same frame), and whether it travels at all.
    double heading() const;
    // The heading rate its model generates, smoothed (degrees per second; a learned turn's).
    double turning() const { return generator_.turn_servo().achieved(); }
    // The facing it started with (world degrees about +y): heading() is relative to it.
    double start_facing() const { return facing_; }
    bool travels() const {
        return locomotion_ && locomotion_->options().travel != TravelMode::kNone;
    }
    // Interpolated pose between the last two steps (alpha in [0, 1]) -> positions, skin matrices.
    void pose(double alpha);
    // Pose of a recorded step `steps_back` steps before the latest (scrubbing).
    void pose_history(int steps_back);

    const GaitModel& model() const { return *model_; }
    const std::string& label() const { return label_; }
    const BodyMesh& mesh() const { return mesh_; }
    // The same body with about a third of the triangles, for drawing it small.
    const BodyMesh& coarse_mesh() const { return coarse_mesh_; }
    const std::vector<float>& skin() const { return skin_; }
    const std::vector<Vec3>& positions() const { return positions_; }
    // Where the body is: the rig's root joint (the pelvis of a BVH with a static root).
    const Vec3& root_position() const { return positions_[root_joint_]; }
    // Rest-pose joint positions (every channel zero), metres.
    const std::vector<Vec3>& rest() const { return rest_; }
    int step_count() const { return steps_; }
    // Channel value `channel` at step `step` (must be within the last history_capacity steps).
    double history(int step, int channel) const;
    const GaitCommand& command_history(int step) const;
    // The gait the recogniser names in the latest steps, or -1 before its window is full (or
    // when it could not be fitted); and what it was fitted on. A model with styles is read by its
    // own analysis instead (app/live_analysis.h), which also names the style.
    int recognised() const { return live_ ? live_->answer().gait : recognised_; }
    // The style that analysis names, or -1 (before its first answer, or a model without styles).
    int recognised_style() const { return live_ ? live_->answer().style : -1; }
    // Waits until the live analysis has answered every window offered (at once without one).
    void wait_for_analysis() {
        if (live_) live_->wait_idle();
    }
    // The analysis's latest answer whole (step, gait, style); an empty one without it.
    LiveAnalysis::Answer analysed() const {
        return live_ ? live_->answer() : LiveAnalysis::Answer{};
    }
    const std::string& recogniser_source() const { return recogniser_source_; }
    int history_capacity() const { return capacity_; }
    // Ground speed of the root over the last `steps` steps (m/s), or -1 for a character that
    // walks in place.
    double ground_speed(int steps) const;
    // The floor's height (metres): 0 for a character on the ground (locomotion puts its toes on
    // it), else the lowest point of the body over the seed motion.
    double ground_height() const { return ground_; }
    const std::vector<double>& frame() const { return current_; }
    // Whether its frame, joints and ground are all finite numbers.
    bool finite() const;
    // The recorded steps (the last history_capacity at most) as a motion at the model's rate,
    // as drawn (placed on the ground), and the command of each step.
    Motion recorded(std::vector<GaitCommand>& commands) const;

  private:
    std::unique_ptr<GaitModel> model_;
    GaitGenerator generator_;
    std::string label_;
    BodyMesh mesh_, coarse_mesh_;
    std::vector<Vec3> rest_, positions_;
    std::size_t root_joint_ = 0;  // rig_root_joint of the model's skeleton
    std::vector<Mat3> rotations_;
    std::vector<float> skin_;
    std::vector<double> previous_, current_, blended_;
    std::optional<Locomotion> locomotion_;
    double facing_ = 0;            // the locomotion's heading at the start
    std::vector<double> history_;  // capacity_ x channels, ring: the frames as drawn
    std::vector<double>
        model_history_;  // the same for the generator's own frames (the recogniser reads them)
    std::vector<GaitCommand> commands_;  // capacity_, ring
    std::optional<GaitRecogniser> recogniser_;
    std::string recogniser_source_;
    int recognised_ = -1;
    std::unique_ptr<LiveAnalysis> live_;  // for a model with styles; reads *model_
    int capacity_;
    int steps_ = 0;
    double ground_ = 0.0;
};

}  // namespace tdbn::viewer
