#include "gait/data_options.h"

#include <algorithm>

#include "core/bounded_number.h"
#include "core/text_scanner.h"
#include "gait/clip_labels.h"
#include "mocap/clip_file.h"
#include "mocap/rig.h"

namespace tdbn {
namespace {

// "NAME=A,B" -> NAME and {A, B}.
Status split_gait(const std::string& option, const std::string& text, std::string& name,
                  std::vector<std::string>& files) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        return Error{option + " " + text + ": expected NAME=FILE[,FILE...], e.g. " + option +
                     " walk=01.amc,02.amc"};
    name = text.substr(0, eq);
    files.clear();
    std::size_t pos = eq + 1;
    while (pos <= text.size()) {
        std::size_t end = text.find(',', pos);
        if (end == std::string::npos) end = text.size();
        if (end == pos) return Error{option + " " + text + ": an empty file name"};
        files.push_back(text.substr(pos, end - pos));
        pos = end + 1;
    }
    return Ok{};
}

// The label pattern as a plain glob: every clip it labels ("P_{gait}_*.bvh" -> "P_*_*.bvh").
std::string label_glob(std::string pattern) {
    for (const char* p : {"{gait}", "{style}"})
        if (const std::size_t at = pattern.find(p); at != std::string::npos)
            pattern.replace(at, std::string(p).size(), "*");
    return pattern;
}

}  // namespace

Status DataOptions::apply(GaitConfig& config) const {
    DataConfig& d = config.data;
    if (!skeleton.empty()) d.skeleton = skeleton;
    if (!gaits.empty()) {
        d.gaits.clear();
        d.seed_clip.clear();
        d.seed_frames.clear();
        for (const std::string& g : gaits) {
            GaitClips clips;
            if (!labels.empty() && g.find('=') == std::string::npos)
                clips.name = g;  // its clips come from the labels
            else if (auto st = split_gait("--gait", g, clips.name, clips.clips); !st)
                return st;
            for (const GaitClips& earlier : d.gaits)
                if (earlier.name == clips.name)
                    return Error{"--gait " + g + ": gait '" + clips.name + "' is given twice"};
            d.gaits.push_back(std::move(clips));
        }
        if (d.gaits.size() < 2)
            return Error{"--gait: give at least two gaits (e.g. --gait walk=... --gait run=...)"};
        // BVH clips carry their skeleton: the first clip's, unless one is given.
        const std::string first =
            d.gaits.front().clips.empty() ? label_glob(labels) : d.gaits.front().clips.front();
        if (skeleton.empty() && clip_is_bvh(first)) d.skeleton = first;
    }
    if (!labels.empty()) {
        d.labels = labels;
        if (gaits.empty()) {  // a new data set, read by its labels
            d.gaits.clear();
            d.seed_clip.clear();
            d.seed_frames.clear();
            d.held_out_labels.clear();
            d.styles.clear();
            if (skeleton.empty()) d.skeleton = label_glob(labels);
        }
    }
    if (!styles.empty()) d.styles = styles;
    for (const std::string& h : held_out) {
        if (h.find("{gait}") != std::string::npos) {
            d.held_out_labels.push_back(h);
            continue;
        }
        std::string name;
        std::vector<std::string> files;
        if (auto st = split_gait("--held-out", h, name, files); !st) return st;
        auto it = std::find_if(d.gaits.begin(), d.gaits.end(),
                               [&](const GaitClips& g) { return g.name == name; });
        if (it == d.gaits.end())
            return Error{"--held-out " + h + ": no gait '" + name + "' (the gaits are " +
                         d.vocabulary().listed() + ")"};
        it->held_out = files;
    }
    if (!seed_clip.empty()) d.seed_clip = seed_clip;
    for (const std::string& r : rig) {
        const std::size_t eq = r.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == r.size())
            return Error{"--rig " + r + ": expected ROLE=JOINT, e.g. --rig left_ankle=Foot_L"};
        const std::string role = r.substr(0, eq);
        if (!role_parse(role))
            return Error{"--rig " + r + ": unknown role '" + role +
                         "' (roles: " + role_names_listed() + ")"};
        std::erase_if(d.rig, [&](const RoleAssignment& a) { return a.role == role; });
        d.rig.push_back({role, r.substr(eq + 1)});
    }
    if (!bvh_unit.empty()) {
        if (std::string why = bounded_number_problem(bvh_unit, kMinUnitMetres, kMaxUnitMetres);
            !why.empty())
            return Error{"--bvh-unit " + bvh_unit + ": " + why + " (metres per BVH unit)"};
        d.bvh_unit = std::stod(bvh_unit);
    }
    if (!angles.empty()) {
        const auto e = angle_encoding_parse(angles);
        if (!e) return Error{"--angles " + angles + ": expected auto, euler or relative"};
        config.angles = *e;
    }
    return gait_config_validate(
        config, "the data description (configuration and --gait/--held-out/--seed-clip options)");
}

Result<GaitConfig> config_with_options(const std::string& path, const DataOptions& options,
                                       const std::string& data_dir) {
    GaitConfig config;
    if (!path.empty()) {
        auto loaded = gait_config_load(path);
        if (!loaded) return loaded.error();
        config = std::move(loaded).value();
    }
    if (auto st = options.apply(config); !st) return st.error();
    if (config.data.labels.empty()) return config;
    if (auto st = data_labels_expand(data_dir, config.data); !st) return st.error();
    if (auto st = gait_config_validate(
            config, "the data description (its labels read from " + data_dir + ")");
        !st)
        return st.error();
    return config;
}

}  // namespace tdbn
