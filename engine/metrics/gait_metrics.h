#pragma once
// Measures of generated motion (method.md section 8).
//   smoothness: per channel, the SD over time of the step-to-step change in radians (the size of
//     the paper's Table 1 values), and the SD of the angle itself in radians; with their means
//   recogniser: a nearest-centroid walk/run classifier fitted on training data, on the mean
//     absolute step-to-step change of the leg angles over a trailing window of one running
//     stride (running has the faster cadence and the larger swing)
//   responsiveness: steps from a command change until the recogniser names the commanded gait
//     for `hold` steps in a row
//   stability: the amplitude of each gait cycle of a channel, against the training data's
//   held-out error: the top layer's one-step prediction error on motions it was not trained on
// All motions here are at the model's step rate.

#include <cmath>
#include <string>
#include <vector>

#include "core/result.h"
#include "gait/gait_model.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// root RX RY RZ, lhand RX RZ, rhand RX RZ, lfoot RX RZ, rfoot RX RZ (the paper's Table 1).
std::vector<std::string> table1_channels();

struct Smoothness {
    std::vector<std::string> channels;
    std::vector<double> step_change_sd;  // radians per step
    std::vector<double> angle_sd;        // radians
    double mean_step_change_sd = 0, mean_angle_sd = 0;
};

// Smoothness of frames [begin, end) of `motion` for the named channels ("bone.RX").
Result<Smoothness> smoothness_measure(const Skeleton& skeleton, const Motion& motion,
                                      const std::vector<std::string>& channels, int begin = 0, int end = -1);

inline constexpr int kGaitRecogniserWindow = 32;

struct GaitRecogniser {
    std::vector<int> channels;  // skeleton channels of the feature
    // Trailing steps. At least one full running stride (30 steps at 40 Hz in subject 35), so the
    // feature does not depend on where in the stride the window ends: a 16-step window (half a
    // stride) labelled single strides of steady generated running as walk.
    int window = kGaitRecogniserWindow;
    Eigen::VectorXd walk_centroid, run_centroid, scale;
};

// Fits on walk and run motions already resampled to the step rate.
Result<GaitRecogniser> gait_recogniser_fit(const Skeleton& skeleton, const std::vector<Motion>& walks,
                                           const std::vector<Motion>& runs, int window = kGaitRecogniserWindow);

// Per frame: -1 before the window is full, else 0 walk or 1 run.
std::vector<int> gait_recognise(const GaitRecogniser& recogniser, const Motion& motion);

// The label (0 walk, 1 run) of the window ending at step t (t >= window), reading channel c of
// step i as value(c, i). Allocates nothing, for live use on a history ring.
template <class Value>
int gait_recognise_at(const GaitRecogniser& r, const Value& value, int t) {
    double dw = 0, dr = 0;
    for (std::size_t k = 0; k < r.channels.size(); ++k) {
        double sum = 0;
        for (int i = t - r.window + 1; i <= t; ++i) sum += std::abs(value(r.channels[k], i) - value(r.channels[k], i - 1));
        const double f = sum / r.window, s = r.scale[static_cast<Eigen::Index>(k)];
        dw += (f - r.walk_centroid[static_cast<Eigen::Index>(k)]) * (f - r.walk_centroid[static_cast<Eigen::Index>(k)]) * s * s;
        dr += (f - r.run_centroid[static_cast<Eigen::Index>(k)]) * (f - r.run_centroid[static_cast<Eigen::Index>(k)]) * s * s;
    }
    return dr < dw ? 1 : 0;
}

// Steps after `from` until `labels` equal `target` for `hold` consecutive steps; -1 if never.
int responsiveness_steps(const std::vector<int>& labels, int from, int target, int hold = 10);

// One gait cycle of a channel: frames [begin, end] and the channel's max - min over them.
struct Cycle {
    int begin = 0, end = 0;
    double amplitude = 0;
};

// The successive cycles of `cycle_channel` in frames [begin, end), measured on `channel`: a
// cycle runs from one local maximum of `cycle_channel` to the next at least `min_period` frames
// later. Segmenting foot RX by the femur RX of the same leg (one clean peak per stride) keeps the
// foot's secondary hump from splitting a stride in two.
std::vector<Cycle> cycle_amplitudes(const Motion& motion, int channel, int cycle_channel, int min_period,
                                    int begin = 0, int end = -1);

// lfoot RX and rfoot RX over every stride from frame `begin` on, both legs, strides cut at the
// femur RX peaks of the same leg (at least 20 steps apart at 40 Hz). Empty when the skeleton
// lacks those channels.
std::vector<Cycle> stride_foot_amplitudes(const Skeleton& skeleton, const Motion& motion, int begin = 0);

// Stability of a long run: every stride's foot RX amplitude over `reference` (the training
// data's mean), for all strides and for the settled ones, which begin at least `settle` steps
// after the last change of `commands` (one walking stride, 45 steps at 40 Hz, by default).
struct Stability {
    double min = 0, max = 0, within = 0;           // all strides; within: share in [0.5, 1.5]
    double settled_min = 0, settled_max = 0, settled_within = 0;
    int strides = 0, settled = 0;
};
Stability stability_measure(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& commands,
                            double reference, int begin = 50, int settle = 45);

// Foot skating: the mean horizontal speed (m/s) of the toes while in contact with the ground
// (in this frame and the one before, no higher than `contact_height` metres above the lowest
// height that toe reaches within one second either way), both feet, from forward kinematics.
// `in_place` first holds the root's ground-plane position (TX, TZ)
// at its first value: the reference model drops root translation, so its feet are compared with
// the data walking in place, where a planted foot moves back at the walking speed.
struct FootSkating {
    double speed = 0;             // m/s, over contact frames
    double contact_fraction = 0;  // share of frames with the toe in contact
};
FootSkating foot_skating(const Skeleton& skeleton, const Motion& motion, bool in_place, double contact_height = 0.03);

// Net ground speed of the root (m/s) between frames `begin` and `end` (inclusive): the horizontal
// distance between the root's positions there over the time between. 0 without TX/TZ channels.
double ground_speed(const Skeleton& skeleton, const Motion& motion, int begin, int end);

// Top-layer one-step prediction error (MSE per unit, at the generation temperature) of `model`
// on `motions` (raw rate) with gait labels `labels` (0 walk, 1 run).
double heldout_prediction_error(const GaitModel& model, const std::vector<Motion>& motions,
                                const std::vector<double>& labels);

}  // namespace tdbn
