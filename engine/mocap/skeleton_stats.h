#pragma once
// Summary figures of a skeleton and a motion, for `tdbn info` and sanity checks.

#include <string>
#include <vector>

#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// Height of the rest pose (all channels zero) in metres: highest minus lowest joint or end site.
double skeleton_rest_height_m(const Skeleton& skeleton);

// Per-channel minimum and maximum over all frames (2 x channel_count: row 0 min, row 1 max).
Eigen::MatrixXd motion_channel_ranges(const Motion& motion);

// How a captured motion meets the floor (height 0, as in CMU captures) on this skeleton: the 5th
// percentile over frames of the body's lowest joint or end site, and the joints from the root
// to that point in the frame where it is lowest. A motion recorded on this skeleton keeps its
// feet within a centimetre or so of the floor; read with another subject's skeleton, its feet
// sink or hover by several (CMU 16_15 on subject 35's skeleton: 3.9 cm below).
struct FloorFit {
    double low_m = 0;
    std::vector<int> chain;  // joint indices, root first
};
FloorFit motion_floor_fit(const Skeleton& skeleton, const Motion& motion);

// A warning naming the file and the bones when the feet of `motion` sink more than 2 cm below
// or hover more than 3 cm above the floor; empty when it fits.
std::string motion_fit_warning(const Skeleton& skeleton, const Motion& motion,
                               const std::string& source);

}  // namespace tdbn
