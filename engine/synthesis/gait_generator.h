#pragma once
// Step-by-step motion from a trained gait model (method.md section 7).
// Each step, with x = [p_{t-3}; p_{t-2}; p_{t-1}] and the command's control values u:
//   p_t = sigmoid((b + A x + W y) / T)      (mean field, no sampling; T = generation temperature)
//   per part: v = b_part + W_part p_part;   de-normalise;  emit one skeleton frame.
// The history starts from the model's seed frames (35_02 frames 0, 3, 6 by default).
// A model with root motion also integrates its root-motion channels: the character starts over
// the origin facing the seed's heading and travels.
// A step allocates nothing (both top-layer modes) and is deterministic.

#include <span>

#include "gait/gait_model.h"

namespace tdbn {

class GaitGenerator {
  public:
    // Keeps a reference to `model`, which must outlive the generator.
    explicit GaitGenerator(const GaitModel& model);

    // Back to the seed history and step 0.
    void reset();
    // Advances one model step under `command` (a weighting over the model's gaits).
    void step(const GaitCommand& command);
    // Skeleton frame (channel values, degrees / file units) after the last step.
    std::span<const double> frame() const {
        return {frame_.data(), static_cast<std::size_t>(frame_.size())};
    }
    // Top-layer visible probabilities of the last step.
    const Vec& hidden() const { return p_; }
    int step_count() const { return steps_; }
    // Ground position (skeleton units) and heading (degrees) of the root; 0 without root motion.
    const RootIntegrator& root() const { return root_; }
    const GaitModel& model() const { return *model_; }

  private:
    void write_frame();

    const GaitModel* model_;
    Real temperature_;
    Vec history_;   // history * hidden, oldest first
    Vec controls_;  // the command's control values
    TopLayerScratch scratch_;
    Vec p_;
    Vec features_;  // normalised
    Eigen::VectorXd frame_;
    RootIntegrator root_;
    int steps_ = 0;
};

// Generates one frame per command; the result's rate is the model's step rate.
Motion generate_motion(const GaitModel& model, const std::vector<GaitCommand>& commands_per_step);

}  // namespace tdbn
