// Every parser on truncated and corrupted input: a clear "file:line: what" error, never a crash.
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <random>
#include <utility>

#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/motion_convert.h"
#include "test_support.h"

using namespace tdbn;

namespace {

std::string read_fixture(const std::string& name) {
    return file_read_all(test::fixture(name)).value();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, "fixture lacks '" << from << "'");
    return text.replace(at, from.size(), to);
}

// The error names the source and a line: "<source>:<n>: <what>".
void check_error_format(const Error& e, const std::string& source) {
    const std::size_t colon = e.message.find(':');
    std::size_t digits = colon == std::string::npos ? 0 : colon + 1;
    while (digits < e.message.size() && std::isdigit(static_cast<unsigned char>(e.message[digits])))
        ++digits;
    const bool located = colon != std::string::npos && digits > colon + 1 &&
                         e.message.compare(digits, 2, ": ") == 0 && e.message.size() > digits + 2;
    CHECK_MESSAGE(located, e.message);
    CHECK_MESSAGE(e.message.rfind(source, 0) == 0, e.message);
}

template <class Parse>
void expect_error(Parse parse, const std::string& text, const std::string& needle) {
    auto r = parse(text);
    REQUIRE_MESSAGE(!r.ok(), "accepted input that should fail with '" << needle << "'");
    check_error_format(r.error(), "bad");
    CHECK_MESSAGE(r.error().message.find(needle) != std::string::npos,
                  r.error().message << " lacks " << needle);
}

const Skeleton& tiny() {
    static const Skeleton s = asf_read(test::fixture("tiny.asf")).value();
    return s;
}

auto parse_asf = [](const std::string& t) { return asf_parse(t, "bad"); };
auto parse_amc = [](const std::string& t) { return amc_parse(t, tiny(), "bad"); };
auto parse_bvh = [](const std::string& t) { return bvh_parse(t, "bad"); };

}  // namespace

