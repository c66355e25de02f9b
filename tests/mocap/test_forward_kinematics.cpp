// Forward kinematics (mocap/forward_kinematics.h) against hand-computed positions, and ASF/AMC
// against the BVH of the same CMU take.
#include <doctest/doctest.h>

#include <filesystem>

#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"
#include "support/mocap_fixtures.h"
#include "test_support.h"

using namespace tdbn;
using namespace tdbn::test;
namespace fs = std::filesystem;

TEST_CASE("AMC fixture and forward kinematics agree with hand-computed positions") {
    const Skeleton s = tiny_skeleton();
    auto m = amc_read(test::fixture("tiny.amc"), s);
    REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
    REQUIRE(m.value().frame_count() == 3);
    CHECK(m.value().fps == 120.0);
    const Eigen::MatrixXd pts = fk_motion_points(s, m.value());
    const double u = s.metres_per_unit();
    // Points: joints root hip thigh shin spine, then end sites of shin and spine.
    CHECK(point(pts, 0, 0).isApprox(Vec3(1, 2, 3) * u));
    CHECK(point(pts, 2, 0).isApprox(Vec3(2, 2, 3) * u));
    CHECK(point(pts, 3, 0).isApprox(Vec3(2, -2, 3) * u));
    CHECK(point(pts, 5, 0).isApprox(Vec3(2, -6, 3) * u));
    CHECK(point(pts, 6, 0).isApprox(Vec3(1, 4, 3) * u));
    // Frame 2: root RY 90, thigh RX 90 about its local x, which the axis frame turns into world y.
    CHECK(point(pts, 2, 1).isApprox(Vec3(1, 2, 2) * u, 1e-12));
    CHECK(point(pts, 3, 1).isApprox(Vec3(1, -2, 2) * u, 1e-12));
    CHECK(point(pts, 5, 1).isApprox(Vec3(1, -6, 2) * u, 1e-12));
    // Frame 3: shin RX 90 swings the foot forward; spine RZ 90 tips it to -x. Bones out of order.
    CHECK(point(pts, 5, 2).isApprox(Vec3(1, -4, -4) * u, 1e-12));
    CHECK(point(pts, 6, 2).isApprox(Vec3(-2, 0, 0) * u, 1e-12));
}

TEST_CASE("16_15: ASF/AMC joint positions match the BVH of the same take at every 4th frame") {
    auto dir = test::cmu_dir("16");
    if (!dir) return;
    const std::string d16 = *dir + "/16/";
    auto skel = asf_read(d16 + "16.asf");
    REQUIRE(skel.ok());
    auto amc = amc_read(d16 + "16_15.amc", skel.value());
    REQUIRE(amc.ok());
    auto bvh = bvh_read(d16 + "16_15.bvh", {.metres_per_unit = 0.01});
    REQUIRE(bvh.ok());
    REQUIRE(bvh.value().motion.frame_count() == amc.value().frame_count());
    const NamedPoints a = named_points(skel.value(), amc.value(), 4);
    const NamedPoints b = named_points(bvh.value().skeleton, bvh.value().motion, 4);
    double worst = 0.0;
    std::string worst_name;
    int compared = 0;
    for (std::size_t kb = 0; kb < b.names.size(); ++kb) {
        const auto it = std::find(a.names.begin(), a.names.end(), b.names[kb]);
        REQUIRE_MESSAGE(it != a.names.end(), "BVH joint " << b.names[kb] << " not in the ASF");
        const std::size_t ka = it - a.names.begin();
        for (std::size_t f = 0; f < a.frames.size(); ++f) {
            const double err = (a.frames[f][ka] - b.frames[f][kb]).norm();
            if (err > worst) {
                worst = err;
                worst_name = b.names[kb];
            }
            ++compared;
        }
    }
    std::printf("16_15 FK vs BVH: %d joint-frames compared, largest error %.4f mm (%s)\n", compared,
                worst * 1000.0, worst_name.c_str());
    CHECK(compared == static_cast<int>(b.names.size()) * 118);
    CHECK(worst < 0.05e-3);
}
