#include "render/body_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace tdbn::viewer {
namespace {

// Capsules between two joints of no one bone (their rest positions, i.e. the bones' starts),
// moving rigidly with a third: the chest across the shoulders.
struct Bridge {
    Role from, to, driver;
    double radius;
};
constexpr Bridge kBridges[] = {
    {Role::kLeftShoulder, Role::kRightShoulder, Role::kChest, 0.065},
};

bool is_above(const Skeleton& s, int ancestor, int j) {
    for (; j >= 0; j = s.parent(j))
        if (j == ancestor) return true;
    return false;
}

// Joint j lies strictly between the joints of roles a and b (a above b).
bool between(const Skeleton& s, Role a, Role b, int j) {
    const int ja = s.rig().joint(a), jb = s.rig().joint(b);
    return ja >= 0 && jb >= 0 && j != ja && j != jb && is_above(s, ja, j) && is_above(s, j, jb);
}

// Joint j lies below the joint of role a.
bool below(const Skeleton& s, Role a, int j) {
    const int ja = s.rig().joint(a);
    return ja >= 0 && j != ja && is_above(s, ja, j);
}

// Below the wrist: the branch of its first child is the fingers, the others thumbs.
BodySegment hand_branch(const Skeleton& s, int wrist, int j) {
    int child = j;
    while (s.parent(child) != wrist) child = s.parent(child);
    for (int k = wrist + 1; k < child; ++k)
        if (s.parent(k) == wrist) return BodySegment::kThumb;
    return BodySegment::kFingers;
}

double smoothstep(double a, double b, double x) {
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

BodyVertex vertex(const Vec3& p, const Vec3& n, const std::array<int, 3>& joints,
                  const std::array<double, 3>& weights) {
    BodyVertex v{};
    for (int c = 0; c < 3; ++c) {
        v.position[c] = static_cast<float>(p[c]);
        v.normal[c] = static_cast<float>(n[c]);
        v.joints[c] = static_cast<float>(std::max(joints[static_cast<std::size_t>(c)], 0));
        v.weights[c] = static_cast<float>(weights[static_cast<std::size_t>(c)]);
    }
    return v;
}

// Triangles between `rings` rings of `around` vertices each, from vertex `base` on.
void stitch(BodyMesh& mesh, std::uint32_t base, int rings, int around) {
    for (int i = 0; i + 1 < rings; ++i)
        for (int k = 0; k < around; ++k) {
            const std::uint32_t a0 = base + static_cast<std::uint32_t>(i * around + k);
            const std::uint32_t a1 =
                base + static_cast<std::uint32_t>(i * around + (k + 1) % around);
            const std::uint32_t b0 = a0 + static_cast<std::uint32_t>(around),
                                b1 = a1 + static_cast<std::uint32_t>(around);
            mesh.indices.insert(mesh.indices.end(), {a0, b0, a1, a1, b0, b1});
        }
}

// How finely a capsule is divided: vertices around, ring gaps along the body and in each cap.
struct CapsuleDetail {
    int around, body, cap;
};
constexpr int kMaxBody = 4, kMaxCap = 2;

// Limbs and neck (radius 4 cm and more) finest, the forearm and foot a little coarser, the
// hands, fingers and toes coarser still. Caps in two steps of 45 degrees: they are mostly inside
// the neighbouring bone, and where they show (knees, elbows) a few pixels across.
// Coarse: about a third of the triangles, for a body a couple of hundred pixels tall.
CapsuleDetail capsule_detail(double radius, BodyDetail detail) {
    const bool coarse = detail == BodyDetail::kCoarse;
    if (radius >= 0.04)
        return coarse ? CapsuleDetail{6, 2, 1} : CapsuleDetail{10, kMaxBody, kMaxCap};
    if (radius >= 0.031) return coarse ? CapsuleDetail{6, 1, 1} : CapsuleDetail{8, 3, 2};
    return coarse ? CapsuleDetail{4, 1, 1} : CapsuleDetail{6, 2, 2};
}

// The body's left-right axis in the rest pose, and another for bones that lie along it.
struct BodyAxes {
    Vec3 lateral, other;
};

// A capsule from a (radius r0) to b (radius r1), `width` times wider along the body's left-right
// axis (axes.lateral) than across it; the position along the axis chooses the weights:
// near b it blends into `child`'s bone, near a into `parent_of_driver`'s (-1: none).
void add_capsule(BodyMesh& mesh, const Vec3& a, const Vec3& b, double r0, double r1, double width,
                 int driver, int parent_of_driver, int child, BodyDetail body_detail,
                 const BodyAxes& axes) {
    const Vec3 axis = b - a;
    const double len = axis.norm();
    const Vec3 d = axis / len;
    const Vec3 helper = std::abs(d.dot(axes.lateral)) < 0.9 ? axes.lateral : axes.other;
    const Vec3 u = (helper - helper.dot(d) * d).normalized(),
               v = d.cross(u);  // u: across the body when the bone is not
    // Thin bones (hands, fingers, toes: a few pixels across) get fewer vertices around and along:
    // software GL pays for every triangle, however small, and at their size the facets do not show.
    const CapsuleDetail detail =
        capsule_detail(std::max(r0, r1) * std::max(width, 1.0), body_detail);
    const int kAround = detail.around, kBody = detail.body, kCap = detail.cap;
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
    // Profile: (position along the axis, radius, normal's axial part).
    std::array<std::array<double, 3>, 2 * kMaxCap + kMaxBody + 1> rings{};
    std::size_t n = 0;
    const double slope = (r0 - r1) / len;  // the body's normals lean towards the thinner end
    for (int i = kCap; i > 0; --i) {
        const double phi = std::numbers::pi / 2 * i / kCap;
        rings[n++] = {-r0 * std::sin(phi), r0 * std::cos(phi), -std::sin(phi)};
    }
    for (int i = 0; i <= kBody; ++i)
        rings[n++] = {len * i / kBody, r0 + (r1 - r0) * i / kBody, slope};
    for (int i = 1; i <= kCap; ++i) {
        const double phi = std::numbers::pi / 2 * i / kCap;
        rings[n++] = {len + r1 * std::sin(phi), r1 * std::cos(phi), std::sin(phi)};
    }
    for (std::size_t i = 0; i < n; ++i) {
        const auto& ring = rings[i];
        const double s = std::clamp(ring[0] / len, 0.0, 1.0);
        const double w_child = child >= 0 ? 0.5 * smoothstep(0.65, 1.0, s) : 0.0;
        const double w_up = parent_of_driver >= 0 ? 0.5 * (1.0 - smoothstep(0.0, 0.35, s)) : 0.0;
        const double cos_part =
            ring[2] == slope ? 1.0 : std::sqrt(std::max(0.0, 1.0 - ring[2] * ring[2]));
        for (int k = 0; k < kAround; ++k) {
            const double theta = 2 * std::numbers::pi * k / kAround;
            const Vec3 radial =
                width * std::cos(theta) * u + std::sin(theta) * v;  // on the ellipse
            const Vec3 outward =
                (std::cos(theta) / width * u + std::sin(theta) * v).normalized();  // its normal
            const Vec3 normal = (outward * cos_part + d * ring[2]).normalized();
            mesh.vertices.push_back(vertex(a + d * ring[0] + radial * ring[1], normal,
                                           {driver, child, parent_of_driver},
                                           {1.0 - w_child - w_up, w_child, w_up}));
        }
    }
    stitch(mesh, base, static_cast<int>(n), kAround);
}

// One bone of the trunk's tube.
struct TrunkBone {
    Vec3 a, b;
    double r0, r1, width;
    int joint;
};

// One tube along the trunk's bones (in order from the pelvis), capped at both ends. A ring a
// fraction f along bone k moves with bone k, blended linearly towards the bone before it
// (f < 1/2) or after it (f > 1/2), so the tube bends smoothly and shows no seam where they meet;
// the bottom cap (the pelvis) moves with `below`, the first bone's parent (the root).
void add_trunk(BodyMesh& mesh, const std::vector<TrunkBone>& bones, int below, BodyDetail detail,
               const BodyAxes& axes) {
    const bool coarse = detail == BodyDetail::kCoarse;
    const int kAround = coarse ? 8 : 12, kPerBone = coarse ? 2 : 3, kCap = coarse ? 2 : 3;
    struct Ring {
        Vec3 centre, d;
        double radius, width, axial;  // axial: the normal's part along d
        std::array<int, 3> joints;
        std::array<double, 3> weights;
    };
    std::vector<Ring> rings;
    const int n = static_cast<int>(bones.size());
    const auto weights_at = [&](int k, double f, Ring& r) {
        const int before = k > 0 ? bones[static_cast<std::size_t>(k - 1)].joint : below,
                  after = k + 1 < n ? bones[static_cast<std::size_t>(k + 1)].joint : -1;
        const double w_before = before >= 0 ? std::clamp(0.5 - f, 0.0, 1.0) : 0.0,
                     w_after = after >= 0 ? std::clamp(f - 0.5, 0.0, 1.0) : 0.0;
        r.joints = {bones[static_cast<std::size_t>(k)].joint, std::max(before, 0),
                    std::max(after, 0)};
        r.weights = {1.0 - w_before - w_after, w_before, w_after};
    };
    const TrunkBone& first = bones.front();
    const TrunkBone& last = bones.back();
    const Vec3 d0 = (first.b - first.a).normalized(), d1 = (last.b - last.a).normalized();
    for (int i = kCap; i > 0; --i) {
        const double phi = std::numbers::pi / 2 * i / kCap;
        Ring r{first.a - d0 * (0.6 * first.r0 * std::sin(phi)),
               d0,
               first.r0 * std::cos(phi),
               first.width,
               -std::sin(phi),
               {},
               {}};  // a flatter bottom
        weights_at(0, -0.5, r);
        rings.push_back(r);
    }
    for (int k = 0; k < n; ++k) {
        const TrunkBone& bone = bones[static_cast<std::size_t>(k)];
        const Vec3 d = (bone.b - bone.a).normalized();
        for (int i = 0; i < kPerBone + (k + 1 == n ? 1 : 0); ++i) {
            const double f = static_cast<double>(i) / kPerBone;
            // Where two bones meet, the ring faces halfway between them.
            const Vec3 facing = i == 0 && k > 0 ? (d + (bones[static_cast<std::size_t>(k - 1)].b -
                                                        bones[static_cast<std::size_t>(k - 1)].a)
                                                           .normalized())
                                                      .normalized()
                                                : d;
            Ring r{bone.a + f * (bone.b - bone.a),
                   facing,
                   bone.r0 + (bone.r1 - bone.r0) * f,
                   bone.width,
                   0.0,
                   {},
                   {}};
            weights_at(k, f, r);
            rings.push_back(r);
        }
    }
    for (int i = 1; i <= kCap; ++i) {
        const double phi = std::numbers::pi / 2 * i / kCap;
        Ring r{last.b + d1 * (last.r1 * std::sin(phi)),
               d1,
               last.r1 * std::cos(phi),
               last.width,
               std::sin(phi),
               {},
               {}};
        weights_at(n - 1, 1.0, r);
        rings.push_back(r);
    }
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const Ring& r : rings) {
        const Vec3 u = (axes.lateral - axes.lateral.dot(r.d) * r.d).normalized(), v = r.d.cross(u);
        const double radial_part = std::sqrt(std::max(0.0, 1.0 - r.axial * r.axial));
        for (int k = 0; k < kAround; ++k) {
            const double theta = 2 * std::numbers::pi * k / kAround;
            const Vec3 outward = (std::cos(theta) / r.width * u + std::sin(theta) * v).normalized();
            const Vec3 p =
                r.centre + r.radius * (r.width * std::cos(theta) * u + std::sin(theta) * v);
            mesh.vertices.push_back(vertex(p, (outward * radial_part + r.d * r.axial).normalized(),
                                           r.joints, r.weights));
        }
    }
    stitch(mesh, base, static_cast<int>(rings.size()), kAround);
}

// A sphere moving rigidly with `joint`.
void add_sphere(BodyMesh& mesh, const Vec3& centre, double r, int joint, BodyDetail detail) {
    const bool coarse = detail == BodyDetail::kCoarse;
    const int kAround = coarse ? 8 : 12, kStacks = coarse ? 5 : 8;
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int i = 0; i <= kStacks; ++i) {
        const double phi = std::numbers::pi * i / kStacks;  // from the top
        for (int k = 0; k < kAround; ++k) {
            const double theta = 2 * std::numbers::pi * k / kAround;
            const Vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi),
                         std::sin(phi) * std::sin(theta));
            mesh.vertices.push_back(
                vertex(centre + r * n, n, {joint, joint, joint}, {1.0, 0.0, 0.0}));
        }
    }
    stitch(mesh, base, kStacks + 1, kAround);
}

