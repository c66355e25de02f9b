// A running frame (app/frame.h: model steps, scene, panels and plots) makes no heap allocation,
// counted at the malloc level, headless with one character and with four.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "support/allocation_counter.h"
#include "viewer/headless_app.h"

using namespace tdbn::viewer;

TEST_CASE("once running, a frame (model steps, scene, panels and plots) allocates nothing") {
    for (const bool side_by_side : {false, true}) {
        Headless h("walk@0,run@100,walk@200,run@400,walk@500", true, side_by_side, 1280, 720);
        REQUIRE_MESSAGE(h.ok, h.error);
        // Warm-up: until the plots hold their 300 steps, ImGui's draw buffers still grow.
        h.run_to(320);
        const long before = allocation_count(), imgui_before = g_imgui_allocations;
        h.run_to(560);  // across two command changes
        glFinish();
        INFO(std::string(side_by_side ? "four characters" : "one character"));
        CHECK(allocation_count() - before == 0);
        CHECK(g_imgui_allocations - imgui_before == 0);
        // The counter is live: operator new and Eigen's heap (std::malloc) are seen.
        long probe = allocation_count();
        auto* p = new std::vector<int>(1000);
        CHECK(allocation_count() > probe);
        delete p;
        probe = allocation_count();
        {
            const Eigen::VectorXd v = Eigen::VectorXd::Zero(1000);
            CHECK(v.size() == 1000);
        }
        CHECK(allocation_count() > probe);
    }
}
