#pragma once
// Feet against the floor, for the foot-floor tests: the lowest heights of each foot's points over
// a motion, and what `tdbn generate --out x.bvh` writes for a model, parsed back.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "gait/gait_model.h"
#include "mocap/bvh_io.h"
#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"
#include "synthesis/script_generation.h"

namespace tdbn::test {

// Lowest heights (metres) of the foot's points over a motion, both feet: the ankle, the toe
// joint and the toe tip (the toe joint's end site). `ankle_stance` is the lowest ankle over the
// frames in which its toe is in contact (foot_skating's definition: within 3 cm of the lowest
// height that toe reaches within a second either way).
struct FootHeights {
    double ankle = 1e9, toe = 1e9, tip = 1e9, ankle_stance = 1e9;
};

inline void foot_heights_add(const Skeleton& s, const Motion& m, FootHeights& h) {
    const int n = m.frame_count(), nj = s.joint_count();
    std::vector<Vec3> p(static_cast<std::size_t>(nj));
    std::vector<Mat3> r(static_cast<std::size_t>(nj));
    std::array<std::vector<double>, 2> ankle, toe;
    for (int t = 0; t < n; ++t) {
        fk_pose(s, m.frame(t), p, r);
        for (int side = 0; side < 2; ++side) {
            const int a = s.rig().joint(sided(Role::kLeftAnkle, side)),
                      j = s.rig().joint(sided(Role::kLeftToe, side));
            REQUIRE(s.has_end_site(j));
            const std::size_t k = static_cast<std::size_t>(j);
            const Vec3 tip = p[k] + r[k] * (s.end_site(j) * s.metres_per_unit());
            ankle[static_cast<std::size_t>(side)].push_back(p[static_cast<std::size_t>(a)].y());
            toe[static_cast<std::size_t>(side)].push_back(p[k].y());
            h.tip = std::min(h.tip, tip.y());
        }
    }
    const int w = std::max(1, static_cast<int>(std::lround(m.fps)));
    for (int side = 0; side < 2; ++side) {
        const auto& a = ankle[static_cast<std::size_t>(side)];
        const auto& y = toe[static_cast<std::size_t>(side)];
        for (int t = 0; t < n; ++t) {
            const auto u = static_cast<std::size_t>(t);
            h.ankle = std::min(h.ankle, a[u]);
            h.toe = std::min(h.toe, y[u]);
            const double lowest = *std::min_element(y.begin() + std::max(0, t - w),
                                                    y.begin() + std::min(n, t + w + 1));
            if (y[u] <= lowest + 0.03) h.ankle_stance = std::min(h.ankle_stance, a[u]);
        }
    }
}

// What `tdbn generate --model M --commands walk@0,run@100,walk@200 --steps 300 --out x.bvh`
// writes, parsed back.
inline BvhData generated_bvh(const GaitModel& m, const std::string& name) {
    ScriptGenerationOptions o;
    o.commands = "walk@0,run@100,walk@200";
    o.steps = 300;
    auto g = script_generate(m, o, name);
    REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error().message));
    auto text = motion_bvh_text(m.skeleton, g.value().motion, 0.01);
    REQUIRE(text.ok());
    auto back = bvh_parse(text.value(), name + ".bvh");
    REQUIRE(back.ok());
    return std::move(back).value();
}

}  // namespace tdbn::test
