#pragma once
// The temporal layer of the TDBN (method.md section 4), over the concatenated hidden
// probabilities of the body-part RBMs. Conditioning: the `history` previous model steps
// x = [p_{t-H}; ...; p_{t-1}] (oldest first, each `frame_step` raw frames apart) and the control
// input: `control_channels` values u_1..u_C, each copied onto its own group of `label_units`
// clamped units, so y = [u_1 ... u_1, u_2 ... u_2, ...] (C * label_units units). The paper has one
// channel (walk 0, run 1) on 15 units; the gait layer (gait/gait_vocabulary.h) maps K named gaits
// onto K - 1 channels.
//
// clamped (the reproduction): no free hidden units; with the control units clamped CD reduces to
//   prediction  p_t = sigmoid((b + A x + W y) / T),  W y = sum_g (row sums of W's group g) u_g
//   update      d theta = lr * (v_t - p_t) [x; y; 1]   (logistic regression)
// free (for comparison): a conditional RBM with binary hidden units h, past-to-visible A and
//   past-to-hidden B weights on [x; y], visible-hidden weights V, trained by CD-1:
//   p(h | v, x) = sigmoid((c + B [x;y] + V' v) / T),  p(v | h, x) = sigmoid((b + A [x;y] + V h) /
//   T)

#include <span>
#include <vector>

#include "core/random.h"
#include "models/rbm.h"

namespace tdbn {

// A trajectory of visible vectors (one column per raw frame) and the control input it was
// recorded under (control_channels values, e.g. the weights of the gaits after the first).
struct LabelledSequence {
    Mat frames;
    Vec control;
    // Controls that change frame by frame (control_channels x frames, e.g. a turn rate read from
    // the data); empty: `control` for every frame. A window takes the controls of the frame it
    // predicts.
    Mat control_frames;

    // The controls of the window that predicts frame `t`.
    Eigen::Ref<const Vec> control_at(int t) const {
        if (control_frames.size()) return control_frames.col(t);
        return control;
    }
};

enum class TopLayerMode { kClamped, kFree };

struct TopLayer {
    TopLayerMode mode = TopLayerMode::kClamped;
    int history = 3;
    int frame_step = 3;
    int label_units = 15;      // clamped units per control channel
    int control_channels = 1;  // independent control inputs (the paper: 1, walk 0 .. run 1)
    int gibbs_steps = 10;      // free mode: mean-field iterations per prediction
    Mat A;                     // visible x (history * visible) [+ control units in free mode]
    Mat W;                     // clamped: visible x control units
    Vec b;                     // visible biases
    Mat B;                     // free: hidden x conditioning
    Mat V;                     // free: visible x hidden
    Vec c;                     // free: hidden biases

    int visible_count() const { return static_cast<int>(b.size()); }
    int conditioning_count() const { return history * visible_count(); }
    int control_units() const { return control_channels * label_units; }
};

// Parameters drawn from N(0, sd^2) in storage order (clamped: A, W, b); `free_hidden` is used in
// free mode only.
TopLayer top_layer_create(TopLayerMode mode, int visible, int history, int frame_step,
                          int label_units, int control_channels, int free_hidden, Real sd,
                          Rng& rng);

// Predicted visible vectors for conditioning X (history*visible x n) and controls U (n x
// control_channels, one row per sample). In free mode `start` (visible x n) seeds the mean-field
// iterations; typically the latest frame.
Mat top_layer_predict(const TopLayer& layer, const Mat& x, const Mat& controls, Real temperature,
                      const Mat& start);

// Clamped layer: per control channel, the row sums of its units' weights (visible x channels),
// so that W y = control_weights * u.
Mat top_layer_control_weights(const TopLayer& layer);

// Buffers for one-sample predictions, sized for one layer by top_layer_scratch (which also
// caches the control weights); top_layer_predict_into then allocates nothing.
struct TopLayerScratch {
    Mat control_weights;
    Vec z, conditioning, vbias, hbias, h;
};
TopLayerScratch top_layer_scratch(const TopLayer& layer);

// The prediction for one sample: conditioning x (history * visible), controls u (one per
// channel), written to `out` (visible). Free mode seeds its mean-field iterations with the
// latest history frame. Same arithmetic as top_layer_predict; allocates nothing.
void top_layer_predict_into(const TopLayer& layer, const Vec& x, const Vec& controls,
                            Real temperature, TopLayerScratch& scratch, Vec& out);

// Training windows: frames t, t+step, ..., target t + history*step, with t drawn in
// [0, len - history*step - 1) of a sequence drawn uniformly.
struct WindowBatch {
    Mat x;         // conditioning
    Mat v;         // targets
    Mat controls;  // n x control_channels: one row per window, so each channel is contiguous
    Mat start;     // the frame before each target
};
void window_fill(const std::vector<LabelledSequence>& seqs, int history, int step,
                 std::span<const std::pair<int, int>> picks, WindowBatch& out);
// Every window of every sequence, in order (for monitoring).
std::vector<std::pair<int, int>> window_all(const std::vector<LabelledSequence>& seqs, int history,
                                            int step);

// Monitoring figures on `batch` (method.md section 6): free energy = mean energy of the clamped
// configuration (free mode: mean conditional free energy), recon_error = one-step prediction
// MSE per unit, and the SESM terms with `constants`.
EpochStats top_layer_evaluate(const TopLayer& layer, const WindowBatch& batch, Real temperature,
                              const SesmTerms& constants);

// Trains in place with the reference scheme. With threads > 1 the calling thread and threads - 1
// workers (started once) share the work: clamped, each trains a range of the visible rows (rows
// are independent logistic regressions on the same batches); free, the calling thread trains.
// Each epoch's monitoring (of the epochs `monitor_epochs` names) runs during the next epoch, in
// chunks taken by whichever thread is free, and `on_epoch` is called on the calling thread once it
// is done (in epoch order; unmonitored epochs with NaN figures). The parameters and figures do not
// depend on `threads`, bit for bit. After the first epoch nothing is allocated. False when
// parameters became non-finite or the callback stopped.
bool top_layer_train(TopLayer& layer, const std::vector<LabelledSequence>& seqs,
                     const TrainingSchedule& schedule, const SesmTerms& sesm,
                     const SesmTerms& monitor_constants, MonitorEpochs monitor_epochs, Rng& rng,
                     int threads, const EpochCallback& on_epoch);

// Direction of one clamped update on a batch (exposed for the gradient tests).
struct ClampedDirection {
    Mat dA, dW;
    Vec db;
};
ClampedDirection clamped_direction(const TopLayer& layer, const WindowBatch& batch,
                                   Real temperature, const SesmTerms& sesm);

}  // namespace tdbn
