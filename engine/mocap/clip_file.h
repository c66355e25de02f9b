#pragma once
// A captured clip read for training, analysis or playback on a skeleton.
// On an Acclaim skeleton: an AMC file as it is, or a BVH file converted to the skeleton's channels
// (mocap/motion_convert.h acclaim_from_bvh: joints matched by name; the BVH's rest pose the
// skeleton's, or its bones along the ASF axis frames as in CMU's BVH conversions).
// On a BVH skeleton: a BVH file of the same hierarchy (joints, parents, channels) and bones
// (offsets), as it is; the root's offset, which its position channels replace, may differ.
// Errors name the file and what differs.

#include <string>
#include <string_view>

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

// clip_read on the bytes of the file at `path`.
Result<Motion> clip_parse(std::string_view text, const std::string& path, const Skeleton& skeleton,
                          double amc_fps = 120.0, double bvh_metres_per_unit = 0.01);

// The skeleton of an ASF file, or of a BVH file's hierarchy (by the extension).
Result<Skeleton> skeleton_file_read(const std::string& path, double bvh_metres_per_unit = 0.01);

// Whether `skeleton` was read from a BVH file (its rotations compose the BVH way).
bool skeleton_is_bvh(const Skeleton& skeleton);

// Ok when `clip` (from `source`) has the hierarchy and bones of `skeleton`: the same joints in the
// same order, parents and channels, and offsets within 1e-4 of a unit, but for the rig's root
// joint, whose position channels replace its offset. Else an error naming the first difference.
Status bvh_same_skeleton(const Skeleton& skeleton, const Skeleton& clip, const std::string& source);

}  // namespace tdbn
