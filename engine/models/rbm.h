#pragma once
// Gaussian-Bernoulli RBM with temperature T (method.md section 3).
// Visible units are Gaussian with unit variance, hidden units binary:
//   p(h_j = 1 | v) = sigmoid((c_j + sum_i W_ij v_i) / T),   E[v | h] = b + W h
//   F(v) = sum_i (v_i - b_i)^2 / 2 - T sum_j softplus((c_j + W_j^T v) / T)

#include <chrono>
#include <functional>
#include <span>
#include <vector>

#include "core/random.h"
#include "models/linear_algebra.h"
#include "models/sesm.h"
#include "models/training_schedule.h"

namespace tdbn {

struct Rbm {
    Mat W;  // visible x hidden
    Vec b;  // visible biases
    Vec c;  // hidden biases

    int visible_count() const { return static_cast<int>(W.rows()); }
    int hidden_count() const { return static_cast<int>(W.cols()); }
};

// All parameters drawn from N(0, sd^2).
Rbm rbm_create(int visible, int hidden, Real sd, Rng& rng);

// p(h | v) for each column of V.
Mat rbm_hidden_probs(const Rbm& rbm, const Mat& v, Real temperature);

// E[v | h] for each column of H.
Mat rbm_visible_mean(const Rbm& rbm, const Mat& h);

// E[v | h] for one hidden vector, written to `out` (visible_count entries); allocates nothing.
void rbm_visible_mean_into(const Rbm& rbm, const Eigen::Ref<const Vec>& h, Eigen::Ref<Vec> out);

// F(v) for each column of V (double precision).
Eigen::VectorXd rbm_free_energy(const Rbm& rbm, const Mat& v, Real temperature);

// Gradient of the mean free energy over the columns of V with respect to W, b and c.
struct RbmGradient {
    Mat dW;
    Vec db, dc;
};
RbmGradient rbm_free_energy_grad(const Rbm& rbm, const Mat& v, Real temperature);

// Ascent direction of one reference CD sample scheme on the batch V0 (columns), batch-mean,
// with the SESM terms: h0 ~ p(h|v0); v1 = b + W h0 + N(0, I); h1 ~ p(h|v1); v2 = b + W h1;
// h2 = p(h|v2); direction = <v0 h0'> - <v2 h2'> (+ biases) - 2 alpha_r W - alpha_s dh/dtheta,
// with the sparsity on z = c + W' v0.
RbmGradient rbm_cd_direction(const Rbm& rbm, const Mat& v0, Real temperature, const SesmTerms& sesm,
                             Rng& rng);

// Scratch of rbm_cd_direction, reused from batch to batch (no allocation once sized for a batch
// size).
struct RbmWorkspace {
    Mat z0, z, p, h0, h1, v, sparsity_grad;
    SesmScratch sesm;
};
// The same direction written into `out`, with caller-owned scratch.
void rbm_cd_direction(const Rbm& rbm, const Mat& v0, Real temperature, const SesmTerms& sesm,
                      Rng& rng, RbmWorkspace& work, RbmGradient& out);

// Per-epoch figures, over the monitoring data (method.md section 6).
struct EpochStats {
    int epoch = 0;
    double temperature = 0;
    double free_energy = 0;  // mean F(v) (top layer: mean clamped energy)
    double recon_error =
        0;  // mean squared error per unit, mean-field (top layer: one-step prediction)
    double sparsity = 0;     // alpha_s * mean h(z) per sample
    double regulariser = 0;  // alpha_r * sum W^2
    double objective = 0;    // recon_error + sparsity + regulariser
    double seconds = 0;      // elapsed since training began
    bool monitored = true;   // false: the figures above were not computed (NaN) at this epoch
};

// The epochs whose monitoring figures (the free energy, errors and SESM terms over all the
// training data) are computed: epoch 0, every `every`-th after it and the last. Monitoring changes
// no parameter; it is a fifth of training's arithmetic on the reference split.
struct MonitorEpochs {
    int every = 1;  // 1: every epoch (what curves and figures need)
    bool at(int epoch, int epochs) const {
        return every <= 1 || epoch % every == 0 || epoch == epochs - 1;
    }
};

// An epoch's report when `MonitorEpochs` skips it: NaN figures, `monitored` false.
EpochStats unmonitored_epoch();

// Evaluates the monitoring figures of `rbm` on `data`; the SESM terms use `constants` (always
// the configured alphas, so variants are comparable).
EpochStats rbm_evaluate(const Rbm& rbm, const Mat& data, Real temperature,
                        const SesmTerms& constants);

// Monitoring data go in chunks of this many columns (small, cache-resident buffers).
constexpr Eigen::Index kRbmEvalChunk = 256;

// Buffers of the monitoring figures for one chunk size.
struct RbmEvalChunk {
    Mat z, p, recon;
    Eigen::ArrayXXf x, e;
    SesmScratch sesm;
};
// Buffers of the monitoring figures: the full chunks and the last, shorter one (no allocation
// once sized for an RBM's shape).
struct RbmEvalScratch {
    RbmEvalChunk full, tail;
};

// Sums of the monitoring figures over one chunk of columns.
struct RbmEvalSums {
    double softplus = 0, quad = 0, sq_err = 0, sparsity = 0;
};
// Number of chunks of `data`'s columns.
int rbm_eval_chunks(const Mat& data);
// The sums of chunk `chunk` of `data`'s columns.
RbmEvalSums rbm_evaluate_chunk(const Rbm& rbm, const Mat& data, int chunk, Real temperature,
                               Real gain, RbmEvalScratch& scratch);
// The figures from the sums of every chunk of `data` (added in chunk order: the same bits as
// rbm_evaluate).
EpochStats rbm_eval_stats(const Rbm& rbm, const Mat& data, std::span<const RbmEvalSums> chunks,
                          Real temperature, const SesmTerms& constants);
// Called after every epoch; return false to stop (the caller reports why).
using EpochCallback = std::function<bool(const EpochStats&)>;

// Completes `st` (epoch, temperature, seconds since `start`; NaN figures when the parameters
// are not finite), hands it to `on_epoch`, and says whether training may go on.
bool epoch_report(EpochStats st, bool finite, int epoch, Real temperature,
                  std::chrono::steady_clock::time_point start, const EpochCallback& on_epoch);

// Draws training samples: a segment (file) uniformly, then a column in it uniformly.
class SegmentSampler {
  public:
    // Segment i starts at column begin[i] and has length[i] > 0 columns; the two lists are of
    // the same size, at least one.
    SegmentSampler(std::vector<int> begin, const std::vector<int>& length);
    int draw(Rng& rng) const;

