// The viewer's clip player, headless with its panels: captured clips (held-out CMU walks and the
// run, spliced, another subject's BVH) played on their skeleton at their own rate, analysed by the
// bundled model: the recognised gait, the posterior bar as drawn, the switch on the timeline, the
// ghost in its gait's colour, the plots of the data and the prediction; bad files reported in the
// Clip panel's status line while the playing clip stays.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "analysis/clip_splice.h"
#include "mocap/amc_io.h"
#include "support/allocation_counter.h"
#include "ui/ui_audit.h"
#include "viewer/headless_app.h"

namespace fs = std::filesystem;

namespace {

constexpr int kW = 1280, kH = 720;

fs::path made_dir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("tdbn_clip_player_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// The viewer with the panels at kW x kH playing `clip` from the start (--clip), the Clip panel
// open.
ViewerOptions clip_options(const std::string& clip, const std::string& asf = "") {
    ViewerOptions o = Headless::options("", true);
    o.clip = clip;
    o.clip_asf = asf;
    return o;
}

// Opens `clip` (on `asf`) through the Clip panel's fields and button, and draws two frames (the
// panel then shows the new view).
void open_in_panel(Headless& h, const std::string& clip, const std::string& asf = "") {
    ClipControls& c = h.app.state().clip;
    set_text(c.clip_path, clip);
    set_text(c.asf_path, asf);
    c.open = true;
    h.frame();
    h.frame();
}

// Share of the steps from `begin` on recognised as gait `g`.
double share_of(const ClipView& v, int g, int begin) {
    int n = 0, hit = 0;
    for (std::size_t s = static_cast<std::size_t>(begin); s < v.recognised.size(); ++s, ++n)
        hit += v.recognised[s] == g;
    return n ? static_cast<double>(hit) / n : 0.0;
}

struct Rgb {
    int r, g, b;
};
Rgb pixel(const std::vector<unsigned char>& rgb, int x, int y) {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

// Pixels that differ between two images (by more than a little) and, of those, the ones whose
// colour in `a` leans to blue (a walk ghost) or to orange (a run ghost).
struct GhostPixels {
    int differ = 0, bluish = 0, orange = 0;
};
GhostPixels ghost_pixels(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    GhostPixels out;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Rgb p = pixel(a, x, y), q = pixel(b, x, y);
            if (std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) <= 24) continue;
            ++out.differ;
            out.bluish += p.b > p.r + 25;
            out.orange += p.r > p.b + 25;
        }
    return out;
}

// The ghost's pixels: the frame drawn with the ghost against the same frame without (paused).
GhostPixels ghost_in_frame(Headless& h) {
    ClipControls& c = h.app.state().clip;
    const bool playing = c.playing;
    c.playing = false;
    c.show_ghost = true;
    h.frame();
    const auto with_ghost = h.pixels();
    c.show_ghost = false;
    h.frame();
    const auto without = h.pixels();
    c.show_ghost = true;
    c.playing = playing;
    const GhostPixels g = ghost_pixels(with_ghost, without);
    MESSAGE("ghost: " << g.differ << " pixels differ, " << g.bluish << " bluish, " << g.orange
                      << " orange");
    return g;
}

// The posterior bar as drawn in the last frame: the share of its pixels in each gait's colour.
std::array<double, 2> bar_shares(Headless& h) {
    const UiAudit& audit = ui_audit();
    const UiAreaRecord* bar = nullptr;
    for (int i = 0; i < audit.area_count; ++i)
        if (std::strcmp(audit.areas[static_cast<std::size_t>(i)].name.data(), "posterior bar") == 0)
            bar = &audit.areas[static_cast<std::size_t>(i)];
    REQUIRE(bar != nullptr);
    const auto rgb = h.pixels();
    const ClipView& v = h.app.view().clip;
    std::array<double, 2> share{};
    int n = 0;
    for (int y = static_cast<int>(bar->rect.y0) + 2; y < static_cast<int>(bar->rect.y1) - 2; ++y)
        for (int x = static_cast<int>(bar->rect.x0) + 2; x < static_cast<int>(bar->rect.x1) - 2;
             ++x, ++n) {
            const Rgb p = pixel(rgb, x, y);
            for (std::size_t g = 0; g < 2; ++g) {
                const auto& c = v.gait_colours[g];
                share[g] += std::abs(p.r - c[0] * 255) + std::abs(p.g - c[1] * 255) +
                                std::abs(p.b - c[2] * 255) <
                            12;
            }
        }
    REQUIRE(n > 1000);  // the bar is on screen, a few hundred pixels wide
    for (double& s : share) s /= n;
    return share;
}

}  // namespace

