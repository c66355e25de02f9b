#include "models/tdbn.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <numeric>
#include <system_error>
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

Result<Tdbn> tdbn_train(const TdbnTrainingData& data, const TdbnConfig& cfg, Variant variant,
                        std::uint64_t seed, int threads, const TrainingProgress& progress,
                        TrainingCurves* curves, const std::vector<std::string>& part_names,
                        MonitorEpochs monitor) {
    if (data.sequences.empty()) return Error{"no training sequences"};
    const int parts = static_cast<int>(data.part_sizes.size());
    const int nf = std::accumulate(data.part_sizes.begin(), data.part_sizes.end(), 0);
    const Eigen::Index controls = data.sequences.front().control.size();
    for (const auto& s : data.sequences) {
        if (s.frames.rows() != nf) return Error{"training sequence has the wrong feature count"};
        if (s.frames.cols() < 1) return Error{"training sequence has no frames"};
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
    std::vector<int> begin, length;
    for (int col = 0; const auto& s : data.sequences) {
        all.middleCols(col, s.frames.cols()) = s.frames;
        begin.push_back(col);
        length.push_back(static_cast<int>(s.frames.cols()));
        col += static_cast<int>(s.frames.cols());
    }
    const SegmentSampler sampler(std::move(begin), length);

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
    // Layer 1: each RBM trains its epochs in order on its own random stream, and the epochs that
    // `monitor` names are evaluated on the same thread before the RBM's next epoch (chunk sums
    // added in chunk order). Threads take the next epoch of the RBM furthest behind that no thread
    // holds, so all stay busy to the end; which thread takes which epoch changes no bit.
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
    const int epochs = cfg.layer1.epochs;
    const int workers = std::clamp(threads, 1, std::max(parts, 1));
    // Every thread's buffers for every RBM, sized before training (nothing is allocated later).
    std::vector<std::vector<RbmEvalScratch>> scratch(static_cast<std::size_t>(workers),
                                                     std::vector<RbmEvalScratch>(parts));
    for (auto& of_worker : scratch)
        for (int p = 0; p < parts; ++p) trainers[p].size_scratch(constants.gain, of_worker[p]);
    std::vector<std::vector<RbmEvalSums>> sums(static_cast<std::size_t>(parts));
    for (int p = 0; p < parts; ++p)
        sums[p].resize(static_cast<std::size_t>(trainers[p].eval_chunks()));

    struct Chain {
        int next = 0;  // the next epoch to train
        bool held = false, stopped = false;
    };
    std::vector<Chain> chains(static_cast<std::size_t>(parts));
    std::mutex mutex;  // guards `chains`, `failures` and the reports
    std::condition_variable released;
    std::exception_ptr error;
    // The RBM to train next (furthest behind, then the larger), -1 when none is free now, -2
    // when every RBM is done. Called with `mutex` held.
    auto take = [&]() {
        if (error) return -2;
        int best = -1;
        bool any_left = false;
        for (int p = 0; p < parts; ++p) {
            const Chain& c = chains[p];
            if (c.stopped || c.next >= epochs) continue;
            any_left = true;
            if (c.held) continue;
            if (best < 0 || c.next < chains[best].next ||
                (c.next == chains[best].next && data.part_sizes[p] > data.part_sizes[best]))
                best = p;
        }
        return best >= 0 ? best : any_left ? -1 : -2;
    };
    std::vector<EpochCallback> report;  // made once: a callback made per epoch would allocate
    for (int p = 0; p < parts; ++p)
        report.emplace_back([&, p](const EpochStats& st) {
            if (curves) curves->rbm[p].push_back(st);
            if (progress) progress(1, p, st);
            return true;
        });
    // Trains epoch `e` of RBM `p` (and monitors it), then reports it.
    auto train_one = [&](int w, int p, int e) {
        const bool finite = trainers[p].train_epoch(e);
        EpochStats st = unmonitored_epoch();
        st.monitored = !finite;  // a failed epoch shows its NaN figures, not the last good ones
        if (finite && monitor.at(e, epochs)) {
            for (int c = 0; c < trainers[p].eval_chunks(); ++c)
                sums[p][static_cast<std::size_t>(c)] =
                    trainers[p].evaluate_chunk(e, c, constants.gain, scratch[w][p]);
            st = trainers[p].epoch_stats(e, sums[p], constants);
        }
        std::lock_guard lock(mutex);
        epoch_report(st, finite, e, cfg.layer1.temperature(e), t0, report[p]);
        if (!finite) {
            failures[p] = "layer 1 RBM '" + part_label(p) + "' produced NaN or Inf at epoch " +
                          std::to_string(e);
            chains[p].stopped = true;
        }
    };
    auto work = [&](int w) {
        std::unique_lock lock(mutex);
        for (int p; (p = take()) != -2;) {
            if (p < 0) {
                released.wait(lock);
                continue;
            }
            Chain& c = chains[p];
            c.held = true;
            lock.unlock();
            try {
                train_one(w, p, c.next);
            } catch (...) {
                std::lock_guard hold(mutex);
                if (!error) error = std::current_exception();
            }
            lock.lock();
            c.held = false;
            ++c.next;
            released.notify_all();
        }
    };
    {
        std::vector<std::jthread> helpers;
        try {
            for (int w = 1; w < workers; ++w) helpers.emplace_back(work, w);
        } catch (const std::system_error&) {
            // Fewer threads than asked: the ones there are take every epoch.
        }
        work(0);
    }
    if (error) std::rethrow_exception(error);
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
    const bool ok = top_layer_train(model.top, top_seqs, cfg.layer2, sesm, constants, monitor, rng,
                                    threads, [&](const EpochStats& st) {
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
