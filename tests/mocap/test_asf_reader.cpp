// The ASF reader (mocap/asf_reader.h) on the hand-written fixture, cut and corrupted; units, binary
// garbage and missing files through every reader.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <utility>

#include "mocap/asf_reader.h"
#include "support/mocap_fixtures.h"
#include "test_support.h"

using namespace tdbn;
using namespace tdbn::test;
namespace fs = std::filesystem;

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
