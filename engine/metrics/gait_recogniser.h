#pragma once
// A nearest-centroid gait recogniser, fitted on captured clips of every gait (one class per
// gait), on the mean absolute step-to-step change of the leg angles over a trailing window: the
// gaits differ in cadence and swing. The window should span one stride of the fastest gait
// (gait_cycles.h, cadence_rules), so the feature does not depend on where in the stride it ends:
// a window of half a running stride labelled single strides of steady generated running as walk.
// And the responsiveness of a generator: steps from a command change until the recogniser
// names the commanded gait for `hold` steps in a row. All motions at the model's step rate.

#include <cmath>
#include <string>
#include <vector>

#include "core/result.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// The leg channels the recogniser reads by default: the flexion (rig_flexion_channel) of each
// hip, knee and ankle, left then right ("lfemur.RX", "rfemur.RX", "ltibia.RX", ... for CMU
// skeletons); a label is empty where the rig lacks the joint.
std::vector<std::string> recogniser_channels_default(const Skeleton& skeleton);

struct GaitRecogniser {
    std::vector<int> channels;               // skeleton channels of the feature
    int window = 32;                         // trailing steps
    std::vector<Eigen::VectorXd> centroids;  // one per gait
    Eigen::VectorXd scale;                   // per channel: 1 / pooled within-gait SD

    int gait_count() const { return static_cast<int>(centroids.size()); }
};

// Fits on clips of each gait (motions_per_gait[g]: the clips of gait g, at the step rate).
// Fails naming the gait (by `gait_names[g]` when given, else its index) when a gait has no clip
// longer than the window, or naming the channel when the skeleton lacks one of `channels`
// (empty: recogniser_channels_default).
Result<GaitRecogniser> gait_recogniser_fit(const Skeleton& skeleton,
                                           const std::vector<std::vector<Motion>>& motions_per_gait,
                                           int window,
                                           const std::vector<std::string>& channels = {},
                                           const std::vector<std::string>& gait_names = {});

// Per frame: -1 before the window is full, else the gait index.
std::vector<int> gait_recognise(const GaitRecogniser& recogniser, const Motion& motion);

// The gait of the window ending at step t (t >= window), reading channel c of step i as
// value(c, i). Allocates nothing, for live use on a history ring.
template <class Value>
int gait_recognise_at(const GaitRecogniser& r, const Value& value, int t) {
    int best = 0;
    double best_distance = 1e300;
    for (int g = 0; g < r.gait_count(); ++g) {
        const Eigen::VectorXd& centre = r.centroids[static_cast<std::size_t>(g)];
        double d = 0;
        for (std::size_t k = 0; k < r.channels.size(); ++k) {
            double sum = 0;
            for (int i = t - r.window + 1; i <= t; ++i)
                sum += std::abs(value(r.channels[k], i) - value(r.channels[k], i - 1));
            const Eigen::Index e = static_cast<Eigen::Index>(k);
            const double f = sum / r.window, s = r.scale[e];
            d += (f - centre[e]) * (f - centre[e]) * s * s;
        }
        if (d < best_distance) best_distance = d, best = g;
    }
    return best;
}

// Steps after `from` until `labels` equal `target` for `hold` consecutive steps; -1 if never.
int responsiveness_steps(const std::vector<int>& labels, int from, int target, int hold = 10);

}  // namespace tdbn