TEST_CASE(
    "a held-out walk (--clip) plays at its own rate, recognised as walk, with the ghost and the "
    "plots of data and prediction") {
    const auto cmu = tdbn::test::cmu_dir();
    if (!cmu) return;
    const std::string clip = *cmu + "/35/35_06.amc";
    Headless h(clip_options(clip), true, kW, kH);
    REQUIRE_MESSAGE(h.ok, h.error);
    const ClipView& v = h.app.view().clip;
    h.frame();
    REQUIRE(v.loaded);
    CHECK(v.name == "35_06.amc");
    CHECK(v.gaits == std::vector<std::string>{"walk", "run"});
    const int walk = 0;
    const auto raw = tdbn::amc_read(clip, h.app.character(0).model().skeleton);
    REQUIRE(raw.ok());
    CHECK(v.frames == raw.value().frame_count());
    CHECK(v.fps == 120);
    CHECK(v.steps == (v.frames + 2) / 3);  // a model step every 3 frames at 40 Hz
    CHECK(v.latency_steps ==
          0);  // one-step evidence: the posterior at the playhead needs nothing after it
    CHECK_FALSE(h.app.view().status[kClipPanel].error);
    CHECK(h.app.view().status[kClipPanel].text.find("playing") != std::string::npos);

    // Played one model step per frame (as scripted captures run): the clip's own clock, 3 frames a
    // step.
    int walk_at_playhead = 0, counted = 0;
    for (int f = 1; f < 120; ++f) {
        h.frame();
        if (v.step >= 10) walk_at_playhead += v.gait == walk, ++counted;
    }
    CHECK(v.step == 120);
    CHECK(v.frame == 360);
    CHECK(v.time == doctest::Approx(3.0));
    CHECK(walk_at_playhead >= 0.9 * counted);
    CHECK(v.posterior[0] + v.posterior[1] == doctest::Approx(1.0));
    const double walk_share = share_of(v, walk, 10);
    MESSAGE("35_06: " << 100 * walk_share << " % of steps from step 10 recognised as walk, "
                      << v.switches.size() << " switches");
    CHECK(walk_share >= 0.9);
    CHECK(v.mean_error > 0);
    CHECK(v.error > 0);

    // The plots: series 0 the captured data, 1 the model's one-step prediction, of the same
    // channels.
    const UiView& view = h.app.view();
    REQUIRE(view.series == 2);
    CHECK(view.labels[0] == "capture");
    CHECK(view.labels[1] == "model's prediction");
    REQUIRE(std::string(view.channel_names[7]) == "lfoot.RX");
    const int lfoot = h.app.character(0).model().skeleton.find_channel("lfoot.RX");
    CHECK(view.values[0][7][kPlotSteps - 1] ==
          doctest::Approx(raw.value().values(lfoot, 3 * v.step)).epsilon(1e-4));
    double gap = 0;
    int differ = 0;
    for (int k = kPlotSteps - 100; k < kPlotSteps; ++k) {
        const float d = std::abs(view.values[1][7][k] - view.values[0][7][k]);
        gap += d / 100;
        differ += d > 1e-3f;
    }
    MESSAGE("lfoot.RX: prediction within " << gap
                                           << " degrees of the data on average over 100 steps");
    CHECK(differ > 50);  // a prediction, not the data again
    CHECK(gap < 5.0);    // and a close one

    // The ghost is drawn, in the walk's colour.
    const GhostPixels g = ghost_in_frame(h);
    CHECK(g.differ > 1500);
    CHECK(g.bluish > 1000);
    CHECK(g.orange < g.bluish / 10);

    // The panel's slider seeks; played past its end the clip starts again.
    h.app.state().clip.seek_step = v.steps - 1;
    h.frame();
    CHECK(v.step == v.steps - 1);
    h.frame();
    CHECK(v.step == 0);
}

