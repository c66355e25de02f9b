#pragma once
// Skeleton: an immutable joint hierarchy built from a validated description.
// Raw descriptions (SkeletonDesc) come from the ASF or BVH readers; skeleton_build() checks them
// and lays them out flat: joint 0 is the root, every parent index is smaller than its child's.
//
// Kinematic model (used by forward_kinematics.h), column vectors, rest frames world-aligned:
//   R_j = R_parent * C_j * M_j * C_j^T            (C_j: the joint's local axis frame)
//   p_j = p_parent + R_parent * offset_j, each translation channel replacing its offset component
// M_j composes the joint's rotation channels: in Acclaim files the first listed rotation is
// applied first (M = R_last ... R_first); in BVH files the first listed is outermost.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "core/rotation.h"
#include "mocap/rig.h"

namespace tdbn {

// One degree of freedom. Translations are in file length units, rotations in degrees.
enum class Channel : std::uint8_t { kTx, kTy, kTz, kRx, kRy, kRz };

// "TX", "RY", ...
std::string_view channel_name(Channel c);
inline bool channel_is_rotation(Channel c) { return c >= Channel::kRx; }
inline int channel_axis(Channel c) { return static_cast<int>(c) % 3; }

// How a joint's rotation channels compose (see the header comment).
enum class EulerConvention : std::uint8_t { kFirstAppliedFirst, kFirstOutermost };

// Allowed range of one channel, from the ASF `limits` field.
struct ChannelLimit {
    double min = 0.0, max = 0.0;
};

// One joint as a reader found it, before validation.
struct JointDesc {
    std::string name;
    int parent = -1;                   // index into SkeletonDesc::joints; -1 only for the root
    Vec3 offset = Vec3::Zero();        // from the parent joint, file units, rest frame
    Mat3 axis = Mat3::Identity();      // local axis frame C
    std::vector<Channel> channels;     // in file order
    std::vector<ChannelLimit> limits;  // empty, or one per channel
    std::optional<Vec3> end_site;      // tip of a leaf segment, from this joint, file units
};

// A whole skeleton as a reader found it.
struct SkeletonDesc {
    std::string name;
    std::vector<JointDesc> joints;
    double metres_per_unit = 1.0;  // CMU ASF `length 0.45`: 0.0254 / 0.45 = 0.05644 m
    EulerConvention convention = EulerConvention::kFirstAppliedFirst;
    std::vector<RoleAssignment> rig;  // roles named by the data description (mocap/rig.h)
};

// Immutable, validated, flat skeleton. Cheap to copy (a few small vectors).
class Skeleton {
  public:
    Skeleton() = default;

    int joint_count() const { return static_cast<int>(names_.size()); }
    int channel_count() const { return static_cast<int>(channels_.size()); }
    const std::string& name() const { return name_; }
    const std::string& joint_name(int j) const { return names_[j]; }
    int parent(int j) const { return parents_[j]; }
    const Vec3& offset(int j) const { return offsets_[j]; }
    const Mat3& axis(int j) const { return axes_[j]; }
    bool has_end_site(int j) const { return has_end_site_[j] != 0; }
    const Vec3& end_site(int j) const { return end_sites_[j]; }
    // Channels of joint j occupy [channel_begin(j), channel_begin(j + 1)) of a frame vector.
    int channel_begin(int j) const { return channel_begin_[j]; }
    int joint_channel_count(int j) const { return channel_begin_[j + 1] - channel_begin_[j]; }
    Channel channel(int c) const { return channels_[c]; }
    int channel_joint(int c) const { return channel_joint_[c]; }
    // "lfemur.RX"
    std::string channel_label(int c) const;
    const std::optional<ChannelLimit>& channel_limit(int c) const { return limits_[c]; }
    double metres_per_unit() const { return metres_per_unit_; }
    EulerConvention convention() const { return convention_; }
    // Index of the joint called `name`, or -1.
    int find_joint(std::string_view name) const;
    // Index of the channel `joint.channel` (e.g. "Hand_R", Channel::kRz), or -1.
    int find_channel(std::string_view joint, Channel c) const;
    // Index of the channel labelled like channel_label ("rhand.RZ"), or -1.
    int find_channel(std::string_view label) const;
    // The description this skeleton was built from (for writers and model files).
    SkeletonDesc describe() const;
    // The joint of each role, found when the skeleton was built (mocap/rig.h).
    const Rig& rig() const { return rig_; }

  private:
    friend Result<Skeleton> skeleton_build(const SkeletonDesc& desc, const std::string& source);
    std::string name_;
    std::vector<std::string> names_;
    std::vector<int> parents_;
    std::vector<Vec3> offsets_;
    std::vector<Mat3> axes_;
    std::vector<Vec3> end_sites_;
    std::vector<std::uint8_t> has_end_site_;
    std::vector<int> channel_begin_;  // joint_count + 1 entries
    std::vector<Channel> channels_;
    std::vector<int> channel_joint_;
    std::vector<std::optional<ChannelLimit>> limits_;
    double metres_per_unit_ = 1.0;
    EulerConvention convention_ = EulerConvention::kFirstAppliedFirst;
    Rig rig_;
};

// Upper bounds that keep absurd files from exhausting memory.
inline constexpr int kMaxJoints = 1024;
inline constexpr int kMaxJointChannels = 6;
// Metres per file length unit: from a micrometre to a kilometre (ASF units, BVH options, models).
inline constexpr double kMinUnitMetres = 1e-6, kMaxUnitMetres = 1000.0;

// Validates `desc` (one root first, parents precede children, unique non-empty names, at most one
// channel of each kind per joint, finite numbers, orthonormal axes, a unit of kMinUnitMetres to
// kMaxUnitMetres, roles that name known roles and joints) and builds, resolving the rig.
// `source` prefixes error messages (usually the file path).
Result<Skeleton> skeleton_build(const SkeletonDesc& desc, const std::string& source = "skeleton");

// `skeleton` with the roles of `assigned` named over those it has (the data description's
// "rig"); itself when `assigned` is empty.
Result<Skeleton> skeleton_with_rig(const Skeleton& skeleton,
                                   const std::vector<RoleAssignment>& assigned,
                                   const std::string& source);

}  // namespace tdbn
