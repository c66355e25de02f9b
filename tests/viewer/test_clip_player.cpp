// The viewer's clip player, headless: a captured clip plays on its skeleton at its own rate with
// the model's posterior, recognised gait, ghost and plots; pause, seek, loop, a bad clip and
// closing, all through the Clip panel's state.
#include <doctest/doctest.h>

#include <filesystem>

#include "mocap/amc_io.h"
#include "mocap/motion_convert.h"
#include "synthesis/gait_generator.h"
#include "app/run.h"
#include "platform/offscreen.h"
#include "render/gl_api.h"
#include "test_support.h"
#include "ui/panels.h"

namespace fs = std::filesystem;
using namespace tdbn::viewer;

namespace {

constexpr int kW = 640, kH = 480;

// A ViewerApp playing `clip` headless with the panels, one model step per frame (as scripted
// captures run).
struct ClipApp {
    Offscreen context;
    ViewerApp app;
    std::string error;
    bool ok = false;

    explicit ClipApp(const std::string& clip) {
        ViewerOptions o;
        o.clip = clip;
        o.frames = 100000;
        ok = context.open(kW, kH, error) && tdbn::gl::gl_load(&Offscreen::proc_address).empty();
        if (ok) {
            ui_create();
            ok = ui_gl_init();
        }
        ok = ok && app.init(o, error);
    }
    ~ClipApp() {
        if (ok) app.shutdown();
        ui_gl_shutdown();
        ui_destroy();
    }
    void frame() { headless_frame(app, kW, kH, 1.0 / 40.0, true); }
    std::vector<unsigned char> pixels() {
        std::vector<unsigned char> rgb;
        app.read_pixels(kW, kH, rgb);
        return rgb;
    }
};

// The bundled model's own walk (steps 0-99) then run (100-239), as a 120 fps AMC file.
std::string write_clip(const fs::path& dir, tdbn::Motion& steps) {
    const auto model = tdbn::gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn").value();
    std::vector<tdbn::GaitCommand> commands(240, tdbn::GaitCommand::single(0));
    for (int t = 100; t < 240; ++t) commands[static_cast<std::size_t>(t)] = tdbn::GaitCommand::single(1);
    steps = tdbn::generate_motion(model, commands);
    fs::create_directories(dir);
    const std::string path = (dir / "walk_run.amc").string();
    REQUIRE(tdbn::amc_write(path, model.skeleton, tdbn::motion_resample(model.skeleton, steps, model.fps)).ok());
    return path;
}

}  // namespace

TEST_CASE("the clip player plays a clip with the model's posterior, ghost and plots; pause, seek, loop, bad clip, close") {
    const fs::path dir = fs::temp_directory_path() / ("tdbn_clip_player_" + std::to_string(::getpid()));
    tdbn::Motion steps;
    const std::string path = write_clip(dir, steps);
    ClipApp h(path);
    REQUIRE_MESSAGE(h.ok, h.error);
    const ClipView& v = h.app.view().clip;
    for (int f = 0; f < 60; ++f) h.frame();
    REQUIRE(v.loaded);
    CHECK(v.name == "walk_run.amc");
    CHECK(v.frames == 718);
    CHECK(v.steps == 240);
    CHECK(v.step == 60);  // one model step per frame
    CHECK(v.frame == 180);  // at the clip's own rate, 3 frames a step
    CHECK(v.time == doctest::Approx(1.5));
    CHECK(v.gait == 0);
    CHECK(v.posterior[0] + v.posterior[1] == doctest::Approx(1.0));
    CHECK(v.posterior[0] > 0.9f);
    CHECK(v.timeline.size() == 240);
    REQUIRE(!v.switches.empty());
    CHECK(v.switches.back() > 100);
    CHECK(v.switches.back() < 140);

    // The plots: the data and the model's prediction of the same channels, up to this step.
    const UiView& view = h.app.view();
    CHECK(view.series == 2);
    CHECK(view.labels[0] == "capture");
    CHECK(view.valid_steps == 61);
    const int lfoot = h.app.character(0).model().skeleton.find_channel("lfoot.RX");
    REQUIRE(std::string(view.channel_names[7]) == "lfoot.RX");
    CHECK(view.values[0][7][kPlotSteps - 1] == doctest::Approx(steps.values(lfoot, 60)).epsilon(1e-4));
    CHECK(view.values[1][7][kPlotSteps - 1] != view.values[0][7][kPlotSteps - 1]);
    CHECK(std::abs(view.values[1][7][kPlotSteps - 1] - view.values[0][7][kPlotSteps - 1]) < 10.0f);  // a close prediction

    // Paused, the clip stays; the ghost is drawn (the image changes when it is hidden).
    ClipControls& c = h.app.state().clip;
    c.playing = false;
    h.frame();
    CHECK(v.step == 60);
    const auto with_ghost = h.pixels();
    c.show_ghost = false;
    h.frame();
    const auto without = h.pixels();
    int differ = 0;
    for (std::size_t i = 0; i < with_ghost.size(); i += 3)
        differ += std::abs(with_ghost[i] - without[i]) + std::abs(with_ghost[i + 1] - without[i + 1]) + std::abs(with_ghost[i + 2] - without[i + 2]) > 24;
    MESSAGE("the ghost covers " << differ << " pixels of " << kW * kH);
    CHECK(differ > 2000);
    c.show_ghost = true;

    // Seek into the run: the posterior names it.
    c.seek_step = 200;
    h.frame();
    CHECK(v.step == 200);
    CHECK(v.gait == 1);
    CHECK(v.posterior[1] > 0.9f);
    // Played past its end, it starts again.
    c.seek_step = 239;
    h.frame();
    c.playing = true;
    h.frame();
    CHECK(v.step == 0);

    // A bad clip is reported and the playing one stays.
    std::snprintf(c.clip_path.data(), c.clip_path.size(), "%s", (dir / "none.amc").c_str());
    c.open = true;
    h.frame();
    CHECK(h.app.view().message.find("none.amc") != std::string::npos);
    CHECK(v.loaded);
    CHECK(v.name == "walk_run.amc");
    c.close = true;
    h.frame();
    CHECK_FALSE(v.loaded);
    CHECK(h.app.view().series == 1);  // the steered character again
    fs::remove_all(dir);
}
