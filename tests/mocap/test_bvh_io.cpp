// BVH reading and writing (mocap/bvh_io.h): the fixture, ASF/AMC through BVH and back, a skeleton
// that does not match, cut and corrupted files, and every CMU file round-tripped.
#include <doctest/doctest.h>

#include <filesystem>

#include "mocap/bvh_io.h"
#include "mocap/motion_convert.h"
#include "support/mocap_fixtures.h"
#include "test_support.h"

using namespace tdbn;
using namespace tdbn::test;
namespace fs = std::filesystem;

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

TEST_CASE("BVH cut at every byte: only the complete file is accepted") {
    const std::string full = read_fixture("tiny.bvh");
    const std::size_t last_value = full.find_last_not_of("\n\r ");
    for (std::size_t n = 0; n < last_value; ++n) {
        auto r = bvh_parse(full.substr(0, n), "cut.bvh");
        REQUIRE_MESSAGE(!r.ok(), "accepted a BVH cut at byte " << n);
        check_error_format(r.error(), "cut.bvh");
    }
}

TEST_CASE("BVH corrupted tokens") {
    const std::string t = read_fixture("tiny.bvh");
    expect_error(parse_bvh, "", "ends inside HIERARCHY");
    expect_error(parse_bvh,
                 replace_once(t, "CHANNELS 3 Zrotation Xrotation Yrotation",
                              "CHANNELS 3 Zrotation Wrotation Yrotation"),
                 "unknown channel 'Wrotation'");
    expect_error(parse_bvh, replace_once(t, "CHANNELS 3", "CHANNELS 99"), "outside 0..6");
    expect_error(parse_bvh, replace_once(t, "OFFSET 0 -10 0", "OFFSET 0 -10 zero"), "found 'zero'");
    expect_error(parse_bvh, replace_once(t, "0 100 0 90 0 0 90 0 0", "0 100 0 90 0 0 90 0"),
                 "has 8 values");
    expect_error(parse_bvh, replace_once(t, "Frames: 2", "Frames: 3") + std::string(40, '\n'),
                 "before all frames are read");
    expect_error(
        parse_bvh, replace_once(t, "Frames: 2", "Frames: 3"),
        "Frames: 3 is more than the 42 bytes after it can hold (at most 2 frames of 9 channels)");
    expect_error(parse_bvh, replace_once(t, "Frames: 2", "Frames: 1"), "data after the last frame");
    expect_error(parse_bvh, replace_once(t, "Frame Time: 0.0333333", "Frame Time: 0"),
                 "frame time must be positive");
    expect_error(parse_bvh, replace_once(t, "JOINT knee", "JOINT hips"),
                 "duplicate joint name 'hips'");
    expect_error(parse_bvh, replace_once(t, "Frames: 2", "Frames: 99999999999"), "frame count");
}

TEST_CASE("a BVH frame count is bounded by what the file holds, before anything is allocated") {
    // 60 joints of 6 channels claiming 9,999,999 frames in a few kilobytes: 28 GB if believed.
    std::string text =
        "HIERARCHY\nROOT j0\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
        "Zrotation Xrotation Yrotation\n";
    for (int j = 1; j < 60; ++j)
        text += "JOINT j" + std::to_string(j) +
                "\n{\n  OFFSET 0 1 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
                "Xrotation Yrotation\n";
    text += "End Site\n{\n  OFFSET 0 1 0\n}\n";
    for (int j = 0; j < 60; ++j) text += "}\n";
    text += "MOTION\nFrames: 9999999\nFrame Time: 0.0083333\n";
    for (int c = 0; c < 360; ++c) text += c ? " 0" : "0";
    text += "\n";
    auto r = bvh_parse(text, "huge.bvh");
    REQUIRE(!r.ok());
    const std::size_t frames_line =
        1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("Frames:")), '\n');
    CHECK(r.error().message == "huge.bvh:" + std::to_string(frames_line) +
                                   ": Frames: 9999999 is more than the 720 bytes after it can hold "
                                   "(at most 1 frames of 360 channels)");
    // The same file with the true count reads.
    auto one = bvh_parse(replace_once(text, "Frames: 9999999", "Frames: 1"), "one.bvh");
    REQUIRE_MESSAGE(one.ok(), (one.ok() ? "" : one.error().message));
    CHECK(one.value().motion.frame_count() == 1);
}

TEST_CASE("BVH: a last line without its line end and absurd frame rates are refused") {
    const std::string t = read_fixture("tiny.bvh");
    auto cut = bvh_parse(t.substr(0, t.size() - 1), "cut.bvh");
    REQUIRE(!cut.ok());
    CHECK(cut.error().message ==
          "cut.bvh:20: the last line has no line end (is the file cut short?)");
    expect_error(parse_bvh, replace_once(t, "Frame Time: 0.0333333", "Frame Time: 1e-300"),
                 "1e+300 frames per second, outside 0.01..10000");
    expect_error(parse_bvh, replace_once(t, "Frame Time: 0.0333333", "Frame Time: 1000"),
                 "outside 0.01..10000");
}

TEST_CASE(
    "every CMU file: ASF/AMC -> BVH -> reload keeps joint positions; AMC round-trips exactly") {
    auto dir = test::cmu_dir("16");
    if (!dir || !test::cmu_dir("35")) return;
    int files = 0;
    double worst = 0.0;
    for (const char* subject : {"16", "35"}) {
        const std::string sd = *dir + "/" + subject;
        auto skel = asf_read(sd + "/" + subject + ".asf");
        REQUIRE(skel.ok());
        std::vector<fs::path> amcs;
        for (const auto& e : fs::directory_iterator(sd))
            if (e.path().extension() == ".amc") amcs.push_back(e.path());
        std::sort(amcs.begin(), amcs.end());
        for (const auto& p : amcs) {
            auto m = amc_read(p.string(), skel.value());
            REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
            const BvhData bvh = bvh_from_acclaim(skel.value(), m.value(), 0.01).value();
            auto text = bvh_format(bvh.skeleton, bvh.motion);
            REQUIRE(text.ok());
            auto reloaded = bvh_parse(text.value(), p.string() + ".bvh");
            REQUIRE(reloaded.ok());
            const Eigen::MatrixXd pa = fk_motion_points(skel.value(), m.value());
            const Eigen::MatrixXd pb =
                fk_motion_points(reloaded.value().skeleton, reloaded.value().motion);
            const double err = (pa - pb).cwiseAbs().maxCoeff();
            worst = std::max(worst, err);
            CHECK_MESSAGE(err < 0.01e-3, p.string() << ": " << err * 1000 << " mm");
            auto back = acclaim_from_bvh(skel.value(), reloaded.value());
            REQUIRE_MESSAGE(back.ok(), (back.ok() ? "" : back.error().message));
            CHECK((fk_motion_points(skel.value(), back.value()) - pa).cwiseAbs().maxCoeff() <
                  0.01e-3);
            auto amc_again = amc_parse(amc_format(skel.value(), m.value()), skel.value(), "again");
            REQUIRE(amc_again.ok());
            CHECK(amc_again.value().values == m.value().values);
            ++files;
        }
    }
    std::printf("round-trips: %d AMC files, largest BVH position error %.6f mm\n", files,
                worst * 1000.0);
    CHECK(files == 20);
}
