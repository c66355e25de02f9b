// AMC reading and writing (mocap/amc_io.h): the fixture, radians, cut and corrupted files, values
// out of range, and a real CMU take.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>

#include "mocap/amc_io.h"
#include "mocap/skeleton_stats.h"
#include "support/mocap_fixtures.h"
#include "test_support.h"

using namespace tdbn;
using namespace tdbn::test;
namespace fs = std::filesystem;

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

TEST_CASE("AMC cut at every byte: refused, or exactly the whole frames before the cut") {
    const std::string full = read_fixture("tiny.amc");
    const Motion whole = amc_parse(full, tiny(), "full.amc").value();
    int accepted = 0;
    for (std::size_t n = 0; n < full.size(); ++n) {
        auto r = amc_parse(full.substr(0, n), tiny(), "cut.amc");
        if (!r.ok()) {
            check_error_format(r.error(), "cut.amc");
            continue;
        }
        // Only a cut at the line end after a frame's last bone reads as a whole (shorter) file,
        // and then its values are those frames' values.
        ++accepted;
        CAPTURE(n);
        CHECK(full[n - 1] == '\n');
        const Motion& m = r.value();
        REQUIRE(m.frame_count() >= 1);
        REQUIRE(m.frame_count() < whole.frame_count());
        CHECK(m.values == whole.values.leftCols(m.frame_count()));
    }
    CHECK(accepted == 2);  // after frame 1 and after frame 2
    // Cut inside the last number ("shin 90" -> "shin 9"): refused, not read as 9.
    auto cut = amc_parse(full.substr(0, full.rfind("90") + 1), tiny(), "cut.amc");
    REQUIRE(!cut.ok());
    CHECK(cut.error().message ==
          "cut.amc:18: the last line has no line end (is the file cut short?)");
}

TEST_CASE("AMC corrupted tokens") {
    const std::string t = read_fixture("tiny.amc");
    expect_error(parse_amc, "", "no frames");
    expect_error(parse_amc, replace_once(t, "shin 0\nspine", "shin 0 0\nspine"),
                 "has 2 values, the skeleton gives it 1");
    expect_error(parse_amc, replace_once(t, "thigh 90 0", "thigh 90 x"), "found 'x'");
    expect_error(parse_amc, replace_once(t, "thigh 90 0", "thigh nan 0"), "not finite");
    expect_error(parse_amc, replace_once(t, "spine 0 0 90", "spline 0 0 90"),
                 "unknown bone 'spline'");
    expect_error(parse_amc, replace_once(t, "shin 90\n", "shin 90\nshin 90\n"), "appears twice");
    expect_error(parse_amc,
                 replace_once(t, "2\nroot 1 2 3 0 90 0\nthigh 90 0\n", "2\nroot 1 2 3 0 90 0\n"),
                 "no line for bone 'thigh'");
    expect_error(parse_amc, replace_once(t, "\n3\n", "\n7\n"),
                 "frame number 7 where 3 was expected");
    expect_error(parse_amc, replace_once(t, ":DEGREES", ":DEGREES\nroot 0 0 0 0 0 0"),
                 "expected a frame number");
    expect_error(parse_amc, replace_once(t, ":DEGREES", ":FURLONGS"), "unknown keyword");
    auto huge = amc_parse(t, tiny(), "bad", {.fps = 120.0, .max_frames = 2});
    REQUIRE(!huge.ok());
    CHECK(huge.error().message.find("more than 2 frames") != std::string::npos);
}

TEST_CASE("AMC values beyond any motion, and frame rates out of range, are refused") {
    const std::string t = read_fixture("tiny.amc");
    expect_error(
        parse_amc,
        replace_once(replace_once(t, ":DEGREES", ":RADIANS"), "thigh 90 0", "thigh 1e308 0"),
        "bone 'thigh' channel thigh.RX value '1e308' is beyond any angle of motion");
    // An angle beyond 1e6 degrees (also in radians), a length beyond 1e6 units.
    expect_error(parse_amc, replace_once(t, "thigh 90 0", "thigh 90 1e40"),
                 ":11: bone 'thigh' channel thigh.RZ value '1e40' is beyond any angle");
    expect_error(parse_amc,
                 replace_once(replace_once(t, ":DEGREES", ":RADIANS"), "thigh 90 0", "thigh 2e4 0"),
                 "is beyond any angle of motion (at most 1e6 degrees)");
    expect_error(parse_amc, replace_once(t, "root 1 2 3 0 90 0", "root 1 2 -1.5e6 0 90 0"),
                 ":10: bone 'root' channel root.TZ value '-1.5e6' is beyond any length");
    CHECK(amc_parse(replace_once(t, "thigh 90 0", "thigh 1e5 0"), tiny(), "ok").ok());
    for (double fps : {0.0, -1.0, 1e12, 1e308}) {
        auto r = amc_parse(t, tiny(), "bad", {.fps = fps});
        REQUIRE(!r.ok());
        CHECK(r.error().message.find("is outside 0.01..10000") != std::string::npos);
    }
}

TEST_CASE("35.asf + 35_01.amc: 358 frames at 120 fps, a believable standing height") {
    auto dir = test::cmu_dir();
    if (!dir) return;
    auto skel = asf_read(*dir + "/35/35.asf");
    REQUIRE(skel.ok());
    CHECK(skel.value().joint_count() == 31);
    CHECK(skel.value().channel_count() == 62);
    CHECK(skel.value().metres_per_unit() == doctest::Approx(0.05644).epsilon(1e-4));
    auto m = amc_read(*dir + "/35/35_01.amc", skel.value());
    REQUIRE(m.ok());
    CHECK(m.value().frame_count() == 358);
    CHECK(m.value().fps == 120.0);
    const double h = skeleton_rest_height_m(skel.value());
    std::printf("35.asf rest height %.3f m\n", h);
    CHECK(h > 1.45);
    CHECK(h < 2.0);
}
