#pragma once
// CSV of a motion: one row per frame; columns step, time_s, command, then every skeleton channel
// as "bone.CHANNEL" (angles in degrees as in AMC). The time column records the rate.

#include <string>
#include <vector>

#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

std::string motion_csv_format(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& commands);

}  // namespace tdbn
