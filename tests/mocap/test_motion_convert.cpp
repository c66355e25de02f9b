// Conversions and resampling (mocap/motion_convert.h): frames kept and interpolated, and bounds on
// the rates and values they would make.
#include <doctest/doctest.h>

#include <filesystem>

#include "mocap/motion_convert.h"
#include "support/mocap_fixtures.h"
#include "test_support.h"

using namespace tdbn;
using namespace tdbn::test;
namespace fs = std::filesystem;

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

TEST_CASE("conversions that overflow fail with a message instead of aborting or writing inf") {
    // An ASF whose root sits at 1e308 units is refused where it is read (beyond any length).
    const std::string asf =
        replace_once(read_fixture("tiny.asf"), "position 0 0 0", "position 1e308 0 0");
    auto far = asf_parse(asf, "far.asf");
    REQUIRE(!far.ok());
    CHECK(far.error().message ==
          "far.asf:13: root position is beyond any length of motion (at most 1e6 units)");
    // A root translation of 1e308 units (made in code: the readers refuse it), infinite in
    // centimetres: the conversion still says so.
    Motion wide = amc_parse(read_fixture("tiny.amc"), tiny(), "tiny.amc").value();
    wide.values(0, 1) = 1e308;
    auto wide_bvh = bvh_from_acclaim(tiny(), wide, 0.01);
    REQUIRE(!wide_bvh.ok());
    CHECK(wide_bvh.error().message.find(
              "the motion converted to BVH has a non-finite value (inf) at frame 1, channel 0") ==
          0);
    CHECK(bvh_from_acclaim(tiny(), amc_parse(read_fixture("tiny.amc"), tiny(), "tiny.amc").value(),
                           0.01)
              .ok());
}

TEST_CASE("resampling is bounded: the rate and the values it would make") {
    Motion m;
    m.fps = 120;
    m.values.setZero(12, 358);
    CHECK(motion_resample_frames(m, 30).value() == 90);
    CHECK(motion_resample_frames(m, 1e7).error().message ==
          "frame rate 1e+07 is outside 0.01..10000");
    CHECK(motion_resample_frames(m, 1e12).error().message ==
          "frame rate 1e+12 is outside 0.01..10000");
    CHECK(motion_resample_frames(m, 0).error().message == "frame rate 0 is outside 0.01..10000");
    m.fps = 0.01;  // 1000 s of 11 frames of 12 channels: 1000 fps + 1 frames
    m.values.setZero(12, 11);
    CHECK(motion_resample_frames(m, 10000).error().message ==
          "resampling 11 frames at 0.01 fps to 10000 fps would give 10000001 frames of 12 "
          "channels, more than the limit of 10000000 values");
    // At the limit: 833,333 frames of 12 channels are 9,999,996 values; one frame more is too many.
    CHECK(motion_resample_frames(m, 833.332).value() == 833333);
    CHECK(motion_resample_frames(m, 833.333).error().message ==
          "resampling 11 frames at 0.01 fps to 833.333 fps would give 833334 frames of 12 "
          "channels, more than the limit of 10000000 values");
}
