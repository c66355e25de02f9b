#include "models/tdbn.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <numeric>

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

Result<Tdbn> tdbn_train(const TdbnTrainingData& data, const TdbnConfig& cfg, Variant variant,
                        std::uint64_t seed, int threads, const TrainingProgress& progress,
                        TrainingCurves* curves, const std::vector<std::string>& part_names) {
    if (data.sequences.empty()) return Error{"no training sequences"};
    const int parts = static_cast<int>(data.part_sizes.size());
    const int nf = std::accumulate(data.part_sizes.begin(), data.part_sizes.end(), 0);
    const Eigen::Index controls = data.sequences.front().control.size();
    for (const auto& s : data.sequences) {
        if (s.frames.rows() != nf) return Error{"training sequence has the wrong feature count"};
        if (s.control.size() != controls || controls < 1)
            return Error{"training sequences disagree on their control channels"};
        if (s.control_frames.size() &&
            (s.control_frames.rows() != controls || s.control_frames.cols() != s.frames.cols()))
            return Error{"training sequence has per-frame controls of the wrong shape"};
    }
    auto part_label = [&](int p) {
        return p < static_cast<int>(part_names.size()) ? part_names[p]
                                                       : "part " + std::to_string(p);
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
    std::vector<std::string> failures(parts);
    const auto t0 = std::chrono::steady_clock::now();
    // Layer 1: the RBMs train in lock step, epoch by epoch. Iteration i holds a task per RBM
    // training epoch i and a task per chunk of monitoring data evaluating epoch i - 1 (on a copy of
    // the parameters); threads take the tasks in turn, largest first, so all stay busy to the end
    // of each iteration. Each RBM draws from its own random stream and its monitoring sums are
    // added in chunk order, so neither the order of tasks nor the thread count changes a bit.
    std::vector<Rng> rngs;
    std::vector<Mat> part_data;
    std::vector<RbmTrainer> trainers;
    rngs.reserve(static_cast<std::size_t>(parts));  // the trainers keep references
    part_data.reserve(static_cast<std::size_t>(parts));
    trainers.reserve(static_cast<std::size_t>(parts));
    for (int p = 0, row = 0; p < parts; row += data.part_sizes[p], ++p) {
        rngs.emplace_back(seed, 1 + static_cast<std::uint64_t>(p));
        part_data.push_back(all.middleRows(row, data.part_sizes[p]));
        model.rbms[p] =
            rbm_create(data.part_sizes[p], cfg.hidden_per_part, cfg.layer1.init_sd, rngs.back());
        trainers.emplace_back(model.rbms[p], part_data.back(), sampler, cfg.layer1, sesm,
                              rngs.back());
    }
    // Largest parts first.
    std::vector<int> order(parts);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return data.part_sizes[a] > data.part_sizes[b]; });
    struct Task {
        int part, chunk;  // chunk < 0: train
    };
    std::vector<Task> tasks;
    std::vector<std::vector<RbmEvalSums>> sums(static_cast<std::size_t>(parts));
    std::size_t max_tasks = 0;
    for (int p = 0; p < parts; ++p) {
        sums[p].resize(static_cast<std::size_t>(trainers[p].eval_chunks()));
        max_tasks += 1 + sums[p].size();
    }
    tasks.reserve(max_tasks);
    std::vector<char> alive(parts, 1), finite(parts, 1);
    const int epochs = cfg.layer1.epochs;
    // The tasks of iteration i: train epoch i, evaluate epoch i - 1, of every RBM still training.
    auto plan = [&](int i) {
        tasks.clear();
        for (int p : order)
            if (alive[p] && i < epochs) tasks.push_back({p, -1});
        for (int p : order)
            if (alive[p] && i >= 1)
                for (int c = 0; c < static_cast<int>(sums[p].size()); ++c) tasks.push_back({p, c});
    };
    const int workers =
        std::clamp(threads, 1, static_cast<int>(std::max<std::size_t>(max_tasks, 1)));
    std::vector<std::vector<RbmEvalScratch>> scratch(static_cast<std::size_t>(workers),
                                                     std::vector<RbmEvalScratch>(parts));
    std::atomic<std::size_t> next_task{0};
    auto work = [&](int w, int i) {
        if (i == 0)  // chunks go to whichever thread is free: each sizes its buffers first
            for (int p = 0; p < parts; ++p) trainers[p].size_scratch(constants.gain, scratch[w][p]);
        for (std::size_t k; (k = next_task.fetch_add(1)) < tasks.size();) {
            const Task& t = tasks[k];
            if (t.chunk < 0)
                finite[t.part] = trainers[t.part].train_epoch(i);
            else
                sums[t.part][t.chunk] = trainers[t.part].evaluate_chunk(
                    i - 1, t.chunk, constants.gain, scratch[w][t.part]);
        }
    };
    std::vector<EpochCallback> report;
    for (int p = 0; p < parts; ++p)
        report.emplace_back([&, p](const EpochStats& st) {
            if (curves) curves->rbm[p].push_back(st);
            if (progress) progress(1, p, st);
            return true;
        });
    // After iteration i, in part order: report epoch i - 1, then stop an RBM whose epoch i failed.
    auto between = [&](int i) {
        for (int p = 0; p < parts; ++p) {
            if (!alive[p]) continue;
            if (i >= 1) {
                const int e = i - 1;
                const Real t = cfg.layer1.temperature(e);
                epoch_report(trainers[p].epoch_stats(e, sums[p], constants), true, e, t, t0,
                             report[p]);
            }
            if (i < epochs && !finite[p]) {
                epoch_report(EpochStats{}, false, i, cfg.layer1.temperature(i), t0, report[p]);
                failures[p] = "layer 1 RBM '" + part_label(p) + "' produced NaN or Inf at epoch " +
                              std::to_string(i);
                alive[p] = 0;
            }
        }
        plan(i + 1);
        next_task = 0;
        return std::any_of(alive.begin(), alive.end(), [](char a) { return a != 0; });
    };
    plan(0);
    run_in_lock_step(workers, epochs + 1, work, between);
    const auto t1 = std::chrono::steady_clock::now();
    for (const auto& f : failures)
        if (!f.empty()) return Error{f};

    if (progress) progress(2, -1, EpochStats{});
    // Layer 2 on the hidden probabilities at the feature temperature.
    std::vector<LabelledSequence> top_seqs;
    for (const auto& s : data.sequences)
        top_seqs.push_back(
            {tdbn_encode(model, s.frames, cfg.feature_temperature), s.control, s.control_frames});
    Rng rng(seed, kTopLayerStream);
    model.top = top_layer_create(cfg.top_mode, model.hidden_count(), cfg.history, cfg.frame_step,
                                 cfg.label_units, static_cast<int>(controls), cfg.free_hidden,
                                 cfg.layer2.init_sd, rng);
    model.top.gibbs_steps = cfg.free_gibbs_steps;
    int last_epoch = -1;
    const int span = cfg.history * cfg.frame_step;
    if (std::none_of(top_seqs.begin(), top_seqs.end(),
                     [&](const auto& s) { return s.frames.cols() > span + 1; }))
        return Error{"no training sequence is longer than " + std::to_string(span + 1) +
                     " frames (the history span)"};
    const bool ok = top_layer_train(model.top, top_seqs, cfg.layer2, sesm, constants, rng, threads,
                                    [&](const EpochStats& st) {
                                        last_epoch = st.epoch;
                                        if (curves) curves->top.push_back(st);
                                        if (progress) progress(2, 0, st);
                                        return true;
                                    });
    if (!ok)
        return Error{"layer 2 (temporal layer) produced NaN or Inf at epoch " +
                     std::to_string(last_epoch)};
    const auto t2 = std::chrono::steady_clock::now();
    if (curves) {
        curves->layer1_seconds = std::chrono::duration<double>(t1 - t0).count();
        curves->layer2_seconds = std::chrono::duration<double>(t2 - t1).count();
    }
    return model;
}

}  // namespace tdbn