  private:
    std::vector<int> begin_;
    std::vector<DrawBound> length_;
    DrawBound segments_;
};

// One RBM's training with the reference scheme, epoch by epoch, so that several RBMs can share
// threads. train_epoch(e) keeps a copy of the parameters after epoch e; the monitoring of epoch e
// reads that copy and may run on other threads, chunk by chunk, while epoch e + 1 trains. Nothing
// is allocated after the first epoch. `rbm`, `data`, `sampler`, `schedule` and `rng` must outlive
// the trainer.
class RbmTrainer {
  public:
    RbmTrainer(Rbm& rbm, const Mat& data, const SegmentSampler& sampler,
               const TrainingSchedule& schedule, const SesmTerms& sesm, Rng& rng);

    // Trains epoch `epoch` (0, 1, ... in order); false when a parameter became NaN or Inf.
    bool train_epoch(int epoch);
    int eval_chunks() const { return rbm_eval_chunks(data_); }
    // The monitoring sums of chunk `chunk` after epoch `epoch` (the last trained or the one
    // before).
    RbmEvalSums evaluate_chunk(int epoch, int chunk, Real gain, RbmEvalScratch& scratch) const;
    // The figures of epoch `epoch` from the sums of all its chunks.
    EpochStats epoch_stats(int epoch, std::span<const RbmEvalSums> chunks,
                           const SesmTerms& constants) const;
    // Sizes `scratch` for this RBM's chunks (evaluates a full and the last chunk, results unused),
    // so that evaluate_chunk allocates nothing later. Safe while epoch 0 trains.
    void size_scratch(Real gain, RbmEvalScratch& scratch) const;

  private:
    const Rbm& copy_after(int epoch) const { return copies_[epoch % 2]; }
    // `n` frames drawn by the sampler, in draw order, as the columns of `batch`.
    void gather_batch(int n, Mat& batch);

    Rbm& rbm_;
    const Mat& data_;
    const SegmentSampler& sampler_;
    const TrainingSchedule& schedule_;
    SesmTerms sesm_;
    Rng& rng_;
    Mat vW_;
    Vec vb_, vc_;
    // Full batches and the epoch's last, shorter one each keep their buffers (nothing resized).
    struct BatchBuffers {
        Mat batch;
        RbmWorkspace work;
    } full_, tail_;
    RbmGradient g_;
    std::vector<int> picks_;  // the batch's frames, drawn before it is gathered
    Rbm copies_[2];           // parameters after the even and the odd epochs
};

// Trains `rbm` in place on the columns of `data` with the reference scheme. Returns false when
// a parameter became NaN or Inf (at the epoch reported to `on_epoch` last) or the callback stopped.
bool rbm_train(Rbm& rbm, const Mat& data, const SegmentSampler& sampler,
               const TrainingSchedule& schedule, const SesmTerms& sesm,
               const SesmTerms& monitor_constants, Rng& rng, const EpochCallback& on_epoch);

// Runs work(participant, iteration) for iterations 0 .. iterations - 1 on the calling thread
// (participant 0) and participants - 1 workers started once, in step: after each iteration, with
// the workers waiting, between(iteration) runs on the calling thread and says whether to go on.
// An exception from either stops the run and is rethrown here once every thread has stopped.
void run_in_lock_step(int participants, int iterations,
                      const std::function<void(int participant, int iteration)>& work,
                      const std::function<bool(int iteration)>& between);

}  // namespace tdbn
