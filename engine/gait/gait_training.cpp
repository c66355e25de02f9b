#include "gait/gait_training.h"

#include "core/sha256.h"
#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/skeleton_stats.h"

namespace tdbn {
namespace {

// Appends where a file name came from to an error about it.
Error from_key(const Error& e, const std::string& key) {
    return Error{e.message + " (" + key + ")"};
}

// Reads one clip into `out`; `key` says where its name came from.
Status clip_add(ClipSet& out, const std::string& dir, const std::string& file, int gait,
                const Skeleton& skeleton, double fps, const std::string& key) {
    const std::string path = data_path(dir, file);
    auto bytes = file_read_all(path);
    if (!bytes) return from_key(bytes.error(), key);
    auto m = amc_parse(bytes.value(), skeleton, path, {.fps = fps});
    if (!m) return from_key(m.error(), key + "; does the skeleton match the motions?");
    out.motions.push_back(std::move(m).value());
    out.files.push_back(file);
    out.sha256.push_back(sha256_hex(bytes.value()));
    out.gait.push_back(gait);
    return Ok{};
}

std::string clips_key(const GaitConfig& cfg, int g, const char* list) {
    const std::string& name = cfg.data.gaits[static_cast<std::size_t>(g)].name;
    const bool held = std::string(list) == "held_out";
    return "config data.gaits[" + std::to_string(g) + "]." + list + ", option " +
           (held ? "--held-out " : "--gait ") + name + "=...";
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
    TrainingSet set;
    set.gaits = cfg.data.vocabulary();
    auto skel = asf_read(data_path(dir, cfg.data.skeleton));
    if (!skel)
        return from_key(skel.error(), "the skeleton: config data.skeleton, option --skeleton");
    auto rigged = skeleton_with_rig(skel.value(), cfg.data.rig,
                                    data_path(dir, cfg.data.skeleton) + " (config data.rig)");
    if (!rigged) return rigged.error();
    set.skeleton = std::move(rigged).value();
    for (int g = 0; g < set.gaits.count(); ++g)
        for (const std::string& f : cfg.data.gaits[static_cast<std::size_t>(g)].clips)
            if (auto st = clip_add(set.clips, dir, f, g, set.skeleton, cfg.data.fps,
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
    const std::string& seed = cfg.data.seed_clip_or_default();
    const std::string seed_key =
        "the seed clip: config data.seed_clip, option --seed-clip; by default the first clip of "
        "the first gait";
    auto seed_clip = amc_read(data_path(dir, seed), set.skeleton, {.fps = cfg.data.fps});
    if (!seed_clip) return from_key(seed_clip.error(), seed_key);
    set.seed_clip = std::move(seed_clip).value();
    for (int f : cfg.data.seed_frames_or_default(cfg.model.history, cfg.model.frame_step))
        if (f >= set.seed_clip.frame_count())
            return Error{data_path(dir, seed) + ": seed frame " + std::to_string(f) +
                         " is past its end (" + std::to_string(set.seed_clip.frame_count()) +
                         " frames; config data.seed_frames)"};
    return set;
}

Result<ClipSet> held_out_load(const std::string& dir, const GaitConfig& cfg,
                              const Skeleton& skeleton) {
    ClipSet out;
    for (int g = 0; g < static_cast<int>(cfg.data.gaits.size()); ++g)
        for (const std::string& f : cfg.data.gaits[static_cast<std::size_t>(g)].held_out)
            if (auto st =
                    clip_add(out, dir, f, g, skeleton, cfg.data.fps, clips_key(cfg, g, "held_out"));
                !st)
                return st.error();
    return out;
}

Result<GaitModel> gait_train(const TrainingSet& set, const GaitConfig& cfg, Variant variant,
                             std::uint64_t seed, int threads, const TrainingProgress& progress,
                             TrainingCurves* curves) {
    auto parts = body_parts_resolve(set.skeleton, cfg.parts);
    if (!parts) return parts.error();
    auto layout =
        feature_layout_build(set.skeleton, parts.value(), cfg.root_motion, cfg.model.frame_step);
    if (!layout) return layout.error();
    if (auto st = gait_vocabulary_validate(set.gaits, "training set"); !st) return st.error();
    GaitModel m;
    m.skeleton = set.skeleton;
    m.layout = layout.value();
    m.gaits = set.gaits;
    m.config = cfg;
    m.config.parts = parts.value();
    m.variant = variant;
    m.seed = seed;
    m.fps = cfg.data.fps;
    const ClipSet& clips = set.clips;
    std::vector<Eigen::MatrixXd> raw;
    for (const auto& motion : clips.motions) raw.push_back(features_from_motion(m.layout, motion));
    m.normaliser = normaliser_fit(raw, cfg.sd_guard);
    // Unmodelled channels decode to their training mean; the root stays over the origin.
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(set.skeleton.channel_count());
    double frames = 0;
    for (const auto& motion : clips.motions) {
        sum += motion.values.rowwise().sum();
        frames += motion.frame_count();
    }
    m.fill = sum / frames;
    for (int c = set.skeleton.channel_begin(0); c < set.skeleton.channel_begin(1); ++c) {
        const Channel ch = set.skeleton.channel(c);
        if (ch == Channel::kTx || ch == Channel::kTz) m.fill[c] = 0.0;
    }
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
    Vec controls(m.gaits.count() - 1);
    for (std::size_t i = 0; i < raw.size(); ++i) {
        gait_command_controls(GaitCommand::single(clips.gait[i]), m.gaits.count(), controls);
        data.sequences.push_back({m.normaliser.encode(raw[i]).cast<Real>(), controls});
    }
    auto net =
        tdbn_train(data, cfg.model, variant, seed, threads, progress, curves, m.layout.part_names);
    if (!net) return net.error();
    m.network = std::move(net).value();
    nlohmann::json files = nlohmann::json::array();
    for (int i = 0; i < clips.size(); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        files.push_back({{"file", clips.files[k]},
                         {"gait", m.gaits.names[static_cast<std::size_t>(clips.gait[k])]},
                         {"frames", clips.motions[k].frame_count()},
                         {"sha256", clips.sha256[k]}});
    }
    m.provenance["training_files"] = files;
    m.provenance["threads"] = threads;
    return m;
}

}  // namespace tdbn
