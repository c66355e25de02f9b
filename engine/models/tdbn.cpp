#include "models/tdbn.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <thread>

namespace tdbn {

int Tdbn::feature_count() const { return std::accumulate(part_sizes.begin(), part_sizes.end(), 0); }

int Tdbn::hidden_count() const {
    int n = 0;
    for (const Rbm& r : rbms) n += r.hidden_count();
    return n;
}

Mat tdbn_encode(const Tdbn& m, const Mat& features, Real t) {
    Mat out(m.hidden_count(), features.cols());
    int row = 0, hrow = 0;
    for (std::size_t p = 0; p < m.rbms.size(); ++p) {
        const int nv = m.part_sizes[p], nh = m.rbms[p].hidden_count();
        out.middleRows(hrow, nh) = rbm_hidden_probs(m.rbms[p], features.middleRows(row, nv), t);
        row += nv;
        hrow += nh;
    }
    return out;
}

Mat tdbn_decode(const Tdbn& m, const Mat& hidden) {
    Mat out(m.feature_count(), hidden.cols());
    int row = 0, hrow = 0;
    for (std::size_t p = 0; p < m.rbms.size(); ++p) {
        const int nv = m.part_sizes[p], nh = m.rbms[p].hidden_count();
        out.middleRows(row, nv) = rbm_visible_mean(m.rbms[p], hidden.middleRows(hrow, nh));
        row += nv;
        hrow += nh;
    }
    return out;
}

void tdbn_decode_into(const Tdbn& m, const Vec& hidden, Vec& features) {
    int row = 0, hrow = 0;
    for (std::size_t p = 0; p < m.rbms.size(); ++p) {
        const int nv = m.part_sizes[p], nh = m.rbms[p].hidden_count();
        rbm_visible_mean_into(m.rbms[p], hidden.segment(hrow, nh), features.segment(row, nv));
        row += nv;
        hrow += nh;
    }
}

namespace {
constexpr std::uint64_t kTopLayerStream = 100;
}

Result<Tdbn> tdbn_train(const TdbnTrainingData& data, const TdbnConfig& cfg, Variant variant, std::uint64_t seed,
                        int threads, const TrainingProgress& progress, TrainingCurves* curves,
                        const std::vector<std::string>& part_names) {
    if (data.sequences.empty()) return Error{"no training sequences"};
    const int parts = static_cast<int>(data.part_sizes.size());
    const int nf = std::accumulate(data.part_sizes.begin(), data.part_sizes.end(), 0);
    const Eigen::Index controls = data.sequences.front().control.size();
    for (const auto& s : data.sequences) {
        if (s.frames.rows() != nf) return Error{"training sequence has the wrong feature count"};
        if (s.control.size() != controls || controls < 1) return Error{"training sequences disagree on their control channels"};
    }
    auto part_label = [&](int p) {
        return p < static_cast<int>(part_names.size()) ? part_names[p] : "part " + std::to_string(p);
    };
    const SesmTerms sesm = SesmTerms::for_variant(variant, cfg.alpha_r, cfg.alpha_s, cfg.sesm_gain);
    const SesmTerms constants{cfg.alpha_r, cfg.alpha_s, cfg.sesm_gain};

    // Layer-1 data: all frames side by side, one segment per sequence.
    int total = 0;
    for (const auto& s : data.sequences) total += static_cast<int>(s.frames.cols());
    Mat all(nf, total);
    SegmentSampler sampler;
    for (int col = 0; const auto& s : data.sequences) {
        all.middleCols(col, s.frames.cols()) = s.frames;
        sampler.begin.push_back(col);
        sampler.length.push_back(static_cast<int>(s.frames.cols()));
        col += static_cast<int>(s.frames.cols());
    }

    Tdbn model;
    model.part_sizes = data.part_sizes;
    model.feature_temperature = cfg.feature_temperature;
    model.rbms.resize(parts);
    if (curves) {
        curves->rbm.assign(parts, {});
        curves->top.clear();
    }
    std::mutex report_mutex;
    std::vector<std::string> failures(parts);
    auto train_part = [&](int p) {
        Rng rng(seed, 1 + static_cast<std::uint64_t>(p));
        const int row = std::accumulate(data.part_sizes.begin(), data.part_sizes.begin() + p, 0);
        const Mat part_data = all.middleRows(row, data.part_sizes[p]);
        model.rbms[p] = rbm_create(data.part_sizes[p], cfg.hidden_per_part, cfg.layer1.init_sd, rng);
        int last_epoch = -1;
        const bool ok = rbm_train(model.rbms[p], part_data, sampler, cfg.layer1, sesm, constants, rng,
                                  [&](const EpochStats& st) {
                                      last_epoch = st.epoch;
                                      std::lock_guard lock(report_mutex);
                                      if (curves) curves->rbm[p].push_back(st);
                                      if (progress) progress(1, p, st);
                                      return true;
                                  });
        if (!ok)
            failures[p] = "layer 1 RBM '" + part_label(p) + "' produced NaN or Inf at epoch " +
                          std::to_string(last_epoch);
    };
    const auto t0 = std::chrono::steady_clock::now();
    // Largest parts first, round-robin over the workers.
    std::vector<int> order(parts);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return data.part_sizes[a] > data.part_sizes[b]; });
    const int workers = std::clamp(threads, 1, std::max(parts, 1));
    if (workers == 1) {
        for (int p : order) train_part(p);
    } else {
        // Greedy balance by visible size (cost is proportional to it).
        std::vector<std::vector<int>> assigned(workers);
        std::vector<int> load(workers, 0);
        for (int p : order) {
            const int w = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
            assigned[w].push_back(p);
            load[w] += data.part_sizes[p];
        }
        std::vector<std::thread> pool;
        for (int w = 0; w < workers; ++w)
            pool.emplace_back([&, w] {
                for (int p : assigned[w]) train_part(p);
            });
        for (auto& th : pool) th.join();
    }
    const auto t1 = std::chrono::steady_clock::now();
    for (const auto& f : failures)
        if (!f.empty()) return Error{f};

    if (progress) progress(2, -1, EpochStats{});
    // Layer 2 on the hidden probabilities at the feature temperature.
    std::vector<LabelledSequence> top_seqs;
    for (const auto& s : data.sequences) top_seqs.push_back({tdbn_encode(model, s.frames, cfg.feature_temperature), s.control});
    Rng rng(seed, kTopLayerStream);
    model.top = top_layer_create(cfg.top_mode, model.hidden_count(), cfg.history, cfg.frame_step, cfg.label_units,
                                 static_cast<int>(controls), cfg.free_hidden, cfg.layer2.init_sd, rng);
    model.top.gibbs_steps = cfg.free_gibbs_steps;
    int last_epoch = -1;
    const int span = cfg.history * cfg.frame_step;
    if (std::none_of(top_seqs.begin(), top_seqs.end(), [&](const auto& s) { return s.frames.cols() > span + 1; }))
        return Error{"no training sequence is longer than " + std::to_string(span + 1) + " frames (the history span)"};
    const bool ok = top_layer_train(model.top, top_seqs, cfg.layer2, sesm, constants, rng, threads,
                                    [&](const EpochStats& st) {
                                        last_epoch = st.epoch;
                                        if (curves) curves->top.push_back(st);
                                        if (progress) progress(2, 0, st);
                                        return true;
                                    });
    if (!ok) return Error{"layer 2 (temporal layer) produced NaN or Inf at epoch " + std::to_string(last_epoch)};
    const auto t2 = std::chrono::steady_clock::now();
    if (curves) {
        curves->layer1_seconds = std::chrono::duration<double>(t1 - t0).count();
        curves->layer2_seconds = std::chrono::duration<double>(t2 - t1).count();
    }
    return model;
}

}  // namespace tdbn
