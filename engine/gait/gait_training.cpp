#include "gait/gait_training.h"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/parallel.h"
#include "core/sha256.h"
#include "core/text_scanner.h"
#include "gait/clip_labels.h"
#include "mocap/clip_file.h"
#include "mocap/motion_convert.h"
#include "mocap/skeleton_stats.h"

namespace tdbn {
namespace {

// Appends where a file name came from to an error about it.
Error from_key(const Error& e, const std::string& key) {
    return Error{e.message + " (" + key + ")"};
}

// A clip at the model's rate: AMC read at it, BVH resampled from its own.
Result<Motion> clip_at_rate(std::string_view bytes, const std::string& path,
                            const Skeleton& skeleton, const DataConfig& data) {
    auto m = clip_parse(bytes, path, skeleton, data.fps, data.bvh_unit);
    if (!m || std::abs(m.value().fps - data.fps) < 1e-9 * data.fps) return m;
    if (auto frames = motion_resample_frames(m.value(), data.fps); !frames)
        return Error{path + ": " + frames.error().message};
    return motion_resample(skeleton, m.value(), data.fps);
}

// Reads one clip into `out`; `key` says where its name came from.
Status clip_add(ClipSet& out, const std::string& dir, const std::string& file, int gait,
                const Skeleton& skeleton, const DataConfig& data, const std::string& key) {
    const std::string path = data_path(dir, file);
    auto style = clip_style(data, file);
    if (!style) return style.error();
    auto bytes = file_read_all(path);
    if (!bytes) return from_key(bytes.error(), key);
    auto m = clip_at_rate(bytes.value(), path, skeleton, data);
    if (!m) return from_key(m.error(), key + "; does the skeleton match the motions?");
    out.motions.push_back(std::move(m).value());
    out.files.push_back(file);
    out.sha256.push_back(sha256_hex(bytes.value()));
    out.gait.push_back(gait);
    out.style.push_back(style.value());
    return Ok{};
}

bool is_pattern(const std::string& name) { return name.find_first_of("*?[") != std::string::npos; }

// The files that `pattern` (a shell glob in its last path component) matches in `dir`, sorted,
// named as the pattern names its folder; fails when none does.
Result<std::vector<std::string>> glob_files(const std::string& dir, const std::string& pattern,
                                            const std::string& key) {
    const std::size_t slash = pattern.rfind('/');
    const std::string folder = slash == std::string::npos ? "" : pattern.substr(0, slash + 1);
    const std::string leaf = pattern.substr(folder.size());
    if (is_pattern(folder))
        return Error{"clip pattern " + quote_token(pattern) +
                     ": only the file name may hold * ? [ ] (" + key + ")"};
    const std::string where = folder.empty() ? dir : data_path(dir, folder);
    std::vector<std::string> out;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(where, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (fnmatch(leaf.c_str(), name.c_str(), FNM_PERIOD) == 0 && it->is_regular_file(ec))
            out.push_back(folder + name);
    }
    if (ec) return Error{where + ": cannot list the folder: " + ec.message() + " (" + key + ")"};
    if (out.empty())
        return Error{"clip pattern " + quote_token(pattern) + " matches no file in " + where +
                     " (" + key + ")"};
    std::sort(out.begin(), out.end());
    return out;
}

// Names and patterns expanded, in order, each file once.
Result<std::vector<std::string>> clip_names(const std::string& dir,
                                            const std::vector<std::string>& names,
                                            const std::string& key) {
    std::vector<std::string> out;
    for (const std::string& n : names) {
        if (!is_pattern(n)) {
            out.push_back(n);
            continue;
        }
        auto files = glob_files(dir, n, key);
        if (!files) return files.error();
        for (std::string& f : files.value())
            if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(std::move(f));
    }
    return out;
}

std::string clips_key(const GaitConfig& cfg, int g, const char* list) {
    const std::string& name = cfg.data.gaits[static_cast<std::size_t>(g)].name;
    const bool held = std::string(list) == "held_out";
    return "config data.gaits[" + std::to_string(g) + "]." + list + ", option " +
           (held ? "--held-out " : "--gait ") + name + "=...";
}

Result<std::vector<std::vector<std::string>>> expanded_clips(const std::string& dir,
                                                             const GaitConfig& cfg,
                                                             const char* list) {
    std::vector<std::vector<std::string>> out;
    std::set<std::string> seen;
    for (int g = 0; g < static_cast<int>(cfg.data.gaits.size()); ++g) {
        const GaitClips& gait = cfg.data.gaits[static_cast<std::size_t>(g)];
        const bool held = std::string(list) == "held_out";
        auto files = clip_names(dir, held ? gait.held_out : gait.clips, clips_key(cfg, g, list));
        if (!files) return files.error();
        if (!held) {
            // A held-out clip is never trained on, whichever pattern matches it.
            auto held_files = clip_names(dir, gait.held_out, clips_key(cfg, g, "held_out"));
            if (!held_files) return held_files.error();
            std::erase_if(files.value(), [&](const std::string& f) {
                return std::find(held_files.value().begin(), held_files.value().end(), f) !=
                       held_files.value().end();
            });
            if (files.value().empty())
                return Error{"gait '" + gait.name + "' has no training clip left (" +
                             clips_key(cfg, g, list) + ")"};
        }
        for (const std::string& f : files.value())
            if (!seen.insert(f).second)
                return Error{"clip " + quote_token(f) + " is matched for two gaits (" +
                             clips_key(cfg, g, list) + "): each clip teaches one gait"};
        out.push_back(std::move(files).value());
    }
    return out;
}

// The skeleton file: data.skeleton, the first file it matches when it is a pattern.
Result<std::string> skeleton_name(const std::string& dir, const GaitConfig& cfg) {
    if (!is_pattern(cfg.data.skeleton)) return cfg.data.skeleton;
    auto files = glob_files(dir, cfg.data.skeleton, "config data.skeleton, option --skeleton");
    if (!files) return files.error();
    return files.value().front();
}

// Ok when the data folder's path, the skeleton's joint names and the clips' paths are UTF-8 (a
// model file stores them as text); errors name the path or the skeleton file and the joint.
Status names_utf8(const std::string& data_dir, const GaitConfig& config, const TrainingSet& set) {
    const char* why = ": the path is not valid UTF-8 (a model file stores it as text)";
    if (!utf8_valid(data_dir)) return Error{"--data " + quote_token(data_dir) + why};
    for (int j = 0; j < set.skeleton.joint_count(); ++j)
        if (!utf8_valid(set.skeleton.joint_name(j)))
            return Error{data_path(data_dir, config.data.skeleton) + ": joint name " +
                         quote_token(set.skeleton.joint_name(j)) +
                         " is not valid UTF-8 (a model file stores it as text)"};
    for (const std::string& f : set.clips.files)
        if (!utf8_valid(f)) return Error{quote_token(f) + why};
    return Ok{};
}

}  // namespace

std::vector<Motion> ClipSet::of_gait(int g) const {
    std::vector<Motion> out;
    for (int i = 0; i < size(); ++i)
        if (gait[static_cast<std::size_t>(i)] == g)
            out.push_back(motions[static_cast<std::size_t>(i)]);
    return out;
}

std::string data_path(const std::string& dir, const std::string& name) {
    if (!name.empty() && name.front() == '/') return name;
    return dir + "/" + name;
}

Result<TrainingSet> training_set_load(const std::string& dir, const GaitConfig& cfg) {
    if (auto st = gait_config_validate(cfg, "configuration"); !st) return st.error();
    for (const GaitClips& g : cfg.data.gaits)
        if (g.clips.empty() || cfg.data.gaits.size() < 2)
            return Error{"config data.labels " + quote_token(cfg.data.labels) +
                         ": the gaits and clips it gives were not read from the data folder "
                         "(gait/clip_labels.h: data_labels_expand)"};
    TrainingSet set;
    set.gaits = cfg.data.vocabulary();
    set.styles = cfg.data.style_vocabulary();
    auto skeleton_file = skeleton_name(dir, cfg);
    if (!skeleton_file) return skeleton_file.error();
    const std::string skeleton_path = data_path(dir, skeleton_file.value());
    auto skel = skeleton_file_read(skeleton_path, cfg.data.bvh_unit);
    if (!skel)
        return from_key(skel.error(), "the skeleton: config data.skeleton, option --skeleton");
    auto rigged =
        skeleton_with_rig(skel.value(), cfg.data.rig, skeleton_path + " (config data.rig)");
    if (!rigged) return rigged.error();
    set.skeleton = std::move(rigged).value();
    auto names = expanded_clips(dir, cfg, "clips");
    if (!names) return names.error();
    if (auto held = expanded_clips(dir, cfg, "held_out"); !held) return held.error();
    for (int g = 0; g < set.gaits.count(); ++g)
        for (const std::string& f : names.value()[static_cast<std::size_t>(g)])
            if (auto st = clip_add(set.clips, dir, f, g, set.skeleton, cfg.data,
                                   clips_key(cfg, g, "clips"));
                !st)
                return st.error();
    // After the clips: a skeleton that does not fit them says so first.
    auto parts = body_parts_resolve(set.skeleton, cfg.parts);
    if (!parts)
        return from_key(parts.error(), "the skeleton: config data.skeleton, option --skeleton");
    set.parts = std::move(parts).value();
    for (int i = 0; i < set.clips.size(); ++i)
        if (std::string w =
                motion_fit_warning(set.skeleton, set.clips.motions[static_cast<std::size_t>(i)],
                                   data_path(dir, set.clips.files[static_cast<std::size_t>(i)]));
            !w.empty())
            set.warnings.push_back(std::move(w));
    const std::string seed =
        cfg.data.seed_clip.empty() ? set.clips.files.front() : cfg.data.seed_clip;
    const std::string seed_key =
        "the seed clip: config data.seed_clip, option --seed-clip; by default the first clip of "
        "the first gait";
    auto seed_bytes = file_read_all(data_path(dir, seed));
    if (!seed_bytes) return from_key(seed_bytes.error(), seed_key);
    auto seed_clip = clip_at_rate(seed_bytes.value(), data_path(dir, seed), set.skeleton, cfg.data);
    if (!seed_clip) return from_key(seed_clip.error(), seed_key);
    set.seed_clip = std::move(seed_clip).value();
    for (int f : cfg.data.seed_frames_or_default(cfg.model.history, cfg.model.frame_step))
        if (f >= set.seed_clip.frame_count())
            return Error{data_path(dir, seed) + ": seed frame " + std::to_string(f) +
                         " is past its end (" + std::to_string(set.seed_clip.frame_count()) +
                         " frames; config data.seed_frames)"};
    if (auto st = names_utf8(dir, cfg, set); !st) return st.error();
    return set;
}

Result<ClipSet> held_out_load(const std::string& dir, const GaitConfig& cfg,
                              const Skeleton& skeleton) {
    ClipSet out;
    auto names = expanded_clips(dir, cfg, "held_out");
    if (!names) return names.error();
    for (int g = 0; g < static_cast<int>(cfg.data.gaits.size()); ++g)
        for (const std::string& f : names.value()[static_cast<std::size_t>(g)])
            if (auto st =
                    clip_add(out, dir, f, g, skeleton, cfg.data, clips_key(cfg, g, "held_out"));
                !st)
                return st.error();
    return out;
}

Result<GaitModel> gait_train(const TrainingSet& set, const GaitConfig& cfg, Variant variant,
                             std::uint64_t seed, int threads, const TrainingProgress& progress,
                             TrainingCurves* curves, MonitorEpochs monitor) {
    // What the model file's reader will check, before any training (so no model is written
    // that no tool can load).
    if (auto st = gait_config_validate(cfg, "configuration"); !st) return st.error();
    auto parts = body_parts_resolve(set.skeleton, cfg.parts);
    if (!parts) return parts.error();
    auto layout =
        feature_layout_build(set.skeleton, parts.value(), cfg.root_motion, cfg.model.frame_step,
                             angle_encoding_resolve(cfg.angles, set.skeleton));
    if (!layout) return layout.error();
    if (auto st = gait_vocabulary_validate(set.gaits, "training set"); !st) return st.error();
    if (auto st = style_vocabulary_validate(set.styles, set.gaits, "training set"); !st)
        return st.error();
    if (set.styles.count() > 0 && set.clips.style.size() != set.clips.motions.size())
        return Error{"training set: a style for every clip is needed"};
    GaitModel m;
    m.skeleton = set.skeleton;
    m.layout = layout.value();
    m.gaits = set.gaits;
    m.styles = set.styles;
    m.config = cfg;
    m.config.parts = parts.value();
    m.variant = variant;
    m.seed = seed;
    m.fps = cfg.data.fps;
    const ClipSet& clips = set.clips;
    // Unmodelled channels decode to their training mean; the root stays over the origin. Relative
    // angles are relative to each joint's mean rotation, kept in the same frame.
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(set.skeleton.channel_count());
    double frames = 0;
    for (const auto& motion : clips.motions) {
        sum += motion.values.rowwise().sum();
        frames += motion.frame_count();
    }
    m.fill = sum / frames;
    const int root = rig_root_joint(set.skeleton);
    for (int c = set.skeleton.channel_begin(root); c < set.skeleton.channel_begin(root + 1); ++c) {
        const Channel ch = set.skeleton.channel(c);
        if (ch == Channel::kTx || ch == Channel::kTz) m.fill[c] = 0.0;
    }
    relative_references_fit(m.layout, clips.motions, m.fill, threads);
    relative_references_set(m.layout, {m.fill.data(), static_cast<std::size_t>(m.fill.size())});
    std::vector<Eigen::MatrixXd> raw(clips.motions.size());
    parallel_for(clips.size(), threads,
                 [&](int i) { raw[i] = features_from_motion(m.layout, clips.motions[i]); });
    m.normaliser = normaliser_fit(raw, cfg.sd_guard);
    const Eigen::MatrixXd seed_all = features_from_motion(m.layout, set.seed_clip);
    const std::vector<int> seed_frames =
        cfg.data.seed_frames_or_default(cfg.model.history, cfg.model.frame_step);
    m.seed_features.resize(m.layout.feature_count(), static_cast<Eigen::Index>(seed_frames.size()));
    for (std::size_t k = 0; k < seed_frames.size(); ++k) {
        if (seed_frames[k] >= set.seed_clip.frame_count())
            return Error{"seed frame " + std::to_string(seed_frames[k]) +
                         " is past the seed clip's end"};
        m.seed_features.col(static_cast<Eigen::Index>(k)) = seed_all.col(seed_frames[k]);
    }

    TdbnTrainingData data;
    data.part_sizes = m.layout.part_sizes;
    data.sequences.resize(raw.size());
    parallel_for(clips.size(), threads, [&](int i) {
        const GaitCommand clip_command = GaitCommand::single(clips.gait[i], clips.style_of(i));
        Vec controls(m.control_count());
        m.command_controls(clip_command, controls);
        data.sequences[i] = {m.normaliser.encode(raw[i]).cast<Real>(), controls,
                             m.clip_controls(clip_command, raw[i])};
    });
    auto net = tdbn_train(data, cfg.model, variant, seed, threads, progress, curves,
                          m.layout.part_names, monitor);
    if (!net) return net.error();
    m.network = std::move(net).value();
    nlohmann::json files = nlohmann::json::array();
    for (int i = 0; i < clips.size(); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        files.push_back({{"file", clips.files[k]},
                         {"gait", m.gaits.names[static_cast<std::size_t>(clips.gait[k])]},
                         {"frames", clips.motions[k].frame_count()},
                         {"sha256", clips.sha256[k]}});
        if (m.styles.count() > 0)
            files.back()["style"] = m.styles.names[static_cast<std::size_t>(clips.style_of(i))];
    }
    m.provenance["training_files"] = files;
    m.provenance["threads"] = threads;
    return m;
}

}  // namespace tdbn
