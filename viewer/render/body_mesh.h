#pragma once
// A procedural body for a skeleton: one capsule per bone segment (joint to child joint, or to
// its end site), built in the rest pose, every vertex weighted to up to three joints so that the
// GPU can skin it (vertex' = sum w_k S_k vertex). Near a joint the weights blend the two bones
// that meet there, so knees and elbows bend smoothly. No GL here: plain arrays.

#include <cstdint>
#include <vector>

#include "mocap/skeleton.h"

namespace tdbn::viewer {

struct BodyVertex {
    float position[3];  // rest pose, metres
    float normal[3];
    float joints[3];    // joint indices (as floats)
    float weights[3];   // sum to 1
};

struct BodyMesh {
    std::vector<BodyVertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles
};

// `rest` holds the rest-pose joint positions (metres) and `rest_ends` the end-site positions, as
// from fk_pose / fk_end_sites with every channel at zero.
BodyMesh body_mesh_build(const Skeleton& skeleton, const std::vector<Vec3>& rest, const std::vector<Vec3>& rest_ends);

// Skin matrices for a pose: S_j = [R_j | p_j - R_j p_rest_j], column-major 4x4 floats, one per
// joint, written into `out` (16 * joint_count floats). Rest-pose rotations are the identity.
void skin_matrices(const std::vector<Vec3>& positions, const std::vector<Mat3>& rotations,
                   const std::vector<Vec3>& rest, float* out);

}  // namespace tdbn::viewer
