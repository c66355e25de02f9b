#pragma once
// Poses <-> model feature vectors (method.md section 2).
// A feature vector holds, part by part (trunk, right arm, left arm, right leg, left leg by
// default), the root rotations RX RY RZ and every DOF of the part's bones, in ASF dof order,
// in degrees. Root translation is not modelled (the reference model walks in place) unless the
// layout asks for the root-motion channels of features/root_motion.h, which then follow the
// root's rotations at the end of its part. The default parts come from the skeleton's rig.

#include <string>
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
    int feature_count() const { return static_cast<int>(channel.size()); }
    bool has_root_motion() const { return root_motion_begin >= 0; }
};

// Builds the layout (`parts` empty: body_parts_from_rig); fails when a bone is missing from the
// skeleton or listed in two parts, or when `root_motion` is asked for and no part holds the root
// (or the root cannot carry it). `span`: the model's frame step, for the root-motion differences
// (root_motion_from_motion).
Result<FeatureLayout> feature_layout_build(const Skeleton& skeleton,
                                           const std::vector<BodyPart>& parts,
                                           bool root_motion = false, int span = 1);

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
