#pragma once
// Smoothness of generated motion (method.md section 8, the paper's Table 1): per channel, the SD
// over time of the step-to-step change in radians (the size of the paper's values, definition
// A), and the SD of the angle itself in radians (definition B); with their means.
// All motions here are at the model's step rate.

#include <string>
#include <vector>

#include "core/result.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// The paper's Table 1 channels: the rotations of the pelvis, the left and right wrists and the
// left and right ankles, each in file order (root RX RY RZ, lhand RX RZ, rhand RX RZ, lfoot RX
// RZ, rfoot RX RZ for CMU skeletons); roles the rig lacks are left out.
std::vector<std::string> table1_channels(const Skeleton& skeleton);

struct Smoothness {
    std::vector<std::string> channels;
    std::vector<double> step_change_sd;  // radians per step
    std::vector<double> angle_sd;        // radians
    double mean_step_change_sd = 0, mean_angle_sd = 0;
};

// Smoothness of frames [begin, end) of `motion` for the named channels ("bone.RX").
Result<Smoothness> smoothness_measure(const Skeleton& skeleton, const Motion& motion,
                                      const std::vector<std::string>& channels, int begin = 0,
                                      int end = -1);

// The channelwise mean of several measurements of the same channels (e.g. one per clip).
Smoothness smoothness_mean(const std::vector<Smoothness>& measurements);

}  // namespace tdbn