// A segment of joint `driver`'s bone from a to b (the trunk's bones are gathered into `trunk`).
void add_bone(BodyMesh& mesh, std::vector<TrunkBone>& trunk, const Skeleton& s, const Vec3& a,
              const Vec3& b, int driver, int parent_of_driver, int child, BodyDetail detail,
              const BodyAxes& axes, const BoneShape* shape) {
    const double len = (b - a).norm();
    if (shape && shape->kind == BoneShape::kTrunk) {
        trunk.push_back({a, b, shape->start_radius, shape->end_radius, shape->width, driver});
        return;
    }
    if (shape && shape->kind == BoneShape::kSphere) {
        add_sphere(mesh, a + shape->at * (b - a), shape->start_radius, driver, detail);
        return;
    }
    const double fallback = std::clamp(0.12 * len, 0.02, 0.06);
    add_capsule(mesh, a, b, shape ? shape->start_radius : fallback,
                shape ? shape->end_radius : fallback, shape ? shape->width : 1.0, driver,
                parent_of_driver, child, detail, axes);
}

// The rest pose's axis nearest the body's left-right line (from hip to hip; x when the rig has no
// hips), and the next axis, for bones along it.
BodyAxes body_axes(const Skeleton& s, const std::vector<Vec3>& rest) {
    const int l = s.rig().joint(Role::kLeftHip), r = s.rig().joint(Role::kRightHip);
    int k = 0;
    if (l >= 0 && r >= 0)
        (rest[static_cast<std::size_t>(l)] - rest[static_cast<std::size_t>(r)])
            .cwiseAbs()
            .maxCoeff(&k);
    return {Vec3::Unit(k), Vec3::Unit((k + 1) % 3)};
}

}  // namespace

