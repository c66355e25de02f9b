// `tdbn convert`: ASF/AMC -> BVH (optionally resampled) and BVH -> AMC for a matching ASF.
#include <iostream>

#include "commands.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/motion_convert.h"

namespace tdbn::cli {
namespace {

struct ConvertArgs {
    std::string asf, amc, bvh, out;
    double fps = 0.0;          // 0: keep the input rate
    double amc_fps = 120.0;
    double bvh_unit_m = 0.01;
    bool force = false;
};

int run(const ConvertArgs& a) {
    auto skel = asf_read(a.asf);
    if (!skel) return report_error(skel.error().message);
    const Skeleton& s = skel.value();
    if (!a.amc.empty() == !a.bvh.empty()) return report_error("give exactly one of --amc (to BVH) or --bvh (to AMC)");
    if (!a.amc.empty()) {
        auto m = amc_read(a.amc, s, {.fps = a.amc_fps});
        if (!m) return report_error(m.error().message);
        Motion motion = a.fps > 0 ? motion_resample(s, m.value(), a.fps) : std::move(m).value();
        const BvhData bvh = bvh_from_acclaim(s, motion, a.bvh_unit_m);
        if (auto st = bvh_write(a.out, bvh.skeleton, bvh.motion, a.force); !st) return report_error(st.error().message);
        std::cout << "wrote " << a.out << ": " << bvh.motion.frame_count() << " frames at " << bvh.motion.fps
                  << " fps, " << a.bvh_unit_m << " m per unit, Y up\n";
        return 0;
    }
    auto bvh = bvh_read(a.bvh, {.metres_per_unit = a.bvh_unit_m});
    if (!bvh) return report_error(bvh.error().message);
    auto m = acclaim_from_bvh(s, bvh.value());
    if (!m) return report_error(a.bvh + ": " + m.error().message);
    Motion motion = a.fps > 0 ? motion_resample(s, m.value(), a.fps) : std::move(m).value();
    if (auto st = amc_write(a.out, s, motion, a.force); !st) return report_error(st.error().message);
    std::cout << "wrote " << a.out << ": " << motion.frame_count() << " frames at " << motion.fps << " fps\n";
    return 0;
}

}  // namespace

void register_convert(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<ConvertArgs>();
    CLI::App* cmd = app.add_subcommand("convert", "Convert ASF/AMC to BVH, or BVH to AMC for a matching ASF");
    cmd->add_option("--asf", args->asf, "Skeleton (ASF)")->required();
    cmd->add_option("--amc", args->amc, "Motion to convert to BVH");
    cmd->add_option("--bvh", args->bvh, "BVH motion to convert to AMC");
    cmd->add_option("--out", args->out, "Output file (.bvh or .amc)")->required();
    cmd->add_option("--fps", args->fps, "Resample to this frame rate")->check(CLI::PositiveNumber);
    cmd->add_option("--amc-fps", args->amc_fps, "Frame rate of the input AMC")->check(CLI::PositiveNumber);
    cmd->add_option("--bvh-unit", args->bvh_unit_m, "Metres per BVH unit (0.01: centimetres)")->check(CLI::PositiveNumber);
    cmd->add_flag("--force", args->force, "Overwrite an existing output file");
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace tdbn::cli
