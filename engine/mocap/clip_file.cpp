#include "mocap/clip_file.h"

#include <cctype>

#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/motion_convert.h"

namespace tdbn {

bool clip_is_bvh(const std::string& path) {
    if (path.size() < 4) return false;
    std::string tail = path.substr(path.size() - 4);
    for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return tail == ".bvh";
}

bool skeleton_is_bvh(const Skeleton& skeleton) {
    return skeleton.convention() == EulerConvention::kFirstOutermost;
}

Status bvh_same_skeleton(const Skeleton& s, const Skeleton& clip, const std::string& source) {
    const std::string head = source + ": on another skeleton than the model's, so reading it " +
                             "would need retargeting, which tdbn does not do (";
    if (clip.joint_count() != s.joint_count())
        return Error{head + std::to_string(clip.joint_count()) + " joints, not " +
                     std::to_string(s.joint_count()) + ")"};
    const int root = rig_root_joint(s);
    for (int j = 0; j < s.joint_count(); ++j) {
        const std::string& name = s.joint_name(j);
        if (clip.joint_name(j) != name || clip.parent(j) != s.parent(j))
            return Error{head + "joint " + std::to_string(j) + " is " + clip.joint_name(j) +
                         " under " +
                         (clip.parent(j) < 0 ? "nothing" : clip.joint_name(clip.parent(j))) +
                         ", not " + name + ")"};
        bool same = clip.joint_channel_count(j) == s.joint_channel_count(j);
        for (int k = 0; same && k < s.joint_channel_count(j); ++k)
            same = clip.channel(clip.channel_begin(j) + k) == s.channel(s.channel_begin(j) + k);
        if (!same) return Error{head + "joint " + name + " has other channels)"};
        if (j != root && (clip.offset(j) - s.offset(j)).cwiseAbs().maxCoeff() > 1e-4)
            return Error{head + "joint " + name + " has another offset: its bone's length or " +
                         "direction differs; clips of one model share their bones)"};
    }
    return Ok{};
}

Result<Skeleton> skeleton_file_read(const std::string& path, double bvh_metres_per_unit) {
    if (!clip_is_bvh(path)) return asf_read(path);
    auto bvh = bvh_read(path, {.metres_per_unit = bvh_metres_per_unit, .max_frames = kMaxFrames});
    if (!bvh) return bvh.error();
    return std::move(bvh.value().skeleton);
}

Result<Motion> clip_read(const std::string& path, const Skeleton& skeleton, double amc_fps,
                         double bvh_metres_per_unit) {
    if (!clip_is_bvh(path) && !skeleton_is_bvh(skeleton))
        return amc_read(path, skeleton, {.fps = amc_fps});
    auto bytes = file_read_all(path);
    if (!bytes) return bytes.error();
    return clip_parse(bytes.value(), path, skeleton, amc_fps, bvh_metres_per_unit);
}

Result<Motion> clip_parse(std::string_view text, const std::string& path, const Skeleton& skeleton,
                          double amc_fps, double bvh_metres_per_unit) {
    if (!clip_is_bvh(path)) {
        if (skeleton_is_bvh(skeleton))
            return Error{path + ": an AMC clip needs an Acclaim (ASF) skeleton; skeleton '" +
                         skeleton.name() + "' was read from BVH: give BVH clips"};
        return amc_parse(text, skeleton, path, {.fps = amc_fps});
    }
    auto bvh = bvh_parse(text, path, {.metres_per_unit = bvh_metres_per_unit});
    if (!bvh) return bvh.error();
    if (skeleton_is_bvh(skeleton)) {
        if (auto st = bvh_same_skeleton(skeleton, bvh.value().skeleton, path); !st)
            return st.error();
        return std::move(bvh.value().motion);
    }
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
