#include "mocap/skeleton.h"

#include <cmath>
#include <unordered_set>

#include "core/text_scanner.h"

namespace tdbn {

std::string_view channel_name(Channel c) {
    static constexpr std::string_view kNames[] = {"TX", "TY", "TZ", "RX", "RY", "RZ"};
    return kNames[static_cast<int>(c)];
}

std::string Skeleton::channel_label(int c) const {
    return names_[channel_joint_[c]] + "." + std::string(channel_name(channels_[c]));
}

int Skeleton::find_joint(std::string_view name) const {
    for (int j = 0; j < joint_count(); ++j)
        if (names_[j] == name) return j;
    return -1;
}

int Skeleton::find_channel(std::string_view joint, Channel c) const {
    const int j = find_joint(joint);
    if (j < 0) return -1;
    for (int k = channel_begin_[j]; k < channel_begin_[j + 1]; ++k)
        if (channels_[k] == c) return k;
    return -1;
}

int Skeleton::find_channel(std::string_view label) const {
    const std::size_t dot = label.rfind('.');
    if (dot == std::string_view::npos) return -1;
    for (Channel c :
         {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz})
        if (channel_name(c) == label.substr(dot + 1)) return find_channel(label.substr(0, dot), c);
    return -1;
}

SkeletonDesc Skeleton::describe() const {
    SkeletonDesc d;
    d.name = name_;
    d.metres_per_unit = metres_per_unit_;
    d.convention = convention_;
    d.rig = rig_.assigned;
    for (int j = 0; j < joint_count(); ++j) {
        JointDesc jd;
        jd.name = names_[j];
        jd.parent = parents_[j];
        jd.offset = offsets_[j];
        jd.axis = axes_[j];
        bool any_limit = false;
        for (int c = channel_begin_[j]; c < channel_begin_[j + 1]; ++c) {
            jd.channels.push_back(channels_[c]);
            any_limit = any_limit || limits_[c].has_value();
        }
        if (any_limit)
            for (int c = channel_begin_[j]; c < channel_begin_[j + 1]; ++c)
                jd.limits.push_back(limits_[c].value_or(ChannelLimit{}));
        if (has_end_site_[j]) jd.end_site = end_sites_[j];
        d.joints.push_back(std::move(jd));
    }
    return d;
}

namespace {
bool finite3(const Vec3& v) { return v.allFinite(); }
}  // namespace

Result<Skeleton> skeleton_build(const SkeletonDesc& desc, const std::string& source) {
    auto fail = [&](const std::string& what) { return Error{source + ": " + what}; };
    const int n = static_cast<int>(desc.joints.size());
    if (n == 0) return fail("skeleton has no joints");
    if (n > kMaxJoints)
        return fail("skeleton has " + std::to_string(n) + " joints, more than " +
                    std::to_string(kMaxJoints));
    if (!(desc.metres_per_unit > 0.0) || !std::isfinite(desc.metres_per_unit))
        return fail("length unit must be positive");
    if (!(desc.metres_per_unit >= kMinUnitMetres && desc.metres_per_unit <= kMaxUnitMetres))
        return fail("a length unit of " + short_number(desc.metres_per_unit) + " m is outside " +
                    short_number(kMinUnitMetres) + ".." + short_number(kMaxUnitMetres) + " m");
    Skeleton s;
    s.name_ = desc.name;
    s.metres_per_unit_ = desc.metres_per_unit;
    s.convention_ = desc.convention;
    std::unordered_set<std::string> seen;
    s.channel_begin_.push_back(0);
    for (int j = 0; j < n; ++j) {
        const JointDesc& jd = desc.joints[j];
        if (jd.name.empty()) return fail("joint " + std::to_string(j) + " has no name");
        if (!seen.insert(jd.name).second) return fail("duplicate joint name '" + jd.name + "'");
        if (j == 0 && jd.parent != -1) return fail("the first joint must be the root");
        if (j > 0 && (jd.parent < 0 || jd.parent >= j))
            return fail("joint '" + jd.name + "' has an invalid parent (cycle or missing link)");
        if (!finite3(jd.offset)) return fail("joint '" + jd.name + "' has a non-finite offset");
        if (!jd.axis.allFinite() ||
            (jd.axis * jd.axis.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6)
            return fail("joint '" + jd.name + "' has an axis frame that is not a rotation");
        if (static_cast<int>(jd.channels.size()) > kMaxJointChannels)
            return fail("joint '" + jd.name + "' has more than 6 channels");
        if (!jd.limits.empty() && jd.limits.size() != jd.channels.size())
            return fail("joint '" + jd.name + "' has " + std::to_string(jd.limits.size()) +
                        " limits for " + std::to_string(jd.channels.size()) + " channels");
        unsigned mask = 0;
        for (std::size_t k = 0; k < jd.channels.size(); ++k) {
            const unsigned bit = 1u << static_cast<int>(jd.channels[k]);
            if (mask & bit)
                return fail("joint '" + jd.name + "' lists channel " +
                            std::string(channel_name(jd.channels[k])) + " twice");
            mask |= bit;
            s.channels_.push_back(jd.channels[k]);
            s.channel_joint_.push_back(j);
            if (jd.limits.empty()) {
                s.limits_.emplace_back();
            } else {
                const ChannelLimit& l = jd.limits[k];
                if (std::isnan(l.min) || std::isnan(l.max) || l.min > l.max)
                    return fail("joint '" + jd.name + "' has an invalid limit");
                s.limits_.emplace_back(l);
            }
        }
        if (jd.end_site && !finite3(*jd.end_site))
            return fail("joint '" + jd.name + "' has a non-finite end site");
        s.names_.push_back(jd.name);
        s.parents_.push_back(jd.parent);
        s.offsets_.push_back(jd.offset);
        s.axes_.push_back(jd.axis);
        s.end_sites_.push_back(jd.end_site.value_or(Vec3::Zero()));
        s.has_end_site_.push_back(jd.end_site ? 1 : 0);
        s.channel_begin_.push_back(static_cast<int>(s.channels_.size()));
    }
    auto rig = rig_resolve(s, desc.rig, source);
    if (!rig) return rig.error();
    s.rig_ = std::move(rig).value();
    return s;
}

Result<Skeleton> skeleton_with_rig(const Skeleton& skeleton,
                                   const std::vector<RoleAssignment>& assigned,
                                   const std::string& source) {
    if (assigned.empty()) return skeleton;
    SkeletonDesc d = skeleton.describe();
    d.rig = assigned;
    return skeleton_build(d, source);
}

}  // namespace tdbn