// Radii in metres, after a slim adult: the thigh about 1.6 times as thick as the upper arm, a
// trunk about 30 cm across and 20 deep (its segments alike, so that they join without seams),
// a head of 21 cm.
const std::vector<BoneShape>& body_shapes() {
    using S = BodySegment;
    static const std::vector<BoneShape> shapes = {
        {S::kHipJoint, 0.08, 0.072},
        {S::kThigh, 0.07, 0.048},
        {S::kShin, 0.048, 0.035},
        {S::kFoot, 0.035, 0.03},
        {S::kToes, 0.028, 0.022},
        {S::kLowerBack, 0.095, 0.088, 1.6, BoneShape::kTrunk},
        {S::kUpperBack, 0.088, 0.105, 1.5, BoneShape::kTrunk},
        {S::kChest, 0.105, 0.09, 1.55, BoneShape::kTrunk},
        {S::kLowerNeck, 0.05, 0.045},
        {S::kUpperNeck, 0.045, 0.045},
        {S::kHead, 0.105, 0.105, 1.0, BoneShape::kSphere, 0.7},
        {S::kClavicle, 0.05, 0.048},
        {S::kUpperArm, 0.044, 0.037},
        {S::kForearm, 0.035, 0.028},
        {S::kWrist, 0.028, 0.026},
        {S::kHand, 0.03, 0.025},
        {S::kFingers, 0.02, 0.016},
        {S::kThumb, 0.016, 0.013},
    };
    return shapes;
}