TEST_CASE(
    "once warmed up, a playing clip (both bodies, the Clip panel, the plots) allocates nothing, "
    "across its loop") {
    const auto cmu = tdbn::test::cmu_dir();
    if (!cmu) return;
    Headless h(clip_options(*cmu + "/35/35_06.amc"), true, kW, kH);
    REQUIRE_MESSAGE(h.ok, h.error);
    h.frame();
    const ClipView& v = h.app.view().clip;
    REQUIRE(v.loaded);
    // Warm-up: twice through the clip (ImGui's draw buffers grow to their largest).
    for (int f = 0; f < 2 * v.steps; ++f) h.frame();
    const long before = allocation_count(), imgui_before = g_imgui_allocations;
    const int start = v.step;
    int looped = 0;
    for (int f = 0; f < v.steps; ++f) {
        h.frame();
        looped += v.step == 0;
    }
    glFinish();
    CHECK(v.step == start);  // once round, through the start again
    CHECK(looped == 1);
    CHECK(allocation_count() - before == 0);
    CHECK(g_imgui_allocations - imgui_before == 0);
    const long probe = allocation_count();  // the counter is live
    auto* p = new std::vector<int>(1000);
    CHECK(allocation_count() > probe);
    delete p;
}

TEST_CASE(
    "a walk spliced to the run, opened in the Clip panel: the bar, the ghost and the switch follow "
    "the gait") {
    const auto cmu = tdbn::test::cmu_dir();
    if (!cmu) return;
    ui_audit().enabled = true;
    const fs::path dir = made_dir("splice");
    Headless h(Headless::options("", true), true, kW, kH);
    REQUIRE_MESSAGE(h.ok, h.error);
    h.app.state().layout_ready = true;  // every panel expanded, the Clip panel too
    for (auto& p : h.app.state().panels) p.collapsed = false;
    h.frame();
    const tdbn::Skeleton& skeleton = h.app.character(0).model().skeleton;
    const auto walk = tdbn::amc_read(*cmu + "/35/35_06.amc", skeleton),
               run = tdbn::amc_read(*cmu + "/35/35_23.amc", skeleton);
    REQUIRE(walk.ok());
    REQUIRE(run.ok());
    const int join = walk.value().frame_count() / 2, join_step = tdbn::splice_step(join, 3);
    const std::string path = (dir / "walk_then_run.amc").string();
    REQUIRE(
        tdbn::amc_write(path, skeleton, tdbn::motion_splice(walk.value(), join, run.value())).ok());

    open_in_panel(h, path);
    const ClipView& v = h.app.view().clip;
    REQUIRE(v.loaded);
    CHECK(v.name == "walk_then_run.amc");
    CHECK(v.frames == join + run.value().frame_count());
    // A switch into the run within 15 steps of the join, and it is the timeline's.
    const int delay = tdbn::switch_detection_delay(v.recognised, join_step, 1);
    MESSAGE("join at step " << join_step << ": switch " << delay << " steps from it; "
                            << v.switches.size() << " switches");
    CHECK(std::abs(delay) <= 15);
    CHECK(std::any_of(v.switches.begin(), v.switches.end(),
                      [&](int s) { return s == join_step + delay; }));

    // Before the join: the bar is the walk's colour and the ghost blue.
    h.app.state().clip.playing = false;
    h.app.state().clip.seek_step = join_step - 30;
    h.frame();
    h.frame();
    CHECK(v.gait == 0);
    CHECK(v.posterior[0] > 0.9f);
    const auto before = bar_shares(h);
    MESSAGE("bar before the join: walk " << before[0] << ", run " << before[1]);
    CHECK(before[0] > 0.7);
    CHECK(before[1] < 0.1);
    const GhostPixels ghost_walk = ghost_in_frame(h);
    CHECK(ghost_walk.bluish > 1000);
    CHECK(ghost_walk.orange < ghost_walk.bluish / 10);

    // After it: the run's.
    h.app.state().clip.seek_step = join_step + 30;
    h.frame();
    h.frame();
    CHECK(v.gait == 1);
    CHECK(v.posterior[1] > 0.9f);
    const auto after = bar_shares(h);
    MESSAGE("bar after the join: walk " << after[0] << ", run " << after[1]);
    CHECK(after[1] > 0.7);
    CHECK(after[0] < 0.1);
    const GhostPixels ghost_run = ghost_in_frame(h);
    CHECK(ghost_run.orange > 1000);
    CHECK(ghost_run.bluish < ghost_run.orange / 10);

    // Another model shown: the clip is analysed again by it.
    h.app.state().variant = 1;
    h.frame();
    h.frame();
    CHECK(v.model_label == "R");
    CHECK(h.app.view().status[kClipPanel].text.find("analysed by R") != std::string::npos);

    // Closed: the steered character again.
    h.app.state().clip.close = true;
    h.frame();
    CHECK_FALSE(v.loaded);
    CHECK(h.app.view().series == 1);
    ui_audit().enabled = false;
    fs::remove_all(dir);
}

