// Training allocates nothing inside an epoch after the first (heap allocations counted by
// support/allocation_counter at the malloc level, every thread), and its results do not depend on
// the thread count, bit for bit (the row ranges and the monitoring chunks shared among threads).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "models/rbm.h"
#include "models/tdbn.h"
#include "models/top_layer.h"
#include "support/allocation_counter.h"

using namespace tdbn;

namespace {

// Counts at each epoch callback; the callbacks themselves allocate nothing.
struct EpochCounts {
    std::array<long, 64> at{};
    int seen = 0;
    void note(int epoch) {
        if (epoch >= 0 && epoch < static_cast<int>(at.size()))
            at[static_cast<std::size_t>(epoch)] = allocation_count();
        ++seen;
    }
    // Allocations from the first epoch's callback to the last one's.
    long after_first(int epochs) const { return at[static_cast<std::size_t>(epochs - 1)] - at[0]; }
};

Mat random_mat(int rows, int cols, double sd, Rng& rng) {
    Mat m(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<Real>(sd * rng.normal());
    return m;
}

// Sequences of values in (0, 1), like hidden probabilities, with `channels` control values each.
std::vector<LabelledSequence> probability_sequences(int visible, int channels, Rng& rng) {
    std::vector<LabelledSequence> seqs;
    for (int s = 0; s < 3; ++s) {
        LabelledSequence q;
        q.frames =
            (random_mat(visible, 70 + 10 * s, 1.0, rng).array().tanh() * 0.45f + 0.5f).matrix();
        q.control = Vec::Constant(channels, static_cast<Real>(s) / 2);
        seqs.push_back(q);
    }
    return seqs;
}

// A short schedule whose epochs end with a shorter batch.
// Two sequences of random features for parts of `part_sizes` (lengths `length` and
// `length + grow`) with the controls 0 and 1.
TdbnTrainingData random_training_data(std::vector<int> part_sizes, int length, int grow,
                                      std::uint64_t seed) {
    Rng rng(seed);
    TdbnTrainingData data;
    int features = 0;
    for (int n : part_sizes) features += n;
    data.part_sizes = std::move(part_sizes);
    for (int s = 0; s < 2; ++s)
        data.sequences.push_back({random_mat(features, length + grow * s, 1.0, rng),
                                  Vec::Constant(1, static_cast<Real>(s)),
                                  {}});
    return data;
}

TrainingSchedule short_schedule(int epochs, int samples) {
    TrainingSchedule s;
    s.epochs = epochs;
    s.samples_per_epoch = samples;
    s.momentum_switch_epoch = 2;
    s.temperature_every = 2;
    return s;
}

template <class M>
bool same(const M& a, const M& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

bool same_stats(const EpochStats& a, const EpochStats& b) {
    return a.epoch == b.epoch && a.free_energy == b.free_energy && a.recon_error == b.recon_error &&
           a.sparsity == b.sparsity && a.regulariser == b.regulariser && a.objective == b.objective;
}

const SesmTerms kBoth{1e-5f, 2e-7f, 1.0f};  // both SESM terms on: every update path runs

}  // namespace

TEST_CASE("the allocation counter sees heap allocations") {
    const long before = allocation_count();
    std::vector<int> v(100);
    Mat m(30, 30);
    CHECK(allocation_count() >= before + 2);
}

TEST_CASE("RBM training allocates nothing after its first epoch") {
    Rng rng(3);
    // 300 columns: a full monitoring chunk and a shorter one; 310 samples: a shorter last batch.
    const Mat data = random_mat(7, 300, 1.0, rng);
    const SegmentSampler sampler{{0, 120}, {120, 180}};
    Rbm r = rbm_create(7, 30, 0.01f, rng);
    const int epochs = 6;
    EpochCounts counts;
    REQUIRE(rbm_train(r, data, sampler, short_schedule(epochs, 310), kBoth, kBoth, rng,
                      [&](const EpochStats& st) {
                          counts.note(st.epoch);
                          return true;
                      }));
    CHECK(counts.seen == epochs);
    CHECK(counts.after_first(epochs) == 0);
}

TEST_CASE("temporal-layer training allocates nothing after its first epoch, on any thread count") {
    for (const TopLayerMode mode : {TopLayerMode::kClamped, TopLayerMode::kFree})
        for (const int threads : {1, 2, 3}) {
            CAPTURE(threads);
            CAPTURE(mode == TopLayerMode::kFree);
            Rng rng(5);
            const auto seqs = probability_sequences(40, 2, rng);
            TopLayer l = top_layer_create(mode, 40, 3, 1, 3, 2, 6, 0.01f, rng);
            l.gibbs_steps = 3;
            const int epochs = 5;
            EpochCounts counts;
            // 250 samples: a shorter last batch; 228 windows: full monitoring chunks and a shorter
            // one.
            REQUIRE(top_layer_train(l, seqs, short_schedule(epochs, 250), kBoth, kBoth, {}, rng,
                                    threads, [&](const EpochStats& st) {
                                        counts.note(st.epoch);
                                        return true;
                                    }));
            CHECK(counts.seen == epochs);
            CHECK(counts.after_first(epochs) == 0);
        }
}

TEST_CASE("temporal-layer parameters and figures do not depend on the thread count") {
    for (const TopLayerMode mode : {TopLayerMode::kClamped, TopLayerMode::kFree}) {
        CAPTURE(mode == TopLayerMode::kFree);
        TopLayer first;
        std::vector<EpochStats> first_stats;
        for (const int threads : {1, 2, 3, 8}) {
            CAPTURE(threads);
            Rng rng(7);
            // 150 visible units (the reference layer's), so the rows split into ranges of whole
            // kernel panels and products into stack-sized blocks as in training.
            const auto seqs = probability_sequences(150, 1, rng);
            TopLayer l = top_layer_create(mode, 150, 3, 3, 15, 1, 15, 0.01f, rng);
            l.gibbs_steps = 2;
            std::vector<EpochStats> stats;
            REQUIRE(top_layer_train(l, seqs, short_schedule(3, 130), kBoth, kBoth, {}, rng, threads,
                                    [&](const EpochStats& st) {
                                        stats.push_back(st);
                                        return true;
                                    }));
            REQUIRE(stats.size() == 3);
            if (threads == 1) {
                first = l;
                first_stats = stats;
                continue;
            }
            CHECK(same(l.A, first.A));
            CHECK(same(l.W, first.W));
            CHECK(same(l.b, first.b));
            CHECK(same(l.B, first.B));
            CHECK(same(l.V, first.V));
            CHECK(same(l.c, first.c));
            for (std::size_t e = 0; e < stats.size(); ++e)
                CHECK(same_stats(stats[e], first_stats[e]));
        }
    }
}

TEST_CASE(
    "TDBN training allocates nothing after each layer's first epoch, and threads change no bit") {
    const TdbnTrainingData data = random_training_data({9, 5, 5}, 150, 40, 11);
    TdbnConfig cfg;
    cfg.hidden_per_part = 8;
    cfg.layer1 = short_schedule(5, 0);
    cfg.layer2 = short_schedule(4, 0);
    cfg.label_units = 4;
    Tdbn first;
    for (const int threads : {1, 2, 3}) {
        CAPTURE(threads);
        // Layer 1's reports come from the threads, serialised, each RBM's in epoch order; an RBM
        // may start an epoch while another finishes its first, so the baseline is the last first
        // epoch's report (the counter only grows).
        std::array<std::array<long, 8>, 3> layer1{};
        EpochCounts layer2;
        auto progress = [&](int layer, int unit, const EpochStats& st) {
            if (layer == 1 && unit >= 0 && unit < 3 && st.epoch < 8)
                layer1[static_cast<std::size_t>(unit)][static_cast<std::size_t>(st.epoch)] =
                    allocation_count();
            if (layer == 2 && unit == 0) layer2.note(st.epoch);
        };
        auto net = tdbn_train(data, cfg, Variant::kRS, 1, threads, progress, nullptr);
        REQUIRE(net);
        const long first_epochs = std::max({layer1[0][0], layer1[1][0], layer1[2][0]});
        for (std::size_t p = 0; p < 3; ++p) CHECK(layer1[p][4] - first_epochs == 0);
        CHECK(layer2.seen == 4);
        CHECK(layer2.after_first(4) == 0);
        const Tdbn& m = net.value();
        if (threads == 1) {
            first = m;
            continue;
        }
        for (std::size_t p = 0; p < 3; ++p) {
            CHECK(same(m.rbms[p].W, first.rbms[p].W));
            CHECK(same(m.rbms[p].b, first.rbms[p].b));
            CHECK(same(m.rbms[p].c, first.rbms[p].c));
        }
        CHECK(same(m.top.A, first.top.A));
        CHECK(same(m.top.W, first.top.W));
        CHECK(same(m.top.b, first.top.b));
    }
}

TEST_CASE("monitoring fewer epochs changes no parameter and no figure of the epochs it keeps") {
    const TdbnTrainingData data = random_training_data({7, 4}, 120, 30, 5);
    TdbnConfig cfg;
    cfg.hidden_per_part = 6;
    cfg.layer1 = short_schedule(7, 0);
    cfg.layer2 = short_schedule(5, 0);
    cfg.label_units = 3;
    TrainingCurves all, sparse;
    const auto every = tdbn_train(data, cfg, Variant::kRS, 3, 2, nullptr, &all, {}, {1});
    const auto third = tdbn_train(data, cfg, Variant::kRS, 3, 2, nullptr, &sparse, {}, {3});
    REQUIRE(every);
    REQUIRE(third);
    for (std::size_t p = 0; p < 2; ++p) {
        CHECK(same(every.value().rbms[p].W, third.value().rbms[p].W));
        CHECK(same(every.value().rbms[p].c, third.value().rbms[p].c));
    }
    CHECK(same(every.value().top.A, third.value().top.A));
    CHECK(same(every.value().top.b, third.value().top.b));
    // Epochs 0, 3 and the last (6; layer 2: 0, 3, 4) keep their figures, bit for bit.
    auto check_curve = [](const std::vector<EpochStats>& full, const std::vector<EpochStats>& kept,
                          const std::vector<int>& monitored) {
        REQUIRE(kept.size() == full.size());
        for (std::size_t e = 0; e < kept.size(); ++e) {
            CAPTURE(e);
            CHECK(kept[e].epoch == static_cast<int>(e));
            const bool on = std::find(monitored.begin(), monitored.end(), static_cast<int>(e)) !=
                            monitored.end();
            CHECK(kept[e].monitored == on);
            CHECK(full[e].monitored);
            if (on)
                CHECK(same_stats(kept[e], full[e]));
            else
                CHECK((std::isnan(kept[e].recon_error) && std::isnan(kept[e].free_energy)));
        }
    };
    for (std::size_t p = 0; p < 2; ++p) check_curve(all.rbm[p], sparse.rbm[p], {0, 3, 6});
    check_curve(all.top, sparse.top, {0, 3, 4});
}

TEST_CASE("TDBN training refuses a sequence without frames, before drawing from it") {
    TdbnTrainingData data = random_training_data({4, 3}, 60, 0, 7);
    data.sequences[1].frames.resize(7, 0);
    TdbnConfig cfg;
    cfg.hidden_per_part = 4;
    cfg.layer1 = short_schedule(2, 0);
    cfg.layer2 = short_schedule(2, 0);
    cfg.label_units = 2;
    const auto m = tdbn_train(data, cfg, Variant::kOriginal, 1, 2, nullptr, nullptr);
    REQUIRE_FALSE(m);
    CHECK(m.error().message == "training sequence has no frames");
}
