#pragma once
// The Temporal Deep Belief Network: one Gaussian-Bernoulli RBM per body part (layer 1) under a
// temporal layer conditioned on the past and on the gait command (layer 2). Knows nothing of
// motion capture: it sees normalised feature vectors whose rows are split into parts.

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/rbm.h"
#include "models/top_layer.h"

namespace tdbn {

// Every number of method.md sections 3-5; defaults are the reference values.
struct TdbnConfig {
    int hidden_per_part = 30;
    TrainingSchedule layer1{};
    TrainingSchedule layer2 = [] {
        TrainingSchedule s;
        s.epochs = 40;
        s.temperature_every = 2;
        return s;
    }();
    TopLayerMode top_mode = TopLayerMode::kClamped;
    int history = 3;
    int frame_step = 3;
    int label_units = 15;
    int free_hidden = 15;
    int free_gibbs_steps = 10;
    Real feature_temperature = 0.6f;  // T of the layer-1 hidden probabilities the top layer sees
    Real alpha_r = 1e-5f;
    Real alpha_s = 2e-7f;
    Real sesm_gain = 1.0f;
};

struct Tdbn {
    std::vector<int> part_sizes;  // visible units of each RBM, in row order of the features
    std::vector<Rbm> rbms;
    TopLayer top;
    Real feature_temperature = 0.6f;

    int feature_count() const;
    int hidden_count() const;  // sum of the RBMs' hidden units = top-layer visible units
};

// Training input: normalised feature sequences (feature_count x frames), each with its control
// input (the same number of control channels in every sequence).
struct TdbnTrainingData {
    std::vector<int> part_sizes;
    std::vector<LabelledSequence> sequences;
};

// Per-epoch monitoring of every RBM and of the top layer, and the wall time of each stage.
struct TrainingCurves {
    std::vector<std::vector<EpochStats>> rbm;  // [part][epoch]
    std::vector<EpochStats> top;
    double layer1_seconds = 0, layer2_seconds = 0;
};

// Progress report: layer 1 or 2, the part index (layer 1) or 0, and that unit's epoch figures.
// Called from worker threads, serialised. Once, between the layers, it is called with
// (2, -1, {}) to say that layer 2 begins (layer 1 is finished).
using TrainingProgress = std::function<void(int layer, int unit, const EpochStats&)>;

// Trains both layers with the reference scheme; same seed and thread count give the same
// parameters bit for bit (each RBM and the top layer draw from their own random stream, so in
// fact any thread count gives the same result). `monitor` names the epochs whose figures are
// computed (the others are reported with `monitored` false); it changes no parameter. Fails with
// a message naming the layer and epoch when training produces NaN or Inf.
Result<Tdbn> tdbn_train(const TdbnTrainingData& data, const TdbnConfig& config, Variant variant,
                        std::uint64_t seed, int threads, const TrainingProgress& progress,
                        TrainingCurves* curves, const std::vector<std::string>& part_names = {},
                        MonitorEpochs monitor = {});

// Layer-1 hidden probabilities (hidden_count x n) of normalised features (feature_count x n).
Mat tdbn_encode(const Tdbn& model, const Mat& features, Real temperature);

// Normalised features (feature_count x n) from hidden probabilities: E[v|h] per part.
Mat tdbn_decode(const Tdbn& model, const Mat& hidden);

// The same for one vector, into `features` (feature_count entries); allocates nothing.
void tdbn_decode_into(const Tdbn& model, const Vec& hidden, Vec& features);

}  // namespace tdbn