TEST_CASE(
    "another subject's BVH on its ASF: played with a warning that the skeleton differs, recognised "
    "as walk") {
    const auto cmu = tdbn::test::cmu_dir("16");
    if (!cmu) return;
    Headless h(clip_options(*cmu + "/16/16_15.bvh", *cmu + "/16/16.asf"), true, kW, kH);
    REQUIRE_MESSAGE(h.ok, h.error);
    const ClipView& v = h.app.view().clip;
    h.frame();
    REQUIRE(v.loaded);
    CHECK(v.name == "16_15.bvh");
    REQUIRE(!v.warnings.empty());
    CHECK(v.warnings[0].find("skeleton differs") != std::string::npos);
    const double walk_share = share_of(v, 0, 10);
    MESSAGE("16_15.bvh: " << 100 * walk_share << " % of steps from step 10 recognised as walk");
    CHECK(walk_share >= 0.9);
    for (int f = 0; f < 20; ++f) h.frame();
    CHECK(ghost_in_frame(h).differ > 1000);
}

TEST_CASE(
    "bad clip files: an error in the Clip panel's status line naming the file, the playing clip "
    "kept; --clip refused") {
    const auto cmu = tdbn::test::cmu_dir();
    if (!cmu) return;
    const fs::path dir = made_dir("bad");
    const std::string walk = *cmu + "/35/35_06.amc";
    {  // the viewer playing a walk, given bad files in its Clip panel
        Headless h(clip_options(walk), true, kW, kH);
        REQUIRE_MESSAGE(h.ok, h.error);
        h.frame();
        const ClipView& v = h.app.view().clip;
        REQUIRE(v.loaded);
        {
            std::ofstream(dir / "empty.amc") << ":FULLY-SPECIFIED\n:DEGREES\n";
            const auto raw = tdbn::amc_read(walk, h.app.character(0).model().skeleton);
            REQUIRE(raw.ok());
            tdbn::Motion short_clip = raw.value();
            short_clip.values = raw.value().values.leftCols(5);
            REQUIRE(tdbn::amc_write((dir / "short.amc").string(),
                                    h.app.character(0).model().skeleton, short_clip)
                        .ok());
        }
        const std::string fixtures = tdbn::test::fixture("");
        struct Bad {
            std::string clip, asf, expect;
        };
        const std::vector<Bad> bad = {
            {(dir / "none.amc").string(), "", "none.amc"},
            {dir.string(), "", dir.string()},
            {(dir / "empty.amc").string(), "", "empty.amc:2: no frames"},
            {(dir / "short.amc").string(), "", "short.amc: the clip is too short"},
            {fixtures + "tiny.amc", "", "tiny.amc:6: unknown bone 'thigh'"},
            {fixtures + "tiny.amc", fixtures + "tiny.asf",
             "tiny.amc: the clip lacks 50 channels the model needs"},
            {fixtures + "tiny.bvh", "", "tiny.bvh: cannot read its motion"},
            {walk, (dir / "none.asf").string(), "none.asf"},
            {"", "", "no clip"},
        };
        for (const Bad& b : bad) {
            CAPTURE(b.clip);
            CAPTURE(b.asf);
            open_in_panel(h, b.clip, b.asf);
            const StatusLine& status = h.app.view().status[kClipPanel];
            CHECK(status.error);
            CHECK_MESSAGE(status.text.find(b.expect) != std::string::npos, status.text);
            CHECK(v.loaded);
            CHECK(v.name == "35_06.amc");
        }
        // Errors also go to stderr.
        const fs::path err = dir / "stderr.txt";
        std::fflush(stderr);
        const int saved = ::dup(2);
        REQUIRE(std::freopen(err.c_str(), "w", stderr) != nullptr);
        open_in_panel(h, (dir / "none.amc").string());
        std::fflush(stderr);
        ::dup2(saved, 2);
        ::close(saved);
        std::ifstream in(err);
        const std::string said((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        CHECK(said == "tdbn-viewer: error: " + (dir / "none.amc").string() + ": no such file\n");
    }
    // At start, a bad --clip stops the viewer with the option named.
    Headless refused(clip_options((dir / "empty.amc").string()), false, 320, 240);
    CHECK_FALSE(refused.ok);
    CHECK(refused.error.find("--clip: ") == 0);
    CHECK(refused.error.find("empty.amc:2: no frames") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("the style model on a Bandai turn: the Clip panel names the style and the clip's turn") {
    const std::string dir = std::string(TDBN_BANDAI_DIR_DEFAULT) + "/dataset-2";
    const std::string clip = dir + "/dataset-2_walk-turn-left_exhausted_039.bvh";
    if (!fs::exists(clip)) {
        REQUIRE_MESSAGE(!tdbn::test::data_required(), "Bandai data not found in " << dir);
        MESSAGE("Bandai data not found; skipped");
        return;
    }
    ViewerOptions o = clip_options(clip);
    o.models = {std::string(TDBN_SOURCE_DIR) + "/assets/models/bandai_styles.tdbn"};
    Headless h(o, true, kW, kH);
    REQUIRE_MESSAGE(h.ok, h.error);
    const ClipView& v = h.app.view().clip;
    h.frame();
    REQUIRE(v.loaded);
    CHECK(v.styles.size() == 4);
    CHECK(v.learned_turn);
    // Through the clip: the style read as exhausted on most steps, the turn left at its height.
    int exhausted = 0, steps = 0;
    float most_left = 0;
    for (int f = 0; f < 90; ++f) {
        h.frame();
        if (v.style < 0) continue;
        ++steps;
        exhausted += v.styles[static_cast<std::size_t>(v.style)] == "exhausted";
        most_left = std::max(most_left, v.turn_rate);
    }
    MESSAGE(exhausted << " of " << steps << " steps read as exhausted; the turn up to " << most_left
                      << " deg/s");
    CHECK(steps > 40);
    CHECK(exhausted > 0.8 * steps);
    CHECK(most_left > 40);
}
