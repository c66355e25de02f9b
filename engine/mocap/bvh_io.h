#pragma once
// Biovision BVH reader and writer.
// HIERARCHY: ROOT/JOINT name { OFFSET x y z; CHANNELS n ...; children; End Site { OFFSET } };
// MOTION: "Frames: N", "Frame Time: t", then one line of channel values per frame.
// BVH rotation channels compose outermost-first (CHANNELS 3 Zrotation Xrotation Yrotation means
// R = Rz Rx Ry); joints have no local axis frames; position channels replace the OFFSET.

#include <string>
#include <string_view>

#include "core/result.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// A BVH file: its skeleton (identity axis frames) and its motion.
struct BvhData {
    Skeleton skeleton;
    Motion motion;
};

struct BvhReadOptions {
    double metres_per_unit = 0.01;  // BVH records no unit; CMU conversions use centimetres
    int max_frames = kMaxFrames;
};

// Parses BVH text; `source` names it in errors. The frame count is bounded by what the text after
// it can hold before anything is allocated; a last line without its line end is refused.
Result<BvhData> bvh_parse(std::string_view text, const std::string& source,
                          const BvhReadOptions& options = {});

// Reads and parses the BVH file at `path`.
Result<BvhData> bvh_read(const std::string& path, const BvhReadOptions& options = {});

// BVH text for a skeleton with identity axis frames and the BVH convention (see bvh_from_acclaim).
// Offsets and translations are written in the skeleton's units.
Result<std::string> bvh_format(const Skeleton& skeleton, const Motion& motion);

// Writes BVH atomically.
Status bvh_write(const std::string& path, const Skeleton& skeleton, const Motion& motion,
                 bool overwrite = true);

}  // namespace tdbn
