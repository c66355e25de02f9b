#include "gait/gait_training.h"

#include "core/sha256.h"
#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"

namespace tdbn {

Result<std::vector<Motion>> motions_load(const std::string& dir, const std::vector<std::string>& files,
                                         const Skeleton& skeleton, double fps) {
    std::vector<Motion> out;
    for (const auto& f : files) {
        auto m = amc_read(dir + "/" + f, skeleton, {.fps = fps});
        if (!m) return m.error();
        out.push_back(std::move(m).value());
    }
    return out;
}

Result<TrainingSet> training_set_load(const std::string& dir, const GaitConfig& cfg) {
    TrainingSet set;
    auto skel = asf_read(dir + "/" + cfg.data.skeleton);
    if (!skel) return skel.error();
    set.skeleton = skel.value();
    auto add = [&](const std::vector<std::string>& files, Real label) -> Status {
        for (const auto& f : files) {
            const std::string path = dir + "/" + f;
            auto bytes = file_read_all(path);
            if (!bytes) return bytes.error();
            auto m = amc_parse(bytes.value(), set.skeleton, path, {.fps = cfg.data.fps});
            if (!m) return Error{m.error().message + " (does the skeleton match the motions?)"};
            set.motions.push_back(std::move(m).value());
            set.files.push_back(f);
            set.sha256.push_back(sha256_hex(bytes.value()));
            set.labels.push_back(label);
        }
        return Ok{};
    };
    if (auto s = add(cfg.data.walk, 0); !s) return s.error();
    if (auto s = add(cfg.data.run, 1); !s) return s.error();
    auto seed = amc_read(dir + "/" + cfg.generation.seed_clip, set.skeleton, {.fps = cfg.data.fps});
    if (!seed) return seed.error();
    set.seed_clip = std::move(seed).value();
    for (int f : cfg.generation.seed_frames)
        if (f >= set.seed_clip.frame_count())
            return Error{dir + "/" + cfg.generation.seed_clip + ": seed frame " + std::to_string(f) + " is past its end"};
    return set;
}

Result<GaitModel> gait_train(const TrainingSet& set, const GaitConfig& cfg, Variant variant, std::uint64_t seed,
                             int threads, const TrainingProgress& progress, TrainingCurves* curves) {
    auto layout = feature_layout_build(set.skeleton, cfg.parts, cfg.root_motion, cfg.model.frame_step);
    if (!layout) return layout.error();
    GaitModel m;
    m.skeleton = set.skeleton;
    m.layout = layout.value();
    m.config = cfg;
    m.variant = variant;
    m.seed = seed;
    m.fps = cfg.data.fps;
    std::vector<Eigen::MatrixXd> raw;
    for (const auto& motion : set.motions) raw.push_back(features_from_motion(m.layout, motion));
    m.normaliser = normaliser_fit(raw, cfg.sd_guard);
    // Unmodelled channels decode to their training mean; the root stays over the origin.
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(set.skeleton.channel_count());
    double frames = 0;
    for (const auto& motion : set.motions) {
        sum += motion.values.rowwise().sum();
        frames += motion.frame_count();
    }
    m.fill = sum / frames;
    for (int c = set.skeleton.channel_begin(0); c < set.skeleton.channel_begin(1); ++c) {
        const Channel ch = set.skeleton.channel(c);
        if (ch == Channel::kTx || ch == Channel::kTz) m.fill[c] = 0.0;
    }
    const Eigen::MatrixXd seed_all = features_from_motion(m.layout, set.seed_clip);
    m.seed_features.resize(m.layout.feature_count(), static_cast<Eigen::Index>(cfg.generation.seed_frames.size()));
    for (std::size_t k = 0; k < cfg.generation.seed_frames.size(); ++k)
        m.seed_features.col(static_cast<Eigen::Index>(k)) = seed_all.col(cfg.generation.seed_frames[k]);

    TdbnTrainingData data;
    data.part_sizes = m.layout.part_sizes;
    for (std::size_t i = 0; i < raw.size(); ++i)
        data.sequences.push_back({m.normaliser.encode(raw[i]).cast<Real>(), set.labels[i]});
    auto net = tdbn_train(data, cfg.model, variant, seed, threads, progress, curves, m.layout.part_names);
    if (!net) return net.error();
    m.network = std::move(net).value();
    nlohmann::json files = nlohmann::json::array();
    for (std::size_t i = 0; i < set.files.size(); ++i)
        files.push_back({{"file", set.files[i]}, {"label", set.labels[i]}, {"frames", set.motions[i].frame_count()},
                         {"sha256", set.sha256[i]}});
    m.provenance["training_files"] = files;
    m.provenance["threads"] = threads;
    return m;
}

}  // namespace tdbn