TEST_CASE("ASF cut at every byte: accepted only when complete, otherwise a located error") {
    const std::string full = read_fixture("tiny.asf");
    const std::size_t hierarchy_end = full.rfind("end");
    for (std::size_t n = 0; n < full.size(); ++n) {
        auto r = asf_parse(full.substr(0, n), "cut.asf");
        if (n < hierarchy_end) {
            REQUIRE_MESSAGE(!r.ok(), "accepted an ASF cut at byte " << n);
            check_error_format(r.error(), "cut.asf");
        }
    }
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

TEST_CASE("BVH cut at every byte: only the complete file is accepted") {
    const std::string full = read_fixture("tiny.bvh");
    const std::size_t last_value = full.find_last_not_of("\n\r ");
    for (std::size_t n = 0; n < last_value; ++n) {
        auto r = bvh_parse(full.substr(0, n), "cut.bvh");
        REQUIRE_MESSAGE(!r.ok(), "accepted a BVH cut at byte " << n);
        check_error_format(r.error(), "cut.bvh");
    }
}

TEST_CASE("ASF corrupted tokens") {
    const std::string t = read_fixture("tiny.asf");
    expect_error(parse_asf, "", "missing :root");
    expect_error(parse_asf, replace_once(t, "length 4", "length four"),
                 "expected a number for length, found 'four'");
    expect_error(parse_asf, replace_once(t, "length 4", "length nan"), "not finite");
    expect_error(parse_asf, replace_once(t, "length 4", "length 1e300"), "absurd");
    expect_error(parse_asf, replace_once(t, "direction 0 1 0", "direction 0 1"),
                 "direction needs 3 numbers");
    expect_error(parse_asf, replace_once(t, "dof rx ry rz", "dof rx rw rz"), "unknown dof 'rw'");
    expect_error(parse_asf, replace_once(t, "dof rx ry rz", "dof rx rx"), "listed twice");
    expect_error(parse_asf, replace_once(t, "name spine", "name shin"), "duplicate bone 'shin'");
    expect_error(parse_asf, replace_once(t, "thigh shin", "thigh shn"), "unknown bone 'shn'");
    expect_error(parse_asf, replace_once(t, "root hip spine", "root spine\n    shin hip"), "cycle");
    expect_error(parse_asf, replace_once(t, "hip thigh", "hip thigh\n    spine thigh"),
                 "two parents");
    expect_error(parse_asf, replace_once(t, "       (-70.0 70.0)\n", ""), "limit");
    expect_error(parse_asf, replace_once(t, "angle deg", "angle grad"), "angle unit");
    expect_error(parse_asf, replace_once(t, "length 0.5", "length -2"),
                 "length unit must be positive");
    expect_error(parse_asf, replace_once(t, "axis 0 0 90  XYZ", "axis 0 0 90 XYY"),
                 "not a permutation");
    expect_error(parse_asf, t.substr(0, t.find(":hierarchy")), "missing :hierarchy");
    expect_error(parse_asf,
                 replace_once(t, "  begin\n     id 1", "  begin\n     id 1\n     colour red"),
                 "unknown bone field 'colour'");
    expect_error(parse_asf, replace_once(t, "    thigh shin\n", ""),
                 "'shin' does not appear in :hierarchy");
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

TEST_CASE(
    "a length unit outside a micrometre to a kilometre is refused wherever a skeleton is read") {
    const std::string t = read_fixture("tiny.asf");
    // ASF `length L` is 0.0254 / L metres per unit.
    for (const auto& [length, metres] :
         {std::pair{"1e-300", "2.54e+298"}, std::pair{"1e300", "2.54e-302"},
          std::pair{"1e-5", "2540"}}) {
        auto r =
            asf_parse(replace_once(t, "length 0.5", std::string("length ") + length), "units.asf");
        REQUIRE_MESSAGE(!r.ok(), "accepted length " << length);
        CHECK(r.error().message ==
              std::string("units.asf: a length unit of ") + metres + " m is outside 1e-06..1000 m");
    }
    CHECK(asf_parse(replace_once(t, "length 0.5", "length 3e-5"), "units.asf").ok());  // 847 m
    const std::string bvh = read_fixture("tiny.bvh");
    for (double unit : {1e-310, 1e-7, 1e4}) {
        auto r = bvh_parse(bvh, "units.bvh", {.metres_per_unit = unit});
        REQUIRE_MESSAGE(!r.ok(), "accepted a BVH unit of " << unit);
        CHECK_MESSAGE(r.error().message.find("m is outside 1e-06..1000 m") != std::string::npos,
                      r.error().message);
    }
    CHECK(bvh_parse(bvh, "units.bvh", {.metres_per_unit = 1e-6}).ok());
}

TEST_CASE("binary garbage is refused by every parser without crashing") {
    std::mt19937 rng(1234);
    for (int trial = 0; trial < 200; ++trial) {
        std::string junk(1 + rng() % 400, '\0');
        for (char& c : junk) c = static_cast<char>(rng() & 0xff);
        if (trial % 2) junk.erase(std::remove(junk.begin(), junk.end(), '\0'), junk.end());
        auto a = asf_parse(junk, "junk");
        auto m = amc_parse(junk, tiny(), "junk");
        auto b = bvh_parse(junk, "junk");
        CHECK(!a.ok());
        CHECK(!b.ok());
        if (!a.ok()) check_error_format(a.error(), "junk");
        if (!m.ok()) check_error_format(m.error(), "junk");
        if (!b.ok()) check_error_format(b.error(), "junk");
    }
}

TEST_CASE("missing files are reported by path") {
    auto a = asf_read("/nonexistent/x.asf");
    REQUIRE(!a.ok());
    CHECK(a.error().message.find("/nonexistent/x.asf") != std::string::npos);
    CHECK(!amc_read("/nonexistent/x.amc", tiny()).ok());
    CHECK(!bvh_read("/nonexistent/x.bvh").ok());
}
