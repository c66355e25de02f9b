#include <chrono>
#include <cstdio>
#include <thread>

#include "app/contact_sheet.h"
#include "app/frame.h"
#include "app/run.h"
#include "capture/png_file.h"
#include "capture/png_sequence.h"
#include "capture/video_pipe.h"
#include "core/atomic_file.h"
#include "platform/offscreen.h"
#include "render/gl_api.h"

namespace tdbn::viewer {
namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "tdbn-viewer: error: %s\n", message.c_str());
    return 1;
}

// The sheet: the loaded models side by side through the command script (walk-run-walk by
// default), snapshots at fixed steps.
int contact_sheet(ViewerOptions o) {
    ContactSheetLayout layout;
    o.side_by_side = true;
    if (o.commands.empty()) {
        // The first model's first two gaits: 0-1-0, switching at the layout's steps.
        auto first = gait_model_load(o.models.empty() ? o.assets + "/models/original.tdbn"
                                                      : o.models.front());
        if (!first) return fail(first.error().message);
        const GaitVocabulary& g = first.value().gaits;
        o.commands = g.names[0] + "@0," + g.names[1] + "@" + std::to_string(layout.switch_step) +
                     "," + g.names[0] + "@" + std::to_string(layout.switch_back_step);
    }
    layout.script = o.commands;
    o.frames = layout.steps.back() + 1;
    ViewerApp app;
    std::string error;
    if (!app.init(o, error)) return fail(error);
    if (o.joints) app.set_joint_markers(JointMarkers::kDots);
    std::vector<unsigned char> rgb;
    contact_sheet_render(app, layout, rgb);
    const int w = layout.width(), h = layout.height(app.character_count());
    const bool ok = png_write_rgb(o.contact_sheet, w, h, rgb.data(), error);
    app.shutdown();
    if (!ok) return fail(error);
    std::fprintf(stderr, "tdbn-viewer: contact sheet (%dx%d) written to %s\n", w, h,
                 o.contact_sheet.c_str());
    return 0;
}

// The headless capture's benchmark JSON on stdout: `written` frames in `seconds`, rendering (and
// reading back) each in `render_ms`, and the app's stages.
void print_benchmark(ViewerApp& app, const ViewerOptions& o, int written, double seconds,
                     double render_ms) {
    std::printf(
        "{\n  \"benchmark\": \"headless_capture\",\n  \"frames\": %d,\n  \"size\": "
        "\"%dx%d\",\n  \"ui\": %s,\n"
        "  \"characters\": %d,\n  \"encoder_threads\": %d,\n  \"seconds\": %.3f,\n  "
        "\"fps_written\": %.1f,\n"
        "  \"render_ms_per_frame\": %.3f",
        written, o.width, o.height, o.ui ? "true" : "false",
        o.side_by_side ? app.character_count() : 1, o.threads, seconds, written / seconds,
        render_ms);
    app.stages().print_json(stdout, "  ");
    std::printf("\n}\n");
}

int frames(ViewerOptions o) {
    if (o.frames <= 0) o.frames = 300;
    const bool benchmark = o.benchmark;
    o.benchmark = false;  // the app's own (window) figures do not apply
    ViewerApp app;
    std::string error;
    if (!app.init(o, error)) return fail(error);
    if (benchmark) app.stages().enable();
    // The frames and the video are staged and replace an earlier run's as a whole.
    FrameFolder folder;
    if (auto st = folder.open(o.out, "frame", {"frames.mp4"}, o.force); !st)
        return fail(st.error().message);
    PngSequence pngs;
    if (!pngs.open(folder.staging(), "frame", o.width, o.height, o.threads, error, true))
        return fail(error);
    VideoPipe video;
    if (o.video && ffmpeg_available() &&
        !video.open(folder.staging() + "/frames.mp4", o.width, o.height, app.view().step_rate,
                    error))
        return fail(error);
    const auto start = std::chrono::steady_clock::now();
    double render_seconds = 0;
    app.stages().start();
    // A frame is a model step, and so is its clock: the command's blend, the camera's follow and
    // the clip's playhead move by one step's time whatever the frame took to render, and the
    // frames are the same on every run.
    const double dt = 1.0 / app.view().step_rate;
    for (int f = 0; !app.finished() && !pngs.failed(); ++f) {
        const auto now = std::chrono::steady_clock::now();
        headless_frame(app, o.width, o.height, dt, o.ui);
        std::vector<unsigned char>& rgb = pngs.acquire();
        app.read_pixels(o.width, o.height, rgb);
        render_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
        if (video.is_open() && !video.write(rgb.data(), error)) return fail(error);
        pngs.submit(f);
        app.stages().lap(FrameStage::kCapture);
        app.stages().frame_done();
    }
    const bool pngs_ok = pngs.close(error);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!pngs_ok) return fail(error);
    if (!video.close(error)) return fail(error);
    if (!app.write_outputs(o.width, o.height, error)) return fail(error);
    if (auto st = folder.commit(); !st) return fail(st.error().message);
    app.shutdown();
    if (benchmark)
        print_benchmark(app, o, pngs.written(), seconds, render_seconds / o.frames * 1000.0);
    std::fprintf(stderr, "tdbn-viewer: %d frames written to %s/frame_*.png%s\n", pngs.written(),
                 o.out.c_str(),
                 video.is_open() || (o.video && ffmpeg_available()) ? " and frames.mp4" : "");
    return 0;
}

}  // namespace

void headless_frame(ViewerApp& app, int w, int h, double dt, bool ui) {
    FrameInput f;
    f.width = w;
    f.height = h;
    f.dt = dt;
    f.ui = ui;
    f.headless = true;
    viewer_frame(app, f);
}

int run_headless(const ViewerOptions& o) {
    // A model that cannot be read is refused before the GL context and the shaders are made.
    for (const std::string& path : o.models)
        if (auto m = gait_model_load(path); !m) return fail(m.error().message);
    ContactSheetLayout layout;
    const int w = o.contact_sheet.empty() ? o.width : layout.width();
    const int h = o.contact_sheet.empty()
                      ? o.height
                      : layout.height(o.models.empty() ? 4 : static_cast<int>(o.models.size()));
    Offscreen context;
    std::string error;
    if (!context.open(w, h, error)) return fail(error);
    if (const std::string missing = gl::gl_load(&Offscreen::proc_address); !missing.empty())
        return fail("OpenGL functions missing: " + missing);
    ui_create();
    ui_gl_init();
    const int code = o.contact_sheet.empty() ? frames(o) : contact_sheet(o);
    ui_gl_shutdown();
    ui_destroy();
    context.close();
    return code;
}

}  // namespace tdbn::viewer
