#pragma once
// Poses <-> model feature vectors (method.md section 2).
// A feature vector holds, part by part (trunk, right arm, left arm, right leg, left leg by
// default), the root rotations RX RY RZ and every DOF of the part's bones, in ASF dof order,
// in degrees. Root translation is not modelled (the reference model walks in place).

#include <string>
#include <vector>

#include "core/result.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

struct BodyPart {
    std::string name;
    std::vector<std::string> bones;  // "root" contributes its rotation channels only
};

// The five parts of method.md section 2 (59 DOF for CMU skeletons).
std::vector<BodyPart> body_parts_reference();

// Which skeleton channel feeds each feature, grouped by part.
struct FeatureLayout {
    std::vector<int> channel;           // feature index -> skeleton channel
    std::vector<int> part_sizes;        // features per part, in order
    std::vector<std::string> part_names;
    int feature_count() const { return static_cast<int>(channel.size()); }
};

// Builds the layout; fails when a bone is missing from the skeleton or listed in two parts.
Result<FeatureLayout> feature_layout_build(const Skeleton& skeleton, const std::vector<BodyPart>& parts);

// Features (feature_count x frames, degrees) of every frame of `motion`.
Eigen::MatrixXd features_from_motion(const FeatureLayout& layout, const Motion& motion);

// Frames of the skeleton from features: modelled channels from `features`, every other channel
// from `fill` (a full frame: the training mean, root X and Z translation 0).
Motion motion_from_features(const FeatureLayout& layout, const Eigen::MatrixXd& features,
                            const Eigen::VectorXd& fill, double fps);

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
