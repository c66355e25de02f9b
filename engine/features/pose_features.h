#pragma once
// Poses <-> model feature vectors (method.md section 2).
// A feature vector holds, part by part (trunk, right arm, left arm, right leg, left leg by
// default), the root rotations RX RY RZ and every DOF of the part's bones, in ASF dof order,
// in degrees. Root translation is not modelled (the reference model walks in place) unless the
// layout asks for the root-motion channels of features/root_motion.h, which then follow the
// root's rotations at the end of its part. The default parts come from the skeleton's rig.
// "The root" is the rig's root joint (rig_root_joint): joints above it are not modelled, and
// translation channels are features of no joint (a BVH joint's position channels repeat its
// offset; the root's place is root motion): all of them decode to the training mean.
// Angles are the channels' own Euler angles (AngleEncoding::kEuler, the reference), or relative
// to each joint's mean rotation (kRelative), for rigs whose Euler angles wrap or meet gimbal lock.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "features/root_motion.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

struct BodyPart {
    std::string name;
    std::vector<std::string> bones;  // the root joint contributes its rotation channels only
};

// The five parts of method.md section 2 from the skeleton's rig (59 DOF for CMU skeletons):
// each leg the hip and every joint below it; each arm the shoulder, every joint below it and
// the joints between the chest and it (the clavicle); the trunk every other joint, the pelvis
// included. Joints in skeleton order, those without channels left out. Fails naming the roles
// missing (pelvis, chest, shoulders, hips).
Result<std::vector<BodyPart>> body_parts_from_rig(const Skeleton& skeleton);

// How many parts body_parts_from_rig makes.
inline constexpr int kRigBodyParts = 5;

// `configured` when it lists parts, else body_parts_from_rig.
Result<std::vector<BodyPart>> body_parts_resolve(const Skeleton& skeleton,
                                                 const std::vector<BodyPart>& configured);

// How the rotation features of a joint with three rotation channels hold its angles.
enum class AngleEncoding : std::uint8_t {
    kAuto,      // kRelative on a BVH skeleton, kEuler on an Acclaim one (angle_encoding_resolve)
    kEuler,     // the channels' own Euler angles, in degrees: the paper's features
    kRelative,  // the Euler angles (same order) of its rotation relative to a reference rotation,
                // its mean over the training data; the root's heading is removed first. Near
                // zero for any rest pose or axes, so no angle wraps or nears gimbal lock.
};

// "auto", "euler", "relative".
std::string_view angle_encoding_name(AngleEncoding e);
// The encoding called `name`, or nothing.
std::optional<AngleEncoding> angle_encoding_parse(std::string_view name);
// `configured`, with kAuto decided by the skeleton's kind.
AngleEncoding angle_encoding_resolve(AngleEncoding configured, const Skeleton& skeleton);

// A joint whose three rotation features are relative to a reference rotation (kRelative).
struct RelativeJoint {
    int joint = -1;
    std::array<int, 3> channel{};          // the skeleton channel of each angle, outermost first
    std::array<int, 3> axes{};             // their axes, as euler_to_matrix takes them
    std::array<int, 3> feature{};          // the feature holding each angle
    Mat3 reference = Mat3::Identity();     // the reference, in the joint's channel frame
    Vec3 reference_angles = Vec3::Zero();  // its Euler angles (kept in the model's fill)
    bool heading_free = false;             // the root: its heading about the vertical removed
};

// Marks a feature that is a root-motion channel rather than a skeleton channel.
inline constexpr int kRootMotionFeature = -1;

// Which skeleton channel feeds each feature, grouped by part.
struct FeatureLayout {
    std::vector<int> channel;     // feature index -> skeleton channel, or kRootMotionFeature
    std::vector<int> part_sizes;  // features per part, in order
    std::vector<std::string> part_names;
    int root_motion_begin = -1;  // first of the kRootMotionChannels root-motion features, or -1
    RootChannels root;           // where the root's channels are (used with root motion)
    int root_motion_span = 1;    // finite-difference span of the root-motion channels
    AngleEncoding angles = AngleEncoding::kEuler;  // resolved: kEuler or kRelative
    std::vector<RelativeJoint> relative;           // with kRelative, one per three-angle joint
    int feature_count() const { return static_cast<int>(channel.size()); }
    bool has_root_motion() const { return root_motion_begin >= 0; }
};

// Builds the layout (`parts` empty: body_parts_from_rig); fails when a bone is missing from the
// skeleton or listed in two parts, or when `root_motion` is asked for and no part holds the root
// (or the root cannot carry it). `span`: the model's frame step, for the root-motion differences
// (root_motion_from_motion). With kRelative the references are the identity until set.
Result<FeatureLayout> feature_layout_build(const Skeleton& skeleton,
                                           const std::vector<BodyPart>& parts,
                                           bool root_motion = false, int span = 1,
                                           AngleEncoding angles = AngleEncoding::kEuler);

// The mean rotation of each relative joint over every frame of `motions` (the rotation nearest
// the average of their matrices), written as Euler angles into those joints' channels of
// `frame`. Does nothing with kEuler. The joints are fitted on up to `threads` threads (the same
// numbers for any count).
void relative_references_fit(const FeatureLayout& layout, const std::vector<Motion>& motions,
                             Eigen::VectorXd& frame, int threads = 1);

// Takes each relative joint's reference from its channels in `frame` (the model's fill).
void relative_references_set(FeatureLayout& layout, std::span<const double> frame);

// In place: relative angles that a decoder wrote into their joints' channels, turned into the
// channels' own Euler angles (the branch nearest the reference's). Allocates nothing.
void relative_angles_to_channels(const FeatureLayout& layout, std::span<double> frame);

// "lfemur.RX", or "root.forward_speed" etc. for the root-motion features.
std::string feature_label(const Skeleton& skeleton, const FeatureLayout& layout, int feature);

// Features (feature_count x frames: degrees, and root-motion units) of every frame of `motion`.
Eigen::MatrixXd features_from_motion(const FeatureLayout& layout, const Motion& motion);

// Per-feature standardisation fitted on training frames: z = (x - mean) / sd, with the sample
// SD; a feature whose SD is below `guard` is encoded as 0 and decoded to its mean.
struct Normaliser {
    Eigen::VectorXd mean, sd;
    double guard = 1e-6;

    bool is_constant(int k) const { return sd[k] < guard; }
    Eigen::MatrixXd encode(const Eigen::MatrixXd& raw) const;
    Eigen::MatrixXd decode(const Eigen::MatrixXd& z) const;
};

// Fits mean and sample SD over all columns of all matrices.
Normaliser normaliser_fit(const std::vector<Eigen::MatrixXd>& feature_sets, double guard = 1e-6);

}  // namespace tdbn
