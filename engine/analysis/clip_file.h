#pragma once
// A captured clip read for analysis or playback, on an Acclaim skeleton: an AMC file as it is, or
// a BVH file converted to the skeleton's channels (mocap/motion_convert.h acclaim_from_bvh: joints
// matched by name; the BVH's rest pose the skeleton's, or its bones along the ASF axis frames as
// in CMU's BVH conversions). Errors name the file.

#include <string>

#include "core/result.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// Whether `path` names a BVH file (by its extension, any case).
bool clip_is_bvh(const std::string& path);

// The clip at `path` on `skeleton`. AMC files do not record their rate: `amc_fps` is it. BVH
// lengths are read in `bvh_metres_per_unit` (0.01: centimetres, as CMU's conversions).
Result<Motion> clip_read(const std::string& path, const Skeleton& skeleton, double amc_fps = 120.0,
                         double bvh_metres_per_unit = 0.01);

}  // namespace tdbn
