#pragma once
// Rig: the joints the tool reads by what they do (the pelvis, the left ankle...), resolved to
// joint indices once, when a skeleton is built (skeleton_build), so that body parts, leg IK,
// metrics, plots and meshes take indices and never a bone name.
//
// A role is found by the joint's name, compared without case, without a namespace prefix
// ("mixamorig:") and without '_', '-', '.' and spaces, against the stems of the role table in
// rig.cpp, in order (the first stem any joint matches wins); a side is a prefix or a suffix
// "l"/"left" or "r"/"right". The conventions covered (left side shown):
//   role       CMU ASF    MotionBuilder/Mixamo/CMU BVH   Bandai Namco   l_hip-style
//   hip        lfemur     LeftUpLeg                      UpperLeg_L     l_hip
//   knee       ltibia     LeftLeg                        LowerLeg_L     l_knee
//   ankle      lfoot      LeftFoot                       Foot_L         l_ankle
//   toe        ltoes      LeftToeBase                    Toes_L         l_toe
//   shoulder   lhumerus   LeftArm                        UpperArm_L     l_shoulder
//   elbow      lradius    LeftForeArm                    LowerArm_L     l_elbow
//   wrist      lhand      LeftHand                       Hand_L         l_wrist
// The wrist is the joint that bends the hand (CMU's lhand, after its lwrist twist). Trunk roles:
// pelvis (root, Hips, pelvis; else joint 0), spine (lowerback, Spine), chest (thorax, Chest;
// else the nearest joint above both shoulders), neck (lowerneck, Neck), head (head, Head).
// Names given in the data description (RoleAssignment) take precedence over detection.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace tdbn {

class Skeleton;

// The roles, trunk first, then the left side, then the right side in the same order.
enum class Role : std::uint8_t {
    kPelvis,
    kSpine,
    kChest,
    kNeck,
    kHead,
    kLeftHip,
    kLeftKnee,
    kLeftAnkle,
    kLeftToe,
    kLeftShoulder,
    kLeftElbow,
    kLeftWrist,
    kRightHip,
    kRightKnee,
    kRightAnkle,
    kRightToe,
    kRightShoulder,
    kRightElbow,
    kRightWrist,
};
inline constexpr int kRoleCount = 19;
// Roles of one side: the left role plus kSideStride is the right one.
inline constexpr int kSideStride = 7;

// Side 0 is the left, 1 the right.
inline Role sided(Role left_role, int side) {
    return static_cast<Role>(static_cast<int>(left_role) + kSideStride * side);
}

// "pelvis", "left_ankle", ... (the names the data description's "rig" takes).
std::string_view role_name(Role role);
// The role called `name`, or nothing.
std::optional<Role> role_parse(std::string_view name);
// Every role name, comma-separated (for messages).
std::string role_names_listed();

// A role named to a joint by the data description ("left_ankle": "Foot_L").
struct RoleAssignment {
    std::string role, joint;
};

// Joint index per role, -1 where the skeleton has no joint for it.
struct Rig {
    std::array<int, kRoleCount> joints = filled();
    // Roles given by name rather than detected (kept with the skeleton and in model files).
    std::vector<RoleAssignment> assigned;

    int joint(Role r) const { return joints[static_cast<std::size_t>(r)]; }
    bool has(Role r) const { return joint(r) >= 0; }

  private:
    static std::array<int, kRoleCount> filled() {
        std::array<int, kRoleCount> a{};
        a.fill(-1);
        return a;
    }
};

// Finds every role of `skeleton` by its joint names, then applies `assigned`; fails on an unknown
// role or a joint the skeleton lacks. `source` prefixes the message.
Result<Rig> rig_resolve(const Skeleton& skeleton, const std::vector<RoleAssignment>& assigned,
                        const std::string& source);

// Ok when the skeleton has a joint for every role of `roles`; else an error that lists the
// missing roles, says that `what` needs them and how to name them in the data description.
Status rig_require(const Skeleton& skeleton, const std::vector<Role>& roles,
                   const std::string& what);
// Every role.
std::vector<Role> roles_all();
// The roles of both legs (hip, knee, ankle, toe).
std::vector<Role> roles_legs();

// The joints from `ancestor` down to `descendant`, both included, root side first; empty when
// `ancestor` is not above `descendant` (or either is -1).
std::vector<int> rig_chain(const Skeleton& skeleton, int ancestor, int descendant);

// The rotation channel of `joint` that bends it forward and back: the one whose axis, in the rest
// pose, is nearest the body's left-right line (left hip to right hip); -1 when the joint has no
// rotation channel or the rig lacks the hips. For CMU skeletons, RX.
int rig_flexion_channel(const Skeleton& skeleton, int joint);

// The pelvis's rotation channel whose axis, in the rest pose, is nearest the vertical (its
// heading; CMU root.RY), or -1.
int rig_heading_channel(const Skeleton& skeleton);

// The joint that carries the body's place in the world: the pelvis when it has all three
// translation channels (a BVH whose root is a static joint above the hips, as in the Bandai Namco
// files), else the root, joint 0. Root motion, the root's features and the in-place pose use it.
int rig_root_joint(const Skeleton& skeleton);

// One line per role found, "  left_ankle  lfoot", and a line listing the missing ones.
std::string rig_describe(const Skeleton& skeleton);

}  // namespace tdbn
