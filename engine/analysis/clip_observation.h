#pragma once
// A captured clip as a trained gait model sees it: per model step, the top-layer visible units
// the model would have had, i.e. the body-part RBMs' hidden probabilities of the observed frame
// at the feature temperature (method.md section 4), o_s = p(h | v(frame s * frame_step), T_f).
// The clip may come from another skeleton: its channels are matched to the model's by joint
// name and channel kind (lfemur.RX to lfemur.RX), root translations rescaled to the model's
// length unit, and the clip resampled to the model's training rate. Channels whose training
// values were constant (clavicles, fingers in subject 35) are not needed: they encode to 0.

#include <string>
#include <vector>

#include "gait/gait_model.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

struct ObservedClip {
    Mat hidden;             // hidden_count x steps: o_0, o_1, ... one column per model step
    Motion frames;          // the observed frames on the model's skeleton, one per model step
    double step_rate = 40;  // model steps per second
    // A learned turn's input read from the clip: its heading rate per model step, smoothed as
    // training smooths it (kTurnSmoothingSeconds), degrees per second; empty without one.
    std::vector<double> turn_rate;
    std::vector<std::string>
        warnings;  // the skeleton differs from the model's, the motion does not fit it

    int steps() const { return static_cast<int>(hidden.cols()); }
};

// `clip` on `clip_skeleton`, as the model's skeleton channels (unmatched, unneeded channels get
// the model's fill values), at the clip's own rate. Fails naming `source` and every channel the
// model needs that the clip's skeleton lacks. Adds a warning to `warnings` when the skeletons
// differ (joints, bone offsets beyond 1 cm, axis frames beyond 1 degree).
Result<Motion> clip_on_model_skeleton(const GaitModel& model, const Skeleton& clip_skeleton,
                                      const Motion& clip, const std::string& source,
                                      std::vector<std::string>& warnings);

// The observation of a whole clip. Fails naming `source` when the clip is empty, has a
// non-positive rate, lacks a needed channel, or is no longer than the model's history (the
// model needs history + 1 steps to predict one).
Result<ObservedClip> clip_observe(const GaitModel& model, const Skeleton& clip_skeleton,
                                  const Motion& clip, const std::string& source);

// The observation of frames already on the model's skeleton at its training rate (no checks
// beyond the length; for clips the model was trained or tested on).
ObservedClip clip_observe_model_motion(const GaitModel& model, const Motion& motion);

}  // namespace tdbn
