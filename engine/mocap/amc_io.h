#pragma once
// Acclaim AMC motion reader and writer.
// Format: optional '#' comments, keywords (:FULLY-SPECIFIED, :DEGREES or :RADIANS), then frames:
// a line with the frame number (consecutive), then one line per bone with DOFs: the bone name and
// as many values as the ASF gives it, in its `dof` order. Angles are stored in degrees in Motion.

#include <string>
#include <string_view>

#include "core/result.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

struct AmcReadOptions {
    double fps =
        120.0;  // AMC files do not record their rate; CMU captures are 120 fps; kMinFps..kMaxFps
    int max_frames = kMaxFrames;  // refuses absurd files before allocating for them
};

// Parses AMC text for `skeleton`. `source` names the text in errors. Refuses text whose last line
// has no line end (a file cut inside its last value), and values that overflow in degrees.
Result<Motion> amc_parse(std::string_view text, const Skeleton& skeleton, const std::string& source,
                         const AmcReadOptions& options = {});

// Reads and parses the AMC file at `path`.
Result<Motion> amc_read(const std::string& path, const Skeleton& skeleton,
                        const AmcReadOptions& options = {});

// AMC text of `motion` (degrees, frames numbered from 1, bones in skeleton order).
std::string amc_format(const Skeleton& skeleton, const Motion& motion);

// Writes `motion` as AMC to `path` atomically.
Status amc_write(const std::string& path, const Skeleton& skeleton, const Motion& motion,
                 bool overwrite = true);

}  // namespace tdbn
