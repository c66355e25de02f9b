// `tdbn info SKELETON.asf [MOTION.amc ...]` and `tdbn info MOTION.bvh`: what a file holds.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/skeleton_stats.h"
#include "option_checks.h"

namespace tdbn::cli {
namespace {

struct InfoArgs {
    std::vector<std::string> files;
    bool json = false;
    double fps = 120.0;
    double bvh_unit_m = 0.01;
};

bool ends_with(const std::string& s, const char* suffix) {
    const std::string x(suffix);
    if (s.size() < x.size()) return false;
    std::string tail = s.substr(s.size() - x.size());
    for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return tail == x;
}

nlohmann::ordered_json skeleton_json(const Skeleton& s) {
    nlohmann::ordered_json j;
    j["name"] = s.name();
    j["joints"] = s.joint_count();
    j["dofs"] = s.channel_count();
    j["metres_per_unit"] = s.metres_per_unit();
    j["rest_height_m"] = skeleton_rest_height_m(s);
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (int k = 0; k < s.joint_count(); ++k) {
        nlohmann::ordered_json jj;
        jj["name"] = s.joint_name(k);
        jj["parent"] = s.parent(k) >= 0 ? nlohmann::ordered_json(s.joint_name(s.parent(k)))
                                        : nlohmann::ordered_json(nullptr);
        std::string ch;
        for (int c = s.channel_begin(k); c < s.channel_begin(k + 1); ++c)
            ch += (ch.empty() ? "" : " ") + std::string(channel_name(s.channel(c)));
        jj["channels"] = ch;
        joints.push_back(jj);
    }
    j["joint_list"] = joints;
    nlohmann::ordered_json rig = nlohmann::ordered_json::object();
    nlohmann::ordered_json missing = nlohmann::ordered_json::array();
    for (const Role r : roles_all())
        if (s.rig().has(r))
            rig[std::string(role_name(r))] = s.joint_name(s.rig().joint(r));
        else
            missing.push_back(std::string(role_name(r)));
    j["rig"] = rig;
    j["rig_missing"] = missing;
    return j;
}

nlohmann::ordered_json motion_json(const std::string& path, const Skeleton& s, const Motion& m) {
    nlohmann::ordered_json j;
    j["file"] = path;
    j["frames"] = m.frame_count();
    j["fps"] = m.fps;
    j["duration_s"] = m.duration_seconds();
    const Eigen::MatrixXd r = motion_channel_ranges(m);
    nlohmann::ordered_json ranges = nlohmann::ordered_json::object();
    for (int c = 0; c < s.channel_count(); ++c) ranges[s.channel_label(c)] = {r(0, c), r(1, c)};
    j["channel_ranges"] = ranges;
    return j;
}

// `v` in 10 columns: 3 decimals, or in exponent form when that would not fit.
std::string column_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, std::abs(v) < 1e6 ? "%10.3f" : "%10.3e", v);
    return buf;
}

void print_text(const nlohmann::ordered_json& sk,
                const std::vector<nlohmann::ordered_json>& motions) {
    std::printf(
        "skeleton %s: %d joints (%d bones), %d DOFs, rest height %.3f m (1 unit = %.5f m)\n",
        sk["name"].get<std::string>().c_str(), sk["joints"].get<int>(), sk["joints"].get<int>() - 1,
        sk["dofs"].get<int>(), sk["rest_height_m"].get<double>(),
        sk["metres_per_unit"].get<double>());
    std::printf("rig (joint of each role):\n");
    for (const auto& [role, joint] : sk["rig"].items())
        std::printf("  %-16s %s\n", role.c_str(), joint.get<std::string>().c_str());
    if (!sk["rig_missing"].empty()) {
        // In lines under 100 columns.
        std::string line = "  missing:";
        for (const auto& r : sk["rig_missing"]) {
            if (line.size() + r.get<std::string>().size() > 90) {
                std::printf("%s\n", line.c_str());
                line = "   ";
            }
            line += " " + r.get<std::string>();
        }
        std::printf("%s\n  (name them with \"rig\" in the data description)\n", line.c_str());
    }
    for (const auto& m : motions) {
        std::printf("%s: %d frames at %g fps, %.3f s\n", m["file"].get<std::string>().c_str(),
                    m["frames"].get<int>(), m["fps"].get<double>(), m["duration_s"].get<double>());
        for (const auto& [label, range] : m["channel_ranges"].items())
            std::printf("  %-16s %s .. %s\n", label.c_str(),
                        column_number(range[0].get<double>()).c_str(),
                        column_number(range[1].get<double>()).c_str());
    }
}

int run(const InfoArgs& a) {
    nlohmann::ordered_json out;
    std::vector<nlohmann::ordered_json> motions;
    if (ends_with(a.files[0], ".bvh")) {
        if (a.files.size() != 1) return report_error("info takes one BVH file");
        auto bvh = bvh_read(a.files[0], {.metres_per_unit = a.bvh_unit_m});
        if (!bvh) return report_error(bvh.error().message);
        out["skeleton"] = skeleton_json(bvh.value().skeleton);
        motions.push_back(motion_json(a.files[0], bvh.value().skeleton, bvh.value().motion));
    } else {
        auto skel = asf_read(a.files[0]);
        if (!skel) return report_error(skel.error().message);
        out["skeleton"] = skeleton_json(skel.value());
        for (std::size_t i = 1; i < a.files.size(); ++i) {
            auto m = amc_read(a.files[i], skel.value(), {.fps = a.fps});
            if (!m) return report_error(m.error().message);
            motions.push_back(motion_json(a.files[i], skel.value(), m.value()));
        }
    }
    out["motions"] = motions;
    if (a.json)
        std::cout << out.dump(2) << "\n";
    else
        print_text(out["skeleton"], motions);
    return 0;
}

}  // namespace

void register_info(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* cmd =
        app.add_subcommand("info", "Describe a skeleton (ASF) and motions (AMC), or a BVH file");
    cmd->add_option("files", args->files, "SKELETON.asf [MOTION.amc ...] or MOTION.bvh")
        ->required();
    cmd->add_flag("--json", args->json, "Machine-readable output");
    cmd->add_option("--fps", args->fps, "Frame rate of the AMC files (0.01..10000)")
        ->check(bounded(kMinFps, kMaxFps));
    cmd->add_option("--bvh-unit", args->bvh_unit_m,
                    "Metres per BVH length unit (0.01: centimetres; 1e-6..1000)")
        ->check(bounded(kMinUnitMetres, kMaxUnitMetres));
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace tdbn::cli
