#pragma once
// A procedural body for a skeleton, from one table of shapes by bone: a tapered capsule per bone
// segment (joint to child joint, or to its end site) as thick as that bone is (a thigh thicker
// than an upper arm), one tube for the trunk (pelvis, waist and chest, wider than deep), a
// sphere for the head, and a capsule across the shoulders. Built in the rest pose, every vertex
// weighted to up to three joints so that the GPU can skin it (vertex' = sum w_k S_k vertex).
// Near a joint the weights blend the two bones that meet there, so knees and elbows bend
// smoothly. What a bone is (a thigh, a clavicle...) comes from the skeleton's rig; bones the
// table has no shape for get a radius from their length. No GL here.

#include <cstdint>
#include <vector>

#include "mocap/skeleton.h"

namespace tdbn::viewer {

struct BodyVertex {
    float position[3];  // rest pose, metres
    float normal[3];
    float joints[3];   // joint indices (as floats)
    float weights[3];  // sum to 1
};

struct BodyMesh {
    std::vector<BodyVertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles
};

// What the bone of a joint (from the joint to its children) is, from the rig's roles: the joint
// of a role, or one between two roles (CMU's lhipjoint between the pelvis and the hip, upperback
// between the spine and the chest, lwrist between the elbow and the wrist), or below the wrist
// (the first branch the fingers, the others thumbs) or the toe.
enum class BodySegment {
    kNone,
    kHipJoint,
    kThigh,
    kShin,
    kFoot,
    kToes,
    kLowerBack,
    kUpperBack,
    kChest,
    kLowerNeck,
    kUpperNeck,
    kHead,
    kClavicle,
    kUpperArm,
    kForearm,
    kWrist,
    kHand,
    kFingers,
    kThumb,
};

// The segment of joint `joint`'s bone.
BodySegment body_segment(const Skeleton& skeleton, int joint);

// A bone's shape: radii (metres) at its start and its end, `width` times wider across the body
// (left to right) than front to back; or part of the trunk (one tube along all the trunk's
// bones, bending smoothly where they meet); or a sphere (the head) of the start radius around a
// point `at` of the way along the bone.
struct BoneShape {
    enum Kind { kCapsule, kTrunk, kSphere };
    BodySegment segment;
    double start_radius, end_radius;
    double width = 1.0;
    Kind kind = kCapsule;
    double at = 0.5;
};

// The table the body is built from, one shape per segment.
const std::vector<BoneShape>& body_shapes();
// The shape of joint `joint`'s bone, or nullptr when the table has none.
const BoneShape* body_shape(const Skeleton& skeleton, int joint);
// The table's shape for `segment`, or nullptr.
const BoneShape* segment_shape(BodySegment segment);

// How finely the body is divided: full, or coarse (about a third of the triangles) for a body
// drawn small, where software GL would spend its time setting up triangles of a few pixels.
enum class BodyDetail { kFull, kCoarse };

// `rest` holds the rest-pose joint positions (metres) and `rest_ends` the end-site positions, as
// from fk_pose / fk_end_sites with every channel at zero.
BodyMesh body_mesh_build(const Skeleton& skeleton, const std::vector<Vec3>& rest,
                         const std::vector<Vec3>& rest_ends, BodyDetail detail = BodyDetail::kFull);

// Skin matrices for a pose: S_j = [R_j | p_j - R_j p_rest_j], column-major 4x4 floats, one per
// joint, written into `out` (16 * joint_count floats). Rest-pose rotations are the identity.
void skin_matrices(const std::vector<Vec3>& positions, const std::vector<Mat3>& rotations,
                   const std::vector<Vec3>& rest, float* out);

}  // namespace tdbn::viewer
