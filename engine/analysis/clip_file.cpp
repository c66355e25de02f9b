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
    // Legs on joints of other names are another rig: reading the clip would be retargeting.
    const Skeleton& clip = bvh.value().skeleton;
    for (const Role r : roles_legs()) {
        const int a = skeleton.rig().joint(r), b = clip.rig().joint(r);
        if (a >= 0 && b >= 0 && skeleton.joint_name(a) != clip.joint_name(b))
            return Error{path + ": the clip is on another rig than skeleton '" + skeleton.name() +
                         "' (its " + std::string(role_name(r)) + " is " + clip.joint_name(b) +
                         ", the skeleton's " + skeleton.joint_name(a) +
                         "): reading it would need retargeting, which tdbn does not do"};
    }
    auto motion = acclaim_from_bvh(skeleton, bvh.value());
    if (!motion)
        return Error{path + ": cannot read its motion as skeleton '" + skeleton.name() +
                     "' channels: " + motion.error().message};
    return motion;
}

}  // namespace tdbn
