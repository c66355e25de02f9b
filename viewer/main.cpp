// tdbn-viewer: steer a trained TDBN live and watch the gait transitions.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "app/run.h"
#include "core/atomic_file.h"
#include "core/bounded_number.h"
#include "core/bundled_data.h"
#include "core/text_scanner.h"
#include "models/sesm.h"

namespace {

// Largest window or image side, and most frames one run renders (about 7 hours at 40 Hz).
constexpr int kMaxSide = 4096;
constexpr int kMaxFrames = 1000000;

// A CLI11 check: the option's text is a number in [lo, hi] (a whole number when `whole`).
CLI::Validator bounded(double lo, double hi, bool whole = false) {
    return CLI::Validator(
        [=](std::string& text) { return tdbn::bounded_number_problem(text, lo, hi, whole); },
        tdbn::short_number(lo) + ".." + tdbn::short_number(hi));
}

int error(const std::string& message) {
    std::fprintf(stderr, "tdbn-viewer: error: %s\n", message.c_str());
    return 1;
}

int run(int argc, char** argv) {
    tdbn::viewer::ViewerOptions o;
    CLI::App cli{"tdbn-viewer: real-time gait steering with Temporal Deep Belief Networks"};
    cli.add_option("--model", o.models,
                   "A .tdbn model instead of the bundled variants (repeat for several)");
    cli.add_option("--variant", o.variant, "Bundled variant to show: original, r, s, rs")
        ->check(CLI::IsMember([] {
            std::vector<std::string> names;
            for (tdbn::Variant v : tdbn::kAllVariants) names.push_back(tdbn::variant_name(v));
            return names;
        }()));
    cli.add_flag("--side-by-side", o.side_by_side,
                 "Drive all four variants with the same commands");
    cli.add_option("--commands", o.commands,
                   "Command script, e.g. walk@0,run@100,walk@200 (model steps)");
    cli.add_option("--heading", o.headings,
                   "Heading script: target heading in degrees from a step, e.g. 0@0,90@150 "
                   "(edited at a bounded rate; a model with a learned turn is asked the turn)");
    cli.add_option("--frames", o.frames,
                   "Render this many frames (one model step each), then stop (1..1000000; "
                   "without it the window runs until closed, headless renders 300)")
        ->check(bounded(1, kMaxFrames, true));
    cli.add_flag("--quit", o.quit, "Exit after --frames (the default when --frames is given)");
    cli.add_option("--speed", o.speed, "Playback speed 0.1 .. 4")->check(bounded(0.1, 4.0));
    cli.add_option("--blend-rate", o.blend_rate,
                   "Command change per step when steering by keys (0.001..1)")
        ->check(bounded(0.001, 1.0));
    std::string size = "1280x720";
    cli.add_option("--size", size, "Window size WxH (64..4096 each)");
    cli.add_option("--screenshot", o.screenshot,
                   "Write a PNG of the last frame (an existing file only with --force)");
    cli.add_option("--frame-log", o.frame_log,
                   "Write a CSV row per frame (step, command, channels; an existing file only "
                   "with --force)");
    cli.add_flag("--benchmark", o.benchmark, "Print frame timing as JSON at exit");
    cli.add_flag("--no-plots", o.no_plots, "Start with the plot panel closed");
    cli.add_flag("--joints", o.joints, "Mark the joints over the bodies");
    cli.add_option("--data", o.data,
                   "CMU subject folder (35.asf and the AMC files) for the recogniser and training");
    cli.add_option("--train", o.train,
                   "Start training this variant at launch (original, r, s, rs)");
    cli.add_option("--export-dir", o.export_dir, "Folder for the Export panel's files");
    cli.add_option(
        "--clip", o.clip,
        "A captured clip (AMC or BVH) to play and analyse with the shown model (Clip panel)");
    cli.add_option("--clip-asf", o.clip_asf, "The clip's skeleton (default: the model's)");
    cli.add_flag("--headless", o.headless, "Render offscreen (OSMesa, no display) into PNG frames");
    cli.add_option("--out", o.out,
                   "Headless: folder for frame_NNNNN.png (and frames.mp4 with ffmpeg)");
    cli.add_flag("--force", o.force,
                 "Replace existing outputs: the frames in --out (all of them), --screenshot, "
                 "--frame-log, --contact-sheet (regular files only)");
    cli.add_flag("--ui", o.ui, "Headless: draw the panels too");
    cli.add_flag("!--no-video", o.video, "Headless: no MP4 even when ffmpeg is installed");
    cli.add_option("--contact-sheet", o.contact_sheet,
                   "Headless: write the walk/run transition contact sheet (PNG; an existing file "
                   "only with --force)");
    cli.add_option("--threads", o.threads, "Headless: PNG encoder threads (1..16)")
        ->check(bounded(1, 16, true));
    cli.add_option("--assets", o.assets, "Folder with models/*.tdbn");
    cli.add_option("--shaders", o.shaders, "Folder with the GLSL shaders");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        return error(std::string(e.what()) + " (see tdbn-viewer --help)");
    }
    const std::size_t x = size.find('x');
    if (x == std::string::npos ||
        !tdbn::bounded_number_problem(size.substr(0, x), 64, kMaxSide, true).empty() ||
        !tdbn::bounded_number_problem(size.substr(x + 1), 64, kMaxSide, true).empty())
        return error("--size: " + tdbn::quote_token(size) +
                     " is not WxH with each side in 64..4096, e.g. 1280x720");
    // Not given: beside an installed viewer (../share/tdbn), else in the checkout it was built
    // from.
    if (!cli.count("--assets")) {
        auto models = tdbn::bundled_data_find("models", o.assets + "/models");
        if (models) o.assets = std::filesystem::path(models.value()).parent_path().string();
        if (!models && o.models.empty())
            return error(models.error().message + " (or give --assets)");
    }
    if (!cli.count("--shaders")) {
        auto shaders = tdbn::bundled_data_find("shaders", o.shaders);
        if (!shaders) return error(shaders.error().message + " (or give --shaders)");
        o.shaders = shaders.value();
    }
    o.width = std::stoi(size.substr(0, x));
    o.height = std::stoi(size.substr(x + 1));
    if (!o.contact_sheet.empty()) o.headless = true;
    if (!o.clip_asf.empty() && o.clip.empty())
        return error("--clip-asf " + o.clip_asf +
                     ": given without --clip (it is the clip's skeleton)");
    if (!o.export_dir.empty())
        if (auto st = tdbn::output_folder_allowed(o.export_dir); !st)
            return error("--export-dir " + st.error().message);
    // Every output is checked before any model is loaded or frame rendered.
    if (auto st = tdbn::outputs_allowed({o.screenshot, o.frame_log, o.contact_sheet}, o.force); !st)
        return error(st.error().message);
    if (o.headless && o.contact_sheet.empty())
        if (auto st = tdbn::output_folder_allowed(o.out); !st)
            return error("--out " + st.error().message);
    return o.headless ? tdbn::viewer::run_headless(o) : tdbn::viewer::run_window(o);
}

}  // namespace

// Whatever escapes the viewer, out of memory included, is a message and exit status 1.
int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        return error("out of memory");
    } catch (const std::exception& e) {
        return error(e.what());
    }
}
