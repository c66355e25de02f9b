#pragma once
// Summary figures of a skeleton and a motion, for `tdbn info` and sanity checks.

#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// Height of the rest pose (all channels zero) in metres: highest minus lowest joint or end site.
double skeleton_rest_height_m(const Skeleton& skeleton);

// Per-channel minimum and maximum over all frames (2 x channel_count: row 0 min, row 1 max).
Eigen::MatrixXd motion_channel_ranges(const Motion& motion);

}  // namespace tdbn
