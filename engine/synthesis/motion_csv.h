#pragma once
// CSV of a motion: one row per frame; columns step, time_s, the weight of every gait of the
// command ("command.walk", "command.run", ...), then every skeleton channel as "bone.CHANNEL"
// (angles in degrees as in AMC). The time column records the rate.

#include <string>
#include <vector>

#include "gait/gait_vocabulary.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

std::string motion_csv_format(const Skeleton& skeleton, const Motion& motion,
                              const GaitVocabulary& gaits,
                              const std::vector<GaitCommand>& commands);

}  // namespace tdbn
