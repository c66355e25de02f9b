#pragma once
// Conversions between the Acclaim (ASF/AMC) and BVH kinds of skeleton, and frame-rate resampling.

#include <string>

#include "core/result.h"
#include "mocap/bvh_io.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// The same joints as an Acclaim skeleton, as BVH: identity axis frames, offsets and translations
// scaled to `metres_per_unit_out` (0.01: centimetres), root X/Y/Zposition + Z/Y/Xrotation and
// Z/Y/Xrotation on every other joint, angles chosen continuous from frame to frame. Fails when
// the scaled skeleton or motion does not fit a double (offsets or values of 1e308 and the like).
Result<BvhData> bvh_from_acclaim(const Skeleton& asf, const Motion& motion,
                                 double metres_per_unit_out = 0.01);

// AMC channel values for `asf` that reproduce the BVH motion, matching joints by name. The BVH's
// rest pose may be the ASF's (as bvh_from_acclaim writes it) or have every bone along its ASF
// axis frame (as CMU's BVH conversions, e.g. 16_15.bvh, do). Fails when a joint with DOFs has no
// BVH counterpart, the rest poses differ by more than `tolerance_m` both ways, or a converted
// value is not finite.
Result<Motion> acclaim_from_bvh(const Skeleton& asf, const BvhData& bvh, double tolerance_m = 1e-3);

// BVH text of `motion`: on a BVH skeleton in its own hierarchy, offsets, channel order and unit,
// so that it plays on the rig it was read from; on an Acclaim one converted by bvh_from_acclaim
// to `metres_per_unit_out`.
Result<std::string> motion_bvh_text(const Skeleton& skeleton, const Motion& motion,
                                    double metres_per_unit_out = 0.01);

// AMC text of `motion`; fails on a BVH skeleton (an AMC file needs its ASF skeleton file).
Result<std::string> motion_amc_text(const Skeleton& skeleton, const Motion& motion);

// Frames motion_resample(motion, fps) gives, or an Error when `fps` is outside kMinFps..kMaxFps
// or the result would hold more than kMaxResampledValues values: check this where a rate enters.
Result<int> motion_resample_frames(const Motion& motion, double fps);

// Linear resampling to `fps` (rotations along the shorter way round). The first frame is kept;
// the last output frame is the last one not after the input's end. Requires
// motion_resample_frames(motion, fps) to succeed.
Motion motion_resample(const Skeleton& skeleton, const Motion& motion, double fps);

}  // namespace tdbn
