#include "analysis/clip_file.h"

#include <cctype>

#include "mocap/amc_io.h"
#include "mocap/bvh_io.h"
#include "mocap/motion_convert.h"

namespace tdbn {

bool clip_is_bvh(const std::string& path) {
    if (path.size() < 4) return false;
    std::string tail = path.substr(path.size() - 4);
    for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return tail == ".bvh";
}

Result<Motion> clip_read(const std::string& path, const Skeleton& skeleton, double amc_fps,
                         double bvh_metres_per_unit) {
    if (!clip_is_bvh(path)) return amc_read(path, skeleton, {.fps = amc_fps});
    auto bvh = bvh_read(path, {.metres_per_unit = bvh_metres_per_unit});
    if (!bvh) return bvh.error();
    auto motion = acclaim_from_bvh(skeleton, bvh.value());
    if (!motion)
        return Error{path + ": cannot read its motion as skeleton '" + skeleton.name() +
                     "' channels: " + motion.error().message};
    return motion;
}

}  // namespace tdbn
