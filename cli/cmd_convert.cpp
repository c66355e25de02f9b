// `tdbn convert`: ASF/AMC -> BVH (optionally resampled) and BVH -> AMC for a matching ASF.
#include <iostream>

#include "commands.h"
#include "core/atomic_file.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/motion_convert.h"
#include "option_checks.h"

namespace tdbn::cli {
namespace {

struct ConvertArgs {
    std::string asf, amc, bvh, out;
    double fps = 0.0;  // 0: keep the input rate
    double amc_fps = 120.0;
    double bvh_unit_m = 0.01;
    bool force = false;
};

// `motion` resampled to `fps` (kept when fps is 0), or why the result would be too large.
Result<Motion> resampled(const Skeleton& s, Motion motion, double fps) {
    if (fps <= 0) return motion;
    auto frames = motion_resample_frames(motion, fps);
    if (!frames) return Error{"--fps " + short_number(fps) + ": " + frames.error().message};
    Motion out = motion_resample(s, motion, fps);
    if (!out.values.allFinite())
        return Error{"--fps " + short_number(fps) +
                     ": the resampled values are not finite (the input's are too large)"};
    return out;
}

int run(const ConvertArgs& a) {
    if (!a.amc.empty() == !a.bvh.empty())
        return report_error("give exactly one of --amc (to BVH) or --bvh (to AMC)");
    // The direction decides the format; an output named for the other one is a mistake.
    const auto named = [&](const char* ext) {
        return a.out.size() >= 4 && a.out.compare(a.out.size() - 4, 4, ext) == 0;
    };
    if (!a.amc.empty() && named(".amc"))
        return report_error("--out " + a.out + ": --amc converts to BVH; name the output .bvh");
    if (!a.bvh.empty() && named(".bvh"))
        return report_error("--out " + a.out + ": --bvh converts to AMC; name the output .amc");
    if (auto st = output_allowed(a.out, a.force); !st) return report_error(st.error().message);
    auto skel = asf_read(a.asf);
    if (!skel) return report_error(skel.error().message);
    const Skeleton& s = skel.value();
    if (!a.amc.empty()) {
        auto m = amc_read(a.amc, s, {.fps = a.amc_fps});
        if (!m) return report_error(m.error().message);
        auto motion = resampled(s, std::move(m).value(), a.fps);
        if (!motion) return report_error(motion.error().message);
        auto bvh = bvh_from_acclaim(s, motion.value(), a.bvh_unit_m);
        if (!bvh) return report_error(a.asf + " and " + a.amc + ": " + bvh.error().message);
        if (auto st = bvh_write(a.out, bvh.value().skeleton, bvh.value().motion, a.force); !st)
            return report_error(st.error().message);
        std::cout << "wrote " << a.out << ": " << bvh.value().motion.frame_count() << " frames at "
                  << bvh.value().motion.fps << " fps, " << a.bvh_unit_m << " m per unit, Y up\n";
        return 0;
    }
    auto bvh = bvh_read(a.bvh, {.metres_per_unit = a.bvh_unit_m});
    if (!bvh) return report_error(bvh.error().message);
    auto m = acclaim_from_bvh(s, bvh.value());
    if (!m) return report_error(a.bvh + ": " + m.error().message);
    auto motion = resampled(s, std::move(m).value(), a.fps);
    if (!motion) return report_error(motion.error().message);
    if (auto st = amc_write(a.out, s, motion.value(), a.force); !st)
        return report_error(st.error().message);
    std::cout << "wrote " << a.out << ": " << motion.value().frame_count() << " frames at "
              << motion.value().fps << " fps\n";
    return 0;
}

}  // namespace

void register_convert(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<ConvertArgs>();
    CLI::App* cmd =
        app.add_subcommand("convert", "Convert ASF/AMC to BVH, or BVH to AMC for a matching ASF");
    cmd->add_option("--asf", args->asf, "Skeleton (ASF)")->required();
    cmd->add_option("--amc", args->amc, "Motion to convert to BVH");
    cmd->add_option("--bvh", args->bvh, "BVH motion to convert to AMC");
    cmd->add_option("--out", args->out, "Output file (.bvh or .amc)")->required();
    cmd->add_option(
           "--fps", args->fps,
           "Resample to this frame rate (0.01..10000; at most 10,000,000 channel values out)")
        ->check(bounded(kMinFps, kMaxFps));
    cmd->add_option("--amc-fps", args->amc_fps, "Frame rate of the input AMC (0.01..10000)")
        ->check(bounded(kMinFps, kMaxFps));
    cmd->add_option("--bvh-unit", args->bvh_unit_m,
                    "Metres per BVH unit (0.01: centimetres; 1e-6..1000)")
        ->check(bounded(kMinUnitMetres, kMaxUnitMetres));
    cmd->add_flag("--force", args->force, "Overwrite an existing output file");
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace tdbn::cli
