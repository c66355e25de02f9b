#include "render/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace tdbn::viewer {
namespace {

double smoothstep(double a, double b, double x) {
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

// A capsule from a to b with radius r; s in [0, 1] along the axis chooses the weights.
void add_capsule(BodyMesh& mesh, const Vec3& a, const Vec3& b, double r, int driver, int parent_of_driver, int child) {
    const Vec3 axis = b - a;
    const double len = axis.norm();
    const Vec3 d = axis / len;
    const Vec3 helper = std::abs(d.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitX();
    const Vec3 u = d.cross(helper).normalized(), v = d.cross(u);
    constexpr int kAround = 10, kBody = 4, kCap = 3;  // ~3k vertices a body: software GL skins on one thread
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
    // Profile: (position along the axis in [-r, len + r], radius factor, normal's axial part).
    std::vector<std::array<double, 3>> rings;
    for (int i = kCap; i > 0; --i) {
        const double phi = std::numbers::pi / 2 * i / kCap;
        rings.push_back({-r * std::sin(phi), std::cos(phi), -std::sin(phi)});
    }
    for (int i = 0; i <= kBody; ++i) rings.push_back({len * i / kBody, 1.0, 0.0});
    for (int i = 1; i <= kCap; ++i) {
        const double phi = std::numbers::pi / 2 * i / kCap;
        rings.push_back({len + r * std::sin(phi), std::cos(phi), std::sin(phi)});
    }
    for (const auto& ring : rings) {
        const double s = std::clamp(ring[0] / len, 0.0, 1.0);
        double w_child = child >= 0 ? 0.5 * smoothstep(0.65, 1.0, s) : 0.0;
        double w_up = parent_of_driver >= 0 ? 0.5 * (1.0 - smoothstep(0.0, 0.35, s)) : 0.0;
        const double w_self = 1.0 - w_child - w_up;
        for (int k = 0; k < kAround; ++k) {
            const double theta = 2 * std::numbers::pi * k / kAround;
            const Vec3 radial = std::cos(theta) * u + std::sin(theta) * v;
            const Vec3 n = (radial * ring[1] + d * ring[2]).normalized();
            const Vec3 p = a + d * ring[0] + radial * (r * ring[1]);
            BodyVertex bv{};
            for (int c = 0; c < 3; ++c) {
                bv.position[c] = static_cast<float>(p[c]);
                bv.normal[c] = static_cast<float>(n[c]);
            }
            bv.joints[0] = static_cast<float>(driver);
            bv.joints[1] = static_cast<float>(std::max(child, 0));
            bv.joints[2] = static_cast<float>(std::max(parent_of_driver, 0));
            bv.weights[0] = static_cast<float>(w_self);
            bv.weights[1] = static_cast<float>(w_child);
            bv.weights[2] = static_cast<float>(w_up);
            mesh.vertices.push_back(bv);
        }
    }
    for (std::size_t i = 0; i + 1 < rings.size(); ++i)
        for (int k = 0; k < kAround; ++k) {
            const std::uint32_t a0 = base + static_cast<std::uint32_t>(i * kAround + k);
            const std::uint32_t a1 = base + static_cast<std::uint32_t>(i * kAround + (k + 1) % kAround);
            const std::uint32_t b0 = a0 + kAround, b1 = a1 + kAround;
            mesh.indices.insert(mesh.indices.end(), {a0, b0, a1, a1, b0, b1});
        }
}

double bone_radius(const std::string& name, double length) {
    double r = 0.18 * length;
    if (name.find("femur") != std::string::npos || name.find("tibia") != std::string::npos) r = 0.13 * length;
    return std::clamp(r, 0.018, 0.065);
}

}  // namespace

BodyMesh body_mesh_build(const Skeleton& s, const std::vector<Vec3>& rest, const std::vector<Vec3>& rest_ends) {
    BodyMesh mesh;
    // Children of each joint.
    std::vector<int> only_child(s.joint_count(), -1), child_count(s.joint_count(), 0);
    for (int j = 1; j < s.joint_count(); ++j) {
        ++child_count[s.parent(j)];
        only_child[s.parent(j)] = j;
    }
    for (int j = 1; j < s.joint_count(); ++j) {
        const int p = s.parent(j);
        const Vec3& a = rest[p];
        const Vec3& b = rest[j];
        const double len = (b - a).norm();
        if (len < 1e-3) continue;  // e.g. root to the hip joints, which start at the root
        // The segment p -> j moves with joint p; near j it blends into j's own bone when j
        // continues the chain, near p into p's parent's bone.
        const int grand = s.parent(p) >= 0 ? s.parent(p) : -1;
        add_capsule(mesh, a, b, bone_radius(s.joint_name(j), len), p, grand, child_count[j] > 0 ? j : -1);
    }
    int e = 0;
    for (int j = 0; j < s.joint_count(); ++j) {
        if (!s.has_end_site(j)) continue;
        const Vec3& a = rest[j];
        const Vec3& b = rest_ends[static_cast<std::size_t>(e++)];
        const double len = (b - a).norm();
        if (len < 1e-3) continue;
        add_capsule(mesh, a, b, bone_radius(s.joint_name(j), len), j, s.parent(j), -1);
    }
    return mesh;
}

void skin_matrices(const std::vector<Vec3>& pos, const std::vector<Mat3>& rot, const std::vector<Vec3>& rest, float* out) {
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
