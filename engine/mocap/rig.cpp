#include "mocap/rig.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "mocap/skeleton.h"

namespace tdbn {
namespace {

// The role table: names and the stems each role is found by, most specific first (rig.h).
struct RoleRow {
    std::string_view name;
    std::vector<std::string_view> stems;  // normalised (lower case, no separators)
};

const std::array<RoleRow, kRoleCount>& role_table() {
    static const std::array<RoleRow, kRoleCount> kTable = {{
        {"pelvis", {"hips", "pelvis", "root", "hip"}},
        {"spine", {"lowerback", "spine", "spine1", "abdomen"}},
        {"chest", {"thorax", "chest", "upperchest"}},
        {"neck", {"lowerneck", "neck", "neck1"}},
        {"head", {"head"}},
        {"left_hip", {"femur", "upleg", "upperleg", "thigh", "hip"}},
        {"left_knee", {"tibia", "lowerleg", "leg", "knee", "shin", "calf"}},
        {"left_ankle", {"ankle", "foot"}},
        {"left_toe", {"toes", "toebase", "toe", "ball", "foot"}},
        {"left_shoulder", {"humerus", "upperarm", "arm", "shoulder"}},
        {"left_elbow", {"radius", "forearm", "lowerarm", "elbow"}},
        {"left_wrist", {"hand", "wrist"}},
        {"right_hip", {"femur", "upleg", "upperleg", "thigh", "hip"}},
        {"right_knee", {"tibia", "lowerleg", "leg", "knee", "shin", "calf"}},
        {"right_ankle", {"ankle", "foot"}},
        {"right_toe", {"toes", "toebase", "toe", "ball", "foot"}},
        {"right_shoulder", {"humerus", "upperarm", "arm", "shoulder"}},
        {"right_elbow", {"radius", "forearm", "lowerarm", "elbow"}},
        {"right_wrist", {"hand", "wrist"}},
    }};
    return kTable;
}

// Lower case, without a namespace prefix ("mixamorig:") and without separators.
std::string normalised(std::string_view name) {
    if (const std::size_t colon = name.rfind(':'); colon != std::string_view::npos)
        name = name.substr(colon + 1);
    std::string out;
    for (char c : name)
        if (c != '_' && c != '-' && c != '.' && c != ' ')
            out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    return out;
}

// Whether `n` is `stem` with the side marked as a prefix or a suffix (side -1: no side).
bool matches(const std::string& n, std::string_view stem, int side) {
    if (side < 0) return n == stem;
    const std::array<std::string_view, 2> marks =
        side == 0 ? std::array<std::string_view, 2>{"left", "l"}
                  : std::array<std::string_view, 2>{"right", "r"};
    for (std::string_view m : marks) {
        if (n.size() != m.size() + stem.size()) continue;
        const std::string_view v(n);
        if ((v.substr(0, m.size()) == m && v.substr(m.size()) == stem) ||
            (v.substr(0, stem.size()) == stem && v.substr(stem.size()) == m))
            return true;
    }
    return false;
}

int side_of(int role) {
    if (role < 5) return -1;
    return role < 5 + kSideStride ? 0 : 1;
}

// The first joint (not yet taken) whose name matches the role's first stem any joint matches.
int detect(const std::vector<std::string>& names, int role, const std::vector<char>& taken) {
    for (std::string_view stem : role_table()[static_cast<std::size_t>(role)].stems)
        for (std::size_t j = 0; j < names.size(); ++j)
            if (!taken[j] && matches(names[j], stem, side_of(role))) return static_cast<int>(j);
    return -1;
}

bool is_above(const Skeleton& s, int ancestor, int j) {
    for (; j >= 0; j = s.parent(j))
        if (j == ancestor) return true;
    return false;
}

// The nearest joint above both `a` and `b`.
int common_ancestor(const Skeleton& s, int a, int b) {
    for (int j = s.parent(a); j >= 0; j = s.parent(j))
        if (is_above(s, j, b)) return j;
    return -1;
}

std::vector<Vec3> rest_positions(const Skeleton& s) {
    std::vector<Vec3> p(static_cast<std::size_t>(s.joint_count()), Vec3::Zero());
    for (int j = 1; j < s.joint_count(); ++j)
        p[static_cast<std::size_t>(j)] = p[static_cast<std::size_t>(s.parent(j))] + s.offset(j);
    return p;
}

}  // namespace

std::string_view role_name(Role role) { return role_table()[static_cast<std::size_t>(role)].name; }

std::optional<Role> role_parse(std::string_view name) {
    for (int r = 0; r < kRoleCount; ++r)
        if (role_table()[static_cast<std::size_t>(r)].name == name) return static_cast<Role>(r);
    return std::nullopt;
}

std::string role_names_listed() {
    std::string out;
    for (int r = 0; r < kRoleCount; ++r)
        out += (r ? ", " : "") + std::string(role_table()[static_cast<std::size_t>(r)].name);
    return out;
}

std::vector<Role> roles_all() {
    std::vector<Role> out;
    for (int r = 0; r < kRoleCount; ++r) out.push_back(static_cast<Role>(r));
    return out;
}

std::vector<Role> roles_legs() {
    std::vector<Role> out;
    for (int side = 0; side < 2; ++side)
        for (Role r : {Role::kLeftHip, Role::kLeftKnee, Role::kLeftAnkle, Role::kLeftToe})
            out.push_back(sided(r, side));
    return out;
}

Result<Rig> rig_resolve(const Skeleton& s, const std::vector<RoleAssignment>& assigned,
                        const std::string& source) {
    Rig rig;
    rig.assigned = assigned;
    std::vector<std::string> names;
    for (int j = 0; j < s.joint_count(); ++j) names.push_back(normalised(s.joint_name(j)));
    std::vector<char> taken(names.size(), 0);
    std::array<bool, kRoleCount> given{};
    for (const RoleAssignment& a : assigned) {
        const auto role = role_parse(a.role);
        if (!role)
            return Error{source + ": rig: unknown role '" + a.role +
                         "' (roles: " + role_names_listed() + ")"};
        const int j = s.find_joint(a.joint);
        if (j < 0)
            return Error{source + ": rig: " + a.role + " names joint '" + a.joint +
                         "', which skeleton '" + s.name() + "' lacks"};
        rig.joints[static_cast<std::size_t>(*role)] = j;
        given[static_cast<std::size_t>(*role)] = true;
        taken[static_cast<std::size_t>(j)] = 1;
    }
    // The sides first (the pelvis's stem "hip" must not take a hip), the pelvis last.
    std::array<int, kRoleCount> order{};
    for (int r = 0; r < kRoleCount; ++r)
        order[static_cast<std::size_t>(r)] = r < kRoleCount - 5 ? r + 5 : kRoleCount - 1 - r;
    for (int r : order) {
        if (given[static_cast<std::size_t>(r)]) continue;
        const int j = detect(names, r, taken);
        rig.joints[static_cast<std::size_t>(r)] = j;
        if (j >= 0) taken[static_cast<std::size_t>(j)] = 1;
    }
    if (!rig.has(Role::kPelvis)) rig.joints[static_cast<std::size_t>(Role::kPelvis)] = 0;
    if (!rig.has(Role::kChest) && rig.has(Role::kLeftShoulder) && rig.has(Role::kRightShoulder))
        rig.joints[static_cast<std::size_t>(Role::kChest)] =
            common_ancestor(s, rig.joint(Role::kLeftShoulder), rig.joint(Role::kRightShoulder));
    return rig;
}

Status rig_require(const Skeleton& s, const std::vector<Role>& roles, const std::string& what) {
    std::string missing;
    for (Role r : roles)
        if (!s.rig().has(r)) missing += (missing.empty() ? "" : ", ") + std::string(role_name(r));
    if (missing.empty()) return Ok{};
    return Error{"skeleton '" + s.name() + "' has no joint for the roles " + missing +
                 ", needed for " + what +
                 ": name them in the data description, e.g. \"rig\": {\"left_ankle\": "
                 "\"<joint>\"}, or name the joints in a convention the tool detects (CMU lfemur, "
                 "ltibia, lfoot, ltoes; LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase with or "
                 "without mixamorig:; UpperLeg_L, LowerLeg_L, Foot_L, Toes_L; l_hip, l_knee, "
                 "l_ankle, l_toe)"};
}

std::vector<int> rig_chain(const Skeleton& s, int ancestor, int descendant) {
    std::vector<int> out;
    if (ancestor < 0 || descendant < 0) return out;
    for (int j = descendant; j >= 0; j = s.parent(j)) {
        out.push_back(j);
        if (j == ancestor) {
            std::reverse(out.begin(), out.end());
            return out;
        }
    }
    return {};
}

int rig_flexion_channel(const Skeleton& s, int joint) {
    const Rig& rig = s.rig();
    if (joint < 0 || !rig.has(Role::kLeftHip) || !rig.has(Role::kRightHip)) return -1;
    const std::vector<Vec3> rest = rest_positions(s);
    const Vec3 lateral = rest[static_cast<std::size_t>(rig.joint(Role::kLeftHip))] -
                         rest[static_cast<std::size_t>(rig.joint(Role::kRightHip))];
    if (lateral.norm() < 1e-12) return -1;
    int best = -1;
    double best_dot = -1;
    for (int c = s.channel_begin(joint); c < s.channel_begin(joint + 1); ++c) {
        if (!channel_is_rotation(s.channel(c))) continue;
        const double d =
            std::abs((s.axis(joint).col(channel_axis(s.channel(c)))).dot(lateral.normalized()));
        if (d > best_dot + 1e-9) best = c, best_dot = d;
    }
    return best;
}

int rig_heading_channel(const Skeleton& s) {
    const int pelvis = s.rig().joint(Role::kPelvis);
    if (pelvis < 0) return -1;
    int best = -1;
    double best_dot = -1;
    for (int c = s.channel_begin(pelvis); c < s.channel_begin(pelvis + 1); ++c) {
        if (!channel_is_rotation(s.channel(c))) continue;
        const double d = std::abs(s.axis(pelvis)(1, channel_axis(s.channel(c))));
        if (d > best_dot + 1e-9) best = c, best_dot = d;
    }
    return best;
}

std::string rig_describe(const Skeleton& s) {
    std::string out, missing;
    for (int r = 0; r < kRoleCount; ++r) {
        const Role role = static_cast<Role>(r);
        const std::string name(role_name(role));
        if (!s.rig().has(role)) {
            missing += (missing.empty() ? "" : ", ") + name;
            continue;
        }
        out += "  " + name + std::string(name.size() < 16 ? 16 - name.size() : 1, ' ') +
               s.joint_name(s.rig().joint(role)) + "\n";
    }
    if (!missing.empty()) out += "  missing: " + missing + "\n";
    return out;
}

int rig_root_joint(const Skeleton& s) {
    const int pelvis = s.rig().joint(Role::kPelvis);
    if (pelvis <= 0) return 0;
    int translations = 0;
    for (int c = s.channel_begin(pelvis); c < s.channel_begin(pelvis + 1); ++c)
        translations += channel_is_rotation(s.channel(c)) ? 0 : 1;
    return translations == 3 ? pelvis : 0;
}

}  // namespace tdbn