BodySegment body_segment(const Skeleton& s, int j) {
    using S = BodySegment;
    const Rig& rig = s.rig();
    static constexpr std::pair<Role, BodySegment> kOwn[] = {
        {Role::kSpine, S::kLowerBack},       {Role::kChest, S::kChest},
        {Role::kNeck, S::kLowerNeck},        {Role::kHead, S::kHead},
        {Role::kLeftHip, S::kThigh},         {Role::kLeftKnee, S::kShin},
        {Role::kLeftAnkle, S::kFoot},        {Role::kLeftToe, S::kToes},
        {Role::kLeftShoulder, S::kUpperArm}, {Role::kLeftElbow, S::kForearm},
        {Role::kLeftWrist, S::kHand}};
    for (const auto& [role, segment] : kOwn)
        for (int side = 0; side < 2; ++side)
            if (const Role r = static_cast<int>(role) < 5 ? role : sided(role, side);
                rig.joint(r) == j)
                return segment;
    if (rig.joint(Role::kPelvis) == j) return S::kNone;
    if (between(s, Role::kPelvis, Role::kSpine, j)) return S::kLowerBack;
    if (between(s, Role::kSpine, Role::kChest, j)) return S::kUpperBack;
    if (between(s, Role::kChest, Role::kNeck, j)) return S::kLowerNeck;
    if (between(s, Role::kNeck, Role::kHead, j)) return S::kUpperNeck;
    for (int side = 0; side < 2; ++side) {
        const auto at = [side](Role left) { return sided(left, side); };
        if (between(s, Role::kPelvis, at(Role::kLeftHip), j)) return S::kHipJoint;
        if (between(s, at(Role::kLeftHip), at(Role::kLeftKnee), j)) return S::kThigh;
        if (between(s, at(Role::kLeftKnee), at(Role::kLeftAnkle), j)) return S::kShin;
        if (between(s, at(Role::kLeftAnkle), at(Role::kLeftToe), j)) return S::kFoot;
        if (below(s, at(Role::kLeftToe), j)) return S::kToes;
        if (between(s, Role::kChest, at(Role::kLeftShoulder), j)) return S::kClavicle;
        if (between(s, at(Role::kLeftShoulder), at(Role::kLeftElbow), j)) return S::kUpperArm;
        if (between(s, at(Role::kLeftElbow), at(Role::kLeftWrist), j)) return S::kWrist;
        if (below(s, at(Role::kLeftWrist), j))
            return hand_branch(s, rig.joint(at(Role::kLeftWrist)), j);
    }
    return S::kNone;
}

