// tdbn-viewer: steer a trained TDBN live and watch the gait transitions.
#include <CLI/CLI.hpp>

#include "app/run.h"

int main(int argc, char** argv) {
    tdbn::viewer::ViewerOptions o;
    CLI::App cli{"tdbn-viewer: real-time gait steering with Temporal Deep Belief Networks"};
    cli.add_option("--model", o.models, "A .tdbn model instead of the bundled variants (repeat for several)");
    cli.add_option("--variant", o.variant, "Bundled variant to show: original, r, s, rs")->check(CLI::IsMember({"original", "r", "s", "rs"}));
    cli.add_flag("--side-by-side", o.side_by_side, "Drive all four variants with the same commands");
    cli.add_option("--commands", o.commands, "Command script, e.g. walk@0,run@100,walk@200 (model steps)");
    cli.add_option("--frames", o.frames, "Render this many frames (one model step each), then stop")->check(CLI::NonNegativeNumber);
    cli.add_flag("--quit", o.quit, "Exit after --frames (the default when --frames is given)");
    cli.add_option("--speed", o.speed, "Playback speed 0.1 .. 4")->check(CLI::Range(0.1, 4.0));
    cli.add_option("--blend-rate", o.blend_rate, "Command change per step when steering by keys")->check(CLI::Range(0.001, 1.0));
    std::string size = "1280x720";
    cli.add_option("--size", size, "Window size WxH");
    cli.add_option("--screenshot", o.screenshot, "Write a PNG of the last frame");
    cli.add_option("--frame-log", o.frame_log, "Write a CSV row per frame (step, command, channels)");
    cli.add_flag("--benchmark", o.benchmark, "Print frame timing as JSON at exit");
    cli.add_flag("--no-plots", o.no_plots, "Start with the plot panel closed");
    cli.add_flag("--joints", o.joints, "Mark the joints over the bodies");
    cli.add_option("--data", o.data, "CMU subject folder (35.asf and the AMC files) for the recogniser and training");
    cli.add_option("--train", o.train, "Start training this variant at launch (original, r, s, rs)");
    cli.add_option("--export-dir", o.export_dir, "Folder for the Export panel's files");
    cli.add_option("--clip", o.clip, "A captured clip (AMC or BVH) to play and analyse with the shown model (Clip panel)");
    cli.add_option("--clip-asf", o.clip_asf, "The clip's skeleton (default: the model's)");
    cli.add_flag("--headless", o.headless, "Render offscreen (OSMesa, no display) into PNG frames");
    cli.add_option("--out", o.out, "Headless: folder for frame_NNNNN.png (and frames.mp4 with ffmpeg)");
    cli.add_flag("--ui", o.ui, "Headless: draw the panels too");
    cli.add_flag("!--no-video", o.video, "Headless: no MP4 even when ffmpeg is installed");
    cli.add_option("--contact-sheet", o.contact_sheet, "Headless: write the walk/run transition contact sheet (PNG)");
    cli.add_option("--threads", o.threads, "Headless: PNG encoder threads")->check(CLI::Range(1, 16));
    cli.add_option("--assets", o.assets, "Folder with models/*.tdbn");
    cli.add_option("--shaders", o.shaders, "Folder with the GLSL shaders");
    CLI11_PARSE(cli, argc, argv);
    if (std::sscanf(size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 64) {
        std::fprintf(stderr, "tdbn-viewer: error: --size must be WxH, e.g. 1280x720\n");
        return 1;
    }
    if (!o.contact_sheet.empty()) o.headless = true;
    return o.headless ? tdbn::viewer::run_headless(o) : tdbn::viewer::run_window(o);
}
