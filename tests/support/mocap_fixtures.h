// The mocap suites' fixtures and checks: the tiny skeleton, fixture text edited in place, the
// "<source>:<line>: <what>" form of a parser's error, and joint positions by name.
#pragma once

#include <doctest/doctest.h>

#include <cctype>
#include <string>
#include <vector>

#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/forward_kinematics.h"
#include "test_support.h"

namespace tdbn::test {

inline Skeleton tiny_skeleton() {
    auto s = asf_read(test::fixture("tiny.asf"));
    REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
    return s.value();
}

inline const Skeleton& tiny() {
    static const Skeleton s = asf_read(test::fixture("tiny.asf")).value();
    return s;
}

inline Vec3 point(const Eigen::MatrixXd& pts, int index, int frame) {
    return pts.block<3, 1>(3 * index, frame);
}

inline std::string read_fixture(const std::string& name) {
    return file_read_all(test::fixture(name)).value();
}

inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, "fixture lacks '" << from << "'");
    return text.replace(at, from.size(), to);
}

// The error names the source and a line: "<source>:<n>: <what>".
inline void check_error_format(const Error& e, const std::string& source) {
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

inline auto parse_asf = [](const std::string& t) { return asf_parse(t, "bad"); };
inline auto parse_amc = [](const std::string& t) { return amc_parse(t, tiny(), "bad"); };
inline auto parse_bvh = [](const std::string& t) { return bvh_parse(t, "bad"); };

// Positions of named joints and of end sites keyed by their joint's name, per frame.
struct NamedPoints {
    std::vector<std::string> names;
    std::vector<std::vector<Vec3>> frames;  // frames[f][k]
};
inline NamedPoints named_points(const Skeleton& s, const Motion& m, int step) {
    NamedPoints out;
    for (int j = 0; j < s.joint_count(); ++j) out.names.push_back(s.joint_name(j));
    for (int j = 0; j < s.joint_count(); ++j)
        if (s.has_end_site(j)) out.names.push_back(s.joint_name(j) + "/end");
    std::vector<Vec3> pos(s.joint_count()), ends(end_site_count(s));
    std::vector<Mat3> rot(s.joint_count());
    for (int f = 0; f < m.frame_count(); f += step) {
        fk_pose(s, m.frame(f), pos, rot);
        fk_end_sites(s, pos, rot, ends);
        std::vector<Vec3> all(pos);
        all.insert(all.end(), ends.begin(), ends.end());
        out.frames.push_back(all);
    }
    return out;
}

}  // namespace tdbn::test
