// The body built from the table of shapes, on the bundled model's CMU skeleton: limbs as thick
// as their bones (a thigh thicker than an upper arm), a head, and a trunk wider than deep.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "gait/gait_model.h"
#include "mocap/forward_kinematics.h"
#include "render/body_mesh.h"

using namespace tdbn;
using namespace tdbn::viewer;

namespace {

struct RestBody {
    Skeleton skeleton;
    std::vector<Vec3> rest, ends;
    BodyMesh mesh;
};

RestBody rest_body() {
    auto model = gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn");
    REQUIRE(model);
    RestBody b{model.value().skeleton, {}, {}, {}};
    const int n = b.skeleton.joint_count();
    b.rest.resize(static_cast<std::size_t>(n));
    std::vector<Mat3> rotations(static_cast<std::size_t>(n));
    const std::vector<double> zero(static_cast<std::size_t>(b.skeleton.channel_count()), 0.0);
    fk_pose(b.skeleton, zero, b.rest, rotations);
    b.ends.resize(static_cast<std::size_t>(end_site_count(b.skeleton)));
    fk_end_sites(b.skeleton, b.rest, rotations, b.ends);
    b.mesh = body_mesh_build(b.skeleton, b.rest, b.ends);
    return b;
}

// The largest distance from the line through joints a and c of the vertices that move only with
// joint `driver` (their first weight 1), in the middle third of the segment.
double thickness(const RestBody& b, int driver, int a, int c) {
    const Vec3 p = b.rest[static_cast<std::size_t>(a)],
               d = (b.rest[static_cast<std::size_t>(c)] - p).normalized();
    const double len = (b.rest[static_cast<std::size_t>(c)] - p).norm();
    double r = 0;
    for (const BodyVertex& v : b.mesh.vertices) {
        if (static_cast<int>(v.joints[0]) != driver || v.weights[0] < 0.999f) continue;
        const Vec3 q(v.position[0], v.position[1], v.position[2]);
        const double t = (q - p).dot(d);
        if (t < len / 3 || t > 2 * len / 3) continue;
        r = std::max(r, (q - p - t * d).norm());
    }
    return r;
}

}  // namespace

TEST_CASE("the body's shapes: a thigh thicker than an upper arm, a head, a trunk wider than deep") {
    const RestBody b = rest_body();
    const Skeleton& s = b.skeleton;
    const int femur = s.find_joint("lfemur"), tibia = s.find_joint("ltibia"),
              humerus = s.find_joint("lhumerus"), radius = s.find_joint("lradius");
    REQUIRE(femur >= 0);
    REQUIRE(humerus >= 0);
    const double thigh = thickness(b, femur, femur, tibia),
                 upper_arm = thickness(b, humerus, humerus, radius);
    MESSAGE("thigh radius " << thigh << " m, upper arm " << upper_arm << " m");
    // The middle of the bone: halfway between the table's radii at its ends.
    const BoneShape* shape = body_shape(s, femur);
    REQUIRE(shape != nullptr);
    CHECK(shape->segment == BodySegment::kThigh);
    CHECK(thigh == doctest::Approx(0.5 * (shape->start_radius + shape->end_radius)).epsilon(0.03));
    CHECK(upper_arm < 0.75 * thigh);
    // The head: a sphere of vertices moving with the head joint, about 21 cm across.
    const int head = s.find_joint("head");
    REQUIRE(head >= 0);
    double lo = 1e9, hi = -1e9;
    for (const BodyVertex& v : b.mesh.vertices)
        if (static_cast<int>(v.joints[0]) == head)
            lo = std::min(lo, static_cast<double>(v.position[1])),
            hi = std::max(hi, static_cast<double>(v.position[1]));
    CHECK(hi - lo > 0.18);
    // The trunk: vertices moving (mostly) with the spine, wider left to right than front to back.
    const int lower = s.find_joint("lowerback"), upper = s.find_joint("upperback"),
              thorax = s.find_joint("thorax");
    double x0 = 1e9, x1 = -1e9, z0 = 1e9, z1 = -1e9;
    for (const BodyVertex& v : b.mesh.vertices) {
        const int j = static_cast<int>(v.joints[0]);
        if ((j != lower && j != upper && j != thorax) || v.weights[0] < 0.5f) continue;
        if (v.position[1] < b.rest[static_cast<std::size_t>(upper)].y() ||
            v.position[1] > b.rest[static_cast<std::size_t>(thorax)].y())
            continue;
        x0 = std::min(x0, static_cast<double>(v.position[0])),
        x1 = std::max(x1, static_cast<double>(v.position[0]));
        z0 = std::min(z0, static_cast<double>(v.position[2])),
        z1 = std::max(z1, static_cast<double>(v.position[2]));
    }
    MESSAGE("chest " << x1 - x0 << " m across, " << z1 - z0 << " m deep");
    CHECK(x1 - x0 > 0.25);
    CHECK(x1 - x0 > 1.3 * (z1 - z0));
    // Every vertex's weights sum to 1.
    for (const BodyVertex& v : b.mesh.vertices)
        REQUIRE(v.weights[0] + v.weights[1] + v.weights[2] == doctest::Approx(1.0f).epsilon(1e-5));
}

TEST_CASE("the coarse body: about a third of the triangles, the same extent and skinning") {
    const RestBody b = rest_body();
    const BodyMesh coarse = body_mesh_build(b.skeleton, b.rest, b.ends, BodyDetail::kCoarse);
    const std::size_t full_triangles = b.mesh.indices.size() / 3,
                      coarse_triangles = coarse.indices.size() / 3;
    MESSAGE("triangles: full " << full_triangles << ", coarse " << coarse_triangles);
    CHECK(coarse_triangles * 100 < full_triangles * 40);
    CHECK(coarse_triangles * 100 > full_triangles * 15);
    const auto extent = [](const BodyMesh& m) {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
        for (const BodyVertex& v : m.vertices)
            for (int k = 0; k < 3; ++k)
                lo[k] = std::min(lo[k], double{v.position[k]}),
                hi[k] = std::max(hi[k], double{v.position[k]});
        return std::pair{lo, hi};
    };
    const auto [lo, hi] = extent(b.mesh);
    const auto [clo, chi] = extent(coarse);
    CHECK((clo - lo).cwiseAbs().maxCoeff() < 0.02);
    CHECK((chi - hi).cwiseAbs().maxCoeff() < 0.02);
    std::vector<char> drives(static_cast<std::size_t>(b.skeleton.joint_count()), 0),
        coarse_drives = drives;
    for (const BodyVertex& v : b.mesh.vertices) drives[static_cast<std::size_t>(v.joints[0])] = 1;
    for (const BodyVertex& v : coarse.vertices) {
        CHECK(v.weights[0] + v.weights[1] + v.weights[2] == doctest::Approx(1.0f));
        coarse_drives[static_cast<std::size_t>(v.joints[0])] = 1;
    }
    CHECK(coarse_drives == drives);  // every bone of the full body is there
    for (std::uint32_t i : coarse.indices) REQUIRE(i < coarse.vertices.size());
}
