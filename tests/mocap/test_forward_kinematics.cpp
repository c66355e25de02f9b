// Real CMU captures (test_support.h: where, and TDBN_REQUIRE_DATA): FK against the BVH of the same
// take, round-trips through BVH and AMC for every file, and the figures `tdbn info` reports.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>

#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"
#include "mocap/skeleton_stats.h"
#include "test_support.h"

using namespace tdbn;
namespace fs = std::filesystem;

namespace {
// Positions of named joints and of end sites keyed by their joint's name, per frame.
struct NamedPoints {
    std::vector<std::string> names;
    std::vector<std::vector<Vec3>> frames;  // frames[f][k]
};
NamedPoints named_points(const Skeleton& s, const Motion& m, int step) {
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
}  // namespace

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