const BoneShape* body_shape(const Skeleton& s, int joint) {
    return segment_shape(body_segment(s, joint));
}

const BoneShape* segment_shape(BodySegment segment) {
    for (const BoneShape& shape : body_shapes())
        if (shape.segment == segment) return &shape;
    return nullptr;
}

BodyMesh body_mesh_build(const Skeleton& s, const std::vector<Vec3>& rest,
                         const std::vector<Vec3>& rest_ends, BodyDetail detail) {
    BodyMesh mesh;
    const BodyAxes axes = body_axes(s, rest);
    std::vector<TrunkBone> trunk;
    std::vector<int> child_count(static_cast<std::size_t>(s.joint_count()), 0);
    for (int j = 1; j < s.joint_count(); ++j) ++child_count[static_cast<std::size_t>(s.parent(j))];
    // Bone p runs from its joint to each child's: the segment p -> j moves with joint p; near j
    // it blends into j's own bone when j continues the chain, near p into p's parent's bone.
    // Joints above the rig's root (a BVH's static root under the hips) carry no body.
    std::vector<bool> above_root(static_cast<std::size_t>(s.joint_count()), false);
    for (int j = s.parent(rig_root_joint(s)); j >= 0; j = s.parent(j))
        above_root[static_cast<std::size_t>(j)] = true;
    const int pelvis = s.rig().joint(Role::kPelvis), spine = s.rig().joint(Role::kSpine);
    // A bone blends into its parent's near its start, unless the parent carries no body.
    const auto blend_parent = [&](int j) {
        const int p = s.parent(j);
        return p >= 0 && above_root[static_cast<std::size_t>(p)] ? -1 : p;
    };
    for (int j = 1; j < s.joint_count(); ++j) {
        const int p = s.parent(j);
        if (above_root[static_cast<std::size_t>(p)]) continue;
        if ((rest[j] - rest[p]).norm() < 1e-3)
            continue;        // e.g. root to the hip joints, which start at the root
        bool drawn = false;  // children that all start at the bone's end (thorax: the neck and both
                             // clavicles) make one segment
        for (int k = 1; k < j && !drawn; ++k)
            drawn = s.parent(k) == p && (rest[k] - rest[j]).norm() < 1e-4;
        if (drawn) continue;
        // The pelvis's bone up to the spine (a BVH's Hips -> Spine) is the lower back; its other
        // bones (to the hips) are thin; ASF skeletons start both at the pelvis.
        const bool lower_back = p == pelvis && (j == spine || rig_chain(s, j, spine).size() > 1);
        add_bone(mesh, trunk, s, rest[p], rest[j], p, blend_parent(p),
                 child_count[static_cast<std::size_t>(j)] > 0 ? j : -1, detail, axes,
                 lower_back ? segment_shape(BodySegment::kLowerBack) : body_shape(s, p));
    }
    int e = 0;
    for (int j = 0; j < s.joint_count(); ++j) {
        if (!s.has_end_site(j)) continue;
        const Vec3& b = rest_ends[static_cast<std::size_t>(e++)];
        if ((b - rest[j]).norm() < 1e-3) {
            // A head whose end site is at its joint (Bandai's): a head's length on along the neck.
            const int neck = s.parent(j);
            const BoneShape* head = segment_shape(BodySegment::kHead);
            if (j == s.rig().joint(Role::kHead) && neck >= 0 && head &&
                (rest[j] - rest[neck]).norm() > 1e-3)
                add_bone(mesh, trunk, s, rest[j],
                         rest[j] + 0.12 * (rest[j] - rest[neck]).normalized(), j, neck, -1, detail,
                         axes, head);
            continue;
        }
        add_bone(mesh, trunk, s, rest[j], b, j, blend_parent(j), -1, detail, axes,
                 body_shape(s, j));
    }
    if (!trunk.empty())
        add_trunk(mesh, trunk, blend_parent(trunk.front().joint), detail,
                  axes);  // bones in skeleton order: from the pelvis up
    for (const Bridge& b : kBridges) {
        const int from = s.rig().joint(b.from), to = s.rig().joint(b.to),
                  driver = s.rig().joint(b.driver);
        if (from >= 0 && to >= 0 && driver >= 0 && (rest[to] - rest[from]).norm() > 1e-3)
            add_capsule(mesh, rest[from], rest[to], b.radius, b.radius, 1.0, driver, -1, -1, detail,
                        axes);
    }
    return mesh;
}

void skin_matrices(const std::vector<Vec3>& pos, const std::vector<Mat3>& rot,
                   const std::vector<Vec3>& rest, float* out) {
    for (std::size_t j = 0; j < pos.size(); ++j) {
        const Vec3 t = pos[j] - rot[j] * rest[j];
        float* m = out + 16 * j;
        for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r) m[4 * c + r] = static_cast<float>(rot[j](r, c));
            m[4 * c + 3] = 0.0f;
        }
        for (int r = 0; r < 3; ++r) m[12 + r] = static_cast<float>(t[r]);
        m[15] = 1.0f;
    }
}

}  // namespace tdbn::viewer
