// ASF, AMC and BVH readers and writers on hand-written fixtures with hand-computed answers.
#include <doctest/doctest.h>

#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"
#include "test_support.h"

using namespace tdbn;

namespace {
Skeleton tiny_skeleton() {
    auto s = asf_read(test::fixture("tiny.asf"));
    REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
    return s.value();
}
Vec3 point(const Eigen::MatrixXd& pts, int index, int frame) {
    return pts.block<3, 1>(3 * index, frame);
}
}  // namespace

TEST_CASE("ASF fixture: joints in depth-first order, offsets, axes, DOFs, limits, units") {
    const Skeleton s = tiny_skeleton();
    REQUIRE(s.joint_count() == 5);
    CHECK(s.joint_name(0) == "root");
    CHECK(s.joint_name(1) == "hip");
    CHECK(s.joint_name(2) == "thigh");
    CHECK(s.joint_name(3) == "shin");
    CHECK(s.joint_name(4) == "spine");
    CHECK(s.parent(3) == 2);
    CHECK(s.parent(4) == 0);
    CHECK(s.offset(2).isApprox(Vec3(1, 0, 0)));   // thigh starts where hip ends
    CHECK(s.offset(3).isApprox(Vec3(0, -4, 0)));  // shin starts where thigh ends
    CHECK(s.has_end_site(3));
    CHECK(!s.has_end_site(2));
    CHECK(s.end_site(4).isApprox(Vec3(0, 2, 0)));
    CHECK(s.channel_count() == 6 + 2 + 1 + 3);
    CHECK(s.joint_channel_count(1) == 0);
    CHECK(s.channel_label(s.channel_begin(2) + 1) == "thigh.RZ");
    REQUIRE(s.channel_limit(s.channel_begin(2)).has_value());
    CHECK(s.channel_limit(s.channel_begin(2))->min == doctest::Approx(-160.0));
    CHECK(s.channel_limit(s.channel_begin(2) + 1)->max == doctest::Approx(70.0));
    CHECK(s.metres_per_unit() == doctest::Approx(0.0254 / 0.5));
    CHECK((s.axis(2) * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
}

TEST_CASE("ASF with CRLF line endings parses the same") {
    std::string text = file_read_all(test::fixture("tiny.asf")).value();
    std::string crlf;
    for (char c : text) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    auto s = asf_parse(crlf, "crlf.asf");
    REQUIRE(s.ok());
    CHECK(s.value().joint_count() == 5);
}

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

TEST_CASE("AMC write then parse gives the same values exactly") {
    const Skeleton s = tiny_skeleton();
    const Motion m = amc_read(test::fixture("tiny.amc"), s).value();
    auto again = amc_parse(amc_format(s, m), s, "again.amc");
    REQUIRE(again.ok());
    CHECK(again.value().values == m.values);
}

TEST_CASE("AMC in radians is converted to degrees") {
    const Skeleton s = tiny_skeleton();
    const std::string text =
        ":RADIANS\n1\nroot 0 0 0 3.14159265358979 0 0\nthigh 0 0\nshin 1.5707963267949\nspine 0 0 "
        "0\n";
    auto m = amc_parse(text, s, "rad.amc");
    REQUIRE(m.ok());
    CHECK(m.value().values(3, 0) == doctest::Approx(180.0));
    CHECK(m.value().values(s.channel_begin(3), 0) == doctest::Approx(90.0));
    CHECK(m.value().values(0, 0) == 0.0);  // translations are not scaled
}

TEST_CASE("BVH fixture: channel order outermost first, position channels replace the offset") {
    auto b = bvh_read(test::fixture("tiny.bvh"));
    REQUIRE_MESSAGE(b.ok(), (b.ok() ? "" : b.error().message));
    const BvhData& d = b.value();
    CHECK(d.skeleton.joint_count() == 2);
    CHECK(d.motion.frame_count() == 2);
    CHECK(d.motion.fps == doctest::Approx(30.0).epsilon(1e-4));
    const Eigen::MatrixXd pts = fk_motion_points(d.skeleton, d.motion);
    CHECK(point(pts, 1, 0).isApprox(Vec3(0, 0.9, 0)));
    CHECK(point(pts, 2, 0).isApprox(Vec3(0, 0.8, 0)));
    CHECK(point(pts, 1, 1).isApprox(Vec3(0.1, 1.0, 0), 1e-12));
    CHECK(point(pts, 2, 1).isApprox(Vec3(0.1, 1.1, 0), 1e-12));
}

TEST_CASE("ASF/AMC -> BVH -> reload and -> AMC again keep the joint positions") {
    const Skeleton s = tiny_skeleton();
    const Motion m = amc_read(test::fixture("tiny.amc"), s).value();
    const BvhData bvh = bvh_from_acclaim(s, m, 0.01).value();
    auto text = bvh_format(bvh.skeleton, bvh.motion);
    REQUIRE(text.ok());
    auto reloaded = bvh_parse(text.value(), "round.bvh", {.metres_per_unit = 0.01});
    REQUIRE_MESSAGE(reloaded.ok(), (reloaded.ok() ? "" : reloaded.error().message));
    const Eigen::MatrixXd a = fk_motion_points(s, m);
    const Eigen::MatrixXd b = fk_motion_points(reloaded.value().skeleton, reloaded.value().motion);
    REQUIRE(a.rows() == b.rows());
    CHECK((a - b).cwiseAbs().maxCoeff() < 1e-9);
    auto back = acclaim_from_bvh(s, reloaded.value());
    REQUIRE_MESSAGE(back.ok(), (back.ok() ? "" : back.error().message));
    CHECK((fk_motion_points(s, back.value()) - a).cwiseAbs().maxCoeff() < 1e-9);
    CHECK((back.value().values - m.values).cwiseAbs().maxCoeff() < 1e-7);
}

TEST_CASE("BVH import refuses a skeleton that does not match") {
    const Skeleton s = tiny_skeleton();
    auto b = bvh_read(test::fixture("tiny.bvh"));
    REQUIRE(b.ok());
    auto m = acclaim_from_bvh(s, b.value());
    REQUIRE(!m.ok());
    CHECK(m.error().message.find("no joint 'root'") != std::string::npos);
}

TEST_CASE("resampling 120 -> 40 fps keeps every third frame; 120 -> 240 interpolates") {
    const Skeleton s = tiny_skeleton();
    Motion m;
    m.fps = 120.0;
    m.values.resize(s.channel_count(), 10);
    for (int f = 0; f < 10; ++f) m.values.col(f).setConstant(f * 1.0);
    const Motion down = motion_resample(s, m, 40.0);
    REQUIRE(down.frame_count() == 4);
    CHECK(down.fps == 40.0);
    CHECK(down.values(5, 3) == doctest::Approx(9.0));
    const Motion up = motion_resample(s, m, 240.0);
    REQUIRE(up.frame_count() == 19);
    CHECK(up.values(4, 1) == doctest::Approx(0.5));
    // Rotations interpolate the short way round 180.
    m.values(4, 0) = 179.0;
    m.values(4, 1) = -179.0;
    CHECK(motion_resample(s, m, 240.0).values(4, 1) == doctest::Approx(180.0));
}
