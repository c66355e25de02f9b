#include "models/top_layer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <optional>

#include "models/sampling.h"

namespace tdbn {
namespace {

// Rows of the product kernel's register panel. Row blocks made of whole panels keep every row on
// the kernel path it takes in one product over all rows, so products split into such blocks (to
// keep Eigen's packed operands on the stack, or to share rows among threads) give the same bits.
constexpr int kPanelRows = Eigen::internal::gebp_traits<Real, Real>::mr;

// Most rows of a left operand with `depth` columns that Eigen packs on the stack (above
// EIGEN_STACK_ALLOCATION_LIMIT bytes it allocates on the heap for every product): whole panels.
Eigen::Index rows_per_product(Eigen::Index depth) {
    const auto rows = static_cast<Eigen::Index>(EIGEN_STACK_ALLOCATION_LIMIT / sizeof(Real)) /
                      std::max<Eigen::Index>(depth, 1);
    return std::max<Eigen::Index>(kPanelRows, rows / kPanelRows * kPanelRows);
}

// out = lhs * rhs, row block by row block (whole panels): the bits of one product, no heap.
template <class Lhs, class Rhs, class Out>
void product_by_row_blocks(const Lhs& lhs, const Rhs& rhs, Out& out) {
    out.resize(lhs.rows(), rhs.cols());
    const Eigen::Index step = rows_per_product(lhs.cols());
    for (Eigen::Index r = 0; r < lhs.rows(); r += step) {
        const Eigen::Index n = std::min(step, lhs.rows() - r);
        out.middleRows(r, n).noalias() = lhs.middleRows(r, n) * rhs;
    }
}

// Row sums of the weights of control channel g's units.
auto channel_weights(const Mat& W, int g, int units) {
    return W.middleCols(static_cast<Eigen::Index>(g) * units, units).rowwise().sum();
}

// [x; u_1 ... u_1; u_2 ... u_2; ...] for the free layer's conditioning input, into `c`.
void free_conditioning(const TopLayer& l, const Mat& x, const Mat& u, Mat& c) {
    c.resize(x.rows() + l.control_units(), x.cols());
    c.topRows(x.rows()) = x;
    for (int g = 0; g < l.control_channels; ++g)
        c.middleRows(x.rows() + g * l.label_units, l.label_units).noalias() =
            Vec::Ones(l.label_units) * u.col(g).transpose();
}

// Clamped pre-activation z = b + A x + W y (each channel's units all carry its value u_g) for the
// rows of A, W and b (the whole layer or a range of its visible units); `channel` is scratch.
void clamped_preactivation(const Mat& A, const Mat& W, const Vec& b, int units, const Mat& x,
                           const Mat& u, Vec& channel, Mat& z) {
    product_by_row_blocks(A, x, z);
    z.colwise() += b;
    for (int g = 0; g < static_cast<int>(u.cols()); ++g) {
        channel = channel_weights(W, g, units);
        z.noalias() += channel * u.col(g).transpose();
    }
}

bool layer_finite(const TopLayer& l) {
    return l.A.allFinite() && l.W.allFinite() && l.b.allFinite() && l.B.allFinite() &&
           l.V.allFinite() && l.c.allFinite();
}

// Buffers of the free layer's batch prediction (mean-field iterations).
struct FreePredictScratch {
    Mat cond, vbias, hbias, h, hz, vz;
};

// top_layer_predict of a free layer into `v`, with caller-owned buffers.
void free_predict(const TopLayer& l, const Mat& x, const Mat& u, Real t, const Mat& start,
                  FreePredictScratch& s, Mat& v) {
    free_conditioning(l, x, u, s.cond);
    product_by_row_blocks(l.A, s.cond, s.vbias);
    s.vbias.colwise() += l.b;
    s.hbias.noalias() = l.B * s.cond;
    s.hbias.colwise() += l.c;
    v = start;
    for (int k = 0; k < l.gibbs_steps; ++k) {
        s.hz.noalias() = l.V.transpose() * v;
        s.h = sigmoid((s.hbias + s.hz).array() / t).matrix();
        s.vz.noalias() = l.V * s.h;
        v = sigmoid((s.vbias + s.vz).array() / t).matrix();
    }
}

}  // namespace

TopLayer top_layer_create(TopLayerMode mode, int visible, int history, int frame_step,
                          int label_units, int control_channels, int free_hidden, Real sd,
                          Rng& rng) {
    TopLayer l;
    l.mode = mode;
    l.history = history;
    l.frame_step = frame_step;
    l.label_units = label_units;
    l.control_channels = control_channels;
    const int nx = history * visible, nu = l.control_units();
    l.b.resize(visible);
    if (mode == TopLayerMode::kClamped) {
        l.A.resize(visible, nx);
        l.W.resize(visible, nu);
        fill_normal(l.A, sd, rng);
        fill_normal(l.W, sd, rng);
        fill_normal(l.b, sd, rng);
    } else {
        l.A.resize(visible, nx + nu);
        l.B.resize(free_hidden, nx + nu);
        l.V.resize(visible, free_hidden);
        l.c.resize(free_hidden);
        fill_normal(l.A, sd, rng);
        fill_normal(l.B, sd, rng);
        fill_normal(l.V, sd, rng);
        fill_normal(l.b, sd, rng);
        fill_normal(l.c, sd, rng);
    }
    return l;
}

Mat top_layer_predict(const TopLayer& l, const Mat& x, const Mat& u, Real t, const Mat& start) {
    Mat v;
    if (l.mode == TopLayerMode::kClamped) {
        Vec channel;
        clamped_preactivation(l.A, l.W, l.b, l.label_units, x, u, channel, v);
        v.array() = sigmoid(v.array() / t);
        return v;
    }
    FreePredictScratch s;
    free_predict(l, x, u, t, start, s, v);
    return v;
}

Mat top_layer_control_weights(const TopLayer& l) {
    Mat w(l.visible_count(), l.control_channels);
    if (l.mode == TopLayerMode::kClamped)
        for (int g = 0; g < l.control_channels; ++g)
            w.col(g) = channel_weights(l.W, g, l.label_units);
    return w;
}

TopLayerScratch top_layer_scratch(const TopLayer& l) {
    TopLayerScratch s;
    s.control_weights = top_layer_control_weights(l);
    s.z.resize(l.visible_count());
    if (l.mode == TopLayerMode::kFree) {
        s.conditioning.resize(l.conditioning_count() + l.control_units());
        s.vbias.resize(l.visible_count());
        s.hbias.resize(l.B.rows());
        s.h.resize(l.B.rows());
    }
    return s;
}

void top_layer_predict_into(const TopLayer& l, const Vec& x, const Vec& u, Real t,
                            TopLayerScratch& s, Vec& out) {
    const int nv = l.visible_count();
    if (l.mode == TopLayerMode::kClamped) {
        s.z.noalias() = l.A * x;
        if (l.control_channels == 1) {
            s.z += l.b + s.control_weights.col(0) * u[0];
        } else {
            s.z += l.b;
            for (int g = 0; g < l.control_channels; ++g) s.z += s.control_weights.col(g) * u[g];
        }
        out.array() = sigmoid(s.z.array() / t);
        return;
    }
    const int nx = l.conditioning_count();
    s.conditioning.head(nx) = x;
    for (int g = 0; g < l.control_channels; ++g)
        s.conditioning.segment(nx + g * l.label_units, l.label_units).setConstant(u[g]);
    s.vbias.noalias() = l.A * s.conditioning;
    s.vbias += l.b;
    s.hbias.noalias() = l.B * s.conditioning;
    s.hbias += l.c;
    out = x.tail(nv);
    for (int k = 0; k < l.gibbs_steps; ++k) {
        s.h.noalias() = l.V.transpose() * out;
        s.h += s.hbias;
        s.h.array() = sigmoid(s.h.array() / t);
        s.z.noalias() = l.V * s.h;
        s.z += s.vbias;
        out.array() = sigmoid(s.z.array() / t);
    }
}

void window_fill(const std::vector<LabelledSequence>& seqs, int history, int step,
                 std::span<const std::pair<int, int>> picks, WindowBatch& out) {
    const int nv = static_cast<int>(seqs.front().frames.rows());
    const int n = static_cast<int>(picks.size());
    out.x.resize(history * nv, n);
    out.v.resize(nv, n);
    out.start.resize(nv, n);
    out.controls.resize(n, seqs.front().control.size());
    for (int k = 0; k < n; ++k) {
        const auto& [s, t] = picks[k];
        const Mat& f = seqs[s].frames;
        for (int h = 0; h < history; ++h) out.x.block(h * nv, k, nv, 1) = f.col(t + h * step);
        out.v.col(k) = f.col(t + history * step);
        out.start.col(k) = f.col(t + (history - 1) * step);
        out.controls.row(k) = seqs[s].control_at(t + history * step).transpose();
    }
}

std::vector<std::pair<int, int>> window_all(const std::vector<LabelledSequence>& seqs, int history,
                                            int step) {
    std::vector<std::pair<int, int>> all;
    for (int s = 0; s < static_cast<int>(seqs.size()); ++s) {
        const int limit = static_cast<int>(seqs[s].frames.cols()) - history * step - 1;
        for (int t = 0; t < limit; ++t) all.emplace_back(s, t);
    }
    return all;
}

namespace {

// Buffers of one clamped update on a batch, for a range of the visible rows.
struct ClampedScratch {
    Mat z, e, sparsity_grad;
    Vec channel, ey;
    SesmScratch sesm;
};

// The clamped update direction for the rows of A, W and b (the whole layer or a range of its
// visible units), targets `v` of those rows, into `d`:
//   e = v - p - alpha_s dh/dz;  dA = <e x'> - 2 alpha_r A;  dW = <e y'> - 2 alpha_r W;  db = <e>.
void clamped_rows_direction(const Mat& A, const Mat& W, const Vec& b, int units, const Mat& x,
                            const Mat& v, const Mat& u, Real t, const SesmTerms& sesm,
                            ClampedScratch& s, ClampedDirection& d) {
    clamped_preactivation(A, W, b, units, x, u, s.channel, s.z);
    s.e = v - sigmoid(s.z.array() / t).matrix();
    if (sesm.alpha_s != 0) {
        sesm_sparsity_grad(s.z, sesm.gain, s.sesm, s.sparsity_grad);
        s.e -= sesm.alpha_s * s.sparsity_grad;
    }
    const Real inv_n = Real(1) / static_cast<Real>(x.cols());
    d.dA.noalias() =
        inv_n * (s.e * x.transpose());  // the scale applied by the product: one pass, the same bits
    d.dW.resize(W.rows(), W.cols());
    for (int g = 0; g < static_cast<int>(u.cols()); ++g) {
        s.ey.noalias() = s.e * u.col(g);
        s.ey *= inv_n;
        d.dW.middleCols(g * units, units) = s.ey.replicate(1, units);
    }
    d.db = s.e.rowwise().sum() * inv_n;
    if (sesm.alpha_r != 0) {
        d.dA -= (2 * sesm.alpha_r) * A;
        d.dW -= (2 * sesm.alpha_r) * W;
    }
}

}  // namespace

ClampedDirection clamped_direction(const TopLayer& l, const WindowBatch& b, Real t,
                                   const SesmTerms& sesm) {
    ClampedScratch s;
    ClampedDirection d;
    clamped_rows_direction(l.A, l.W, l.b, l.label_units, b.x, b.v, b.controls, t, sesm, s, d);
    return d;
}

namespace {

// Sums of the monitoring figures over one chunk of windows.
struct EvalSums {
    double energy = 0, sq_err = 0, sparsity = 0;
};

// Buffers of the monitoring figures of one chunk size.
struct EvalScratch {
    WindowBatch chunk;
    Mat z, p, vb, zh, hz;
    Vec channel;
    Eigen::ArrayXXf sp;
    SesmScratch sesm;
    FreePredictScratch predict;
};

// Monitoring windows go in chunks of this many: no large buffers, and cache-resident.
constexpr Eigen::Index kEvalChunk = 64;

// The buffers for full chunks and for the last, shorter one (nothing is resized once sized).
struct EvalBuffers {
    EvalScratch full, tail;
    EvalScratch& of(Eigen::Index n) { return n == kEvalChunk ? full : tail; }
};

// The figures of the windows in `s.chunk`.
EvalSums evaluate_chunk(const TopLayer& l, Real t, Real gain, EvalScratch& s) {
    const WindowBatch& b = s.chunk;
    EvalSums e;
    if (l.mode == TopLayerMode::kClamped) {
        clamped_preactivation(l.A, l.W, l.b, l.label_units, b.x, b.controls, s.channel, s.z);
        // Energy of the clamped configuration: -(b + A x)' v - y' W' v.
        e.energy = -static_cast<double>(s.z.cwiseProduct(b.v).sum());
        s.p = sigmoid(s.z.array() / t).matrix();
        e.sq_err = static_cast<double>((s.p - b.v).squaredNorm());
        e.sparsity = sesm_sparsity(s.z, gain, s.sesm);
    } else {
        free_conditioning(l, b.x, b.controls, s.predict.cond);
        product_by_row_blocks(l.A, s.predict.cond, s.vb);
        s.vb.colwise() += l.b;
        s.zh.noalias() = l.B * s.predict.cond;
        s.zh.noalias() += l.V.transpose() * b.v;
        s.zh.colwise() += l.c;
        s.sp = s.zh.array() / t;
        s.sp = softplus(s.sp);
        e.energy = -static_cast<double>(s.vb.cwiseProduct(b.v).sum()) -
                   static_cast<double>(t) * s.sp.template cast<double>().sum();
        free_predict(l, b.x, b.controls, t, b.start, s.predict, s.p);
        e.sq_err = static_cast<double>((s.p - b.v).squaredNorm());
        e.sparsity = sesm_sparsity(s.zh, gain, s.sesm);
    }
    return e;
}

// The epoch figures from the chunk sums (added in chunk order) over `windows` windows.
EpochStats eval_stats(const TopLayer& l, std::span<const EvalSums> chunks, Eigen::Index windows,
                      Real t, const SesmTerms& k) {
    EvalSums total;
    for (const EvalSums& e : chunks) {
        total.energy += e.energy;
        total.sq_err += e.sq_err;
        total.sparsity += e.sparsity;
    }
    EpochStats s;
    s.temperature = t;
    const double n = static_cast<double>(windows);
    s.free_energy = total.energy / n;
    s.recon_error = total.sq_err / (n * l.visible_count());
    s.sparsity = k.alpha_s * total.sparsity / n;
    s.regulariser = k.alpha_r * static_cast<double>(l.A.squaredNorm() + l.W.squaredNorm() +
                                                    l.B.squaredNorm() + l.V.squaredNorm());
    s.objective = s.recon_error + s.sparsity + s.regulariser;
    return s;
}

}  // namespace

EpochStats top_layer_evaluate(const TopLayer& l, const WindowBatch& b, Real t, const SesmTerms& k) {
    EvalBuffers buffers;
    std::vector<EvalSums> chunks;
    for (Eigen::Index c0 = 0; c0 < b.x.cols(); c0 += kEvalChunk) {
        const Eigen::Index n = std::min(kEvalChunk, b.x.cols() - c0);
        EvalScratch& s = buffers.of(n);
        s.chunk.x = b.x.middleCols(c0, n);
        s.chunk.v = b.v.middleCols(c0, n);
        s.chunk.start = b.start.middleCols(c0, n);
        s.chunk.controls = b.controls.middleRows(c0, n);
        chunks.push_back(evaluate_chunk(l, t, k.gain, s));
    }
    return eval_stats(l, chunks, b.x.cols(), t, k);
}

namespace {

// One CD-1 direction of the free conditional RBM on a batch.
struct FreeDirection {
    Mat dA, dB, dV;
    Vec db, dc;
};

// Buffers of free_direction.
struct FreeScratch {
    Mat cond, vbias, hbias, z0, p0, h0, v1, p1, pos, ev, eh, visible_product, hidden_product,
        sparsity_grad;
    SesmScratch sesm;
};

void free_direction(const TopLayer& l, const WindowBatch& b, Real t, const SesmTerms& sesm,
                    Rng& rng, FreeScratch& s, FreeDirection& d) {
    free_conditioning(l, b.x, b.controls, s.cond);
    product_by_row_blocks(l.A, s.cond, s.vbias);
    s.vbias.colwise() += l.b;
    s.hbias.noalias() = l.B * s.cond;
    s.hbias.colwise() += l.c;
    s.z0 = s.hbias;
    s.z0.noalias() += l.V.transpose() * b.v;
    s.p0 = sigmoid(s.z0.array() / t).matrix();
    sample_bernoulli(s.p0, s.h0, rng);
    s.visible_product.noalias() = l.V * s.h0;
    s.v1 = sigmoid((s.vbias + s.visible_product).array() / t).matrix();
    s.hidden_product.noalias() = l.V.transpose() * s.v1;
    s.p1 = sigmoid((s.hbias + s.hidden_product).array() / t).matrix();
    s.pos = s.p0;
    if (sesm.alpha_s != 0) {
        sesm_sparsity_grad(s.z0, sesm.gain, s.sesm, s.sparsity_grad);
        s.pos -= sesm.alpha_s * s.sparsity_grad;
    }
    const Real inv_n = Real(1) / static_cast<Real>(b.x.cols());
    s.ev = b.v - s.v1;
    s.eh = s.pos - s.p1;
    d.dV.noalias() = b.v * s.pos.transpose();
    d.dV.noalias() -= s.v1 * s.p1.transpose();
    d.dV *= inv_n;
    d.dA.noalias() =
        inv_n * (s.ev * s.cond.transpose());  // the scale applied by the products: the same bits
    d.dB.noalias() = inv_n * (s.eh * s.cond.transpose());
    d.db = s.ev.rowwise().sum() * inv_n;
    d.dc = s.eh.rowwise().sum() * inv_n;
    if (sesm.alpha_r != 0) {
        d.dA -= (2 * sesm.alpha_r) * l.A;
        d.dB -= (2 * sesm.alpha_r) * l.B;
        d.dV -= (2 * sesm.alpha_r) * l.V;
    }
}

// The batches of an epoch: `per_epoch` windows in batches of `batch_size` (the last may be
// shorter), each a sequence drawn uniformly, then a start in it.
struct WindowDraws {
    const std::vector<LabelledSequence>* seqs = nullptr;
    std::vector<int> usable;  // sequences longer than the history span
    int span = 0;
    std::vector<DrawBound> starts;  // per usable sequence: its window starts
    DrawBound sequences;
    // Works out the bounds of the draws, once `usable` is filled.
    void prepare() {
        sequences = DrawBound(usable.size());
        for (int seq : usable)
            starts.emplace_back(static_cast<std::uint64_t>((*seqs)[seq].frames.cols() - span - 1));
    }
    // Appends `n` draws to `picks`, in the order of the reference scheme.
    void draw(Rng& rng, int n, std::vector<std::pair<int, int>>& picks) const {
        for (int k = 0; k < n; ++k) {
            const std::size_t u = static_cast<std::size_t>(rng.below(sequences));
            picks.emplace_back(usable[u], static_cast<int>(rng.below(starts[u])));
        }
    }
};

// Conditioning x, the targets' rows [row, row + rows) and the controls of the windows `picks`.
void fill_rows(const std::vector<LabelledSequence>& seqs, int history, int step,
               std::span<const std::pair<int, int>> picks, int row, int rows, Mat& x, Mat& v,
               Mat& u) {
    const int nv = static_cast<int>(seqs.front().frames.rows());
    const int n = static_cast<int>(picks.size());
    x.resize(history * nv, n);
    v.resize(rows, n);
    u.resize(n, seqs.front().control.size());
    for (int k = 0; k < n; ++k) {
        const auto& [s, t] = picks[static_cast<std::size_t>(k)];
        const Mat& f = seqs[s].frames;
        for (int h = 0; h < history; ++h) x.block(h * nv, k, nv, 1) = f.col(t + h * step);
        v.col(k) = f.col(t + history * step).segment(row, rows);
        u.row(k) = seqs[s].control_at(t + history * step).transpose();
    }
}

// A contiguous range of the clamped layer's visible rows with its own copy of their parameters
// and velocities. Rows of the clamped update are independent (each visible unit is a logistic
// regression on [x; y; 1]), so ranges train on their own, on the same batches, in parallel.
struct ClampedRows {
    int row = 0, rows = 0;
    Mat A, W, vA, vW;
    Vec b, vb;
    ClampedDirection d;
    struct Batch {
        Mat x, v, u;
        ClampedScratch scratch;
    } full, tail;

    ClampedRows(const TopLayer& l, int first, int count)
        : row(first),
          rows(count),
          A(l.A.middleRows(first, count)),
          W(l.W.middleRows(first, count)),
          vA(Mat::Zero(count, l.A.cols())),
          vW(Mat::Zero(count, l.W.cols())),
          b(l.b.segment(first, count)),
          vb(Vec::Zero(count)) {}

    // One epoch over the batches of `picks`.
    void train_epoch(const TopLayer& l, const std::vector<LabelledSequence>& seqs,
                     std::span<const std::pair<int, int>> picks, const TrainingSchedule& s, Real t,
                     Real m, const SesmTerms& sesm) {
        for (std::size_t done = 0; done < picks.size();
             done += static_cast<std::size_t>(s.batch_size)) {
            const auto batch = picks.subspan(
                done, std::min(picks.size() - done, static_cast<std::size_t>(s.batch_size)));
            Batch& bf = static_cast<int>(batch.size()) == s.batch_size ? full : tail;
            fill_rows(seqs, l.history, l.frame_step, batch, row, rows, bf.x, bf.v, bf.u);
            clamped_rows_direction(A, W, b, l.label_units, bf.x, bf.v, bf.u, t, sesm, bf.scratch,
                                   d);
            sgd_apply(A, vA, d.dA, s, m);
            sgd_apply(W, vW, d.dW, s, m);
            sgd_apply(b, vb, d.db, s, m);
        }
    }
    bool finite() const { return A.allFinite() && W.allFinite() && b.allFinite(); }
    // Copies the range's parameters into `layer`.
    void store(TopLayer& layer) const {
        layer.A.middleRows(row, rows) = A;
        layer.W.middleRows(row, rows) = W;
        layer.b.segment(row, rows) = b;
    }
};

// Splits `rows` into at most `parts` contiguous ranges of whole panels, balanced by rows.
std::vector<std::pair<int, int>> row_ranges(int rows, int parts) {
    const int panels = (rows + kPanelRows - 1) / kPanelRows;
    parts = std::clamp(parts, 1, std::max(panels, 1));
    std::vector<std::pair<int, int>> out;
    for (int p = 0; p < parts; ++p) {
        const int first = panels * p / parts * kPanelRows,
                  last = std::min(rows, panels * (p + 1) / parts * kPanelRows);
        out.emplace_back(first, last - first);
    }
    return out;
}

// The free layer trained on one thread: its velocities and buffers.
struct FreeTrainer {
    Mat vA, vB, vV;
    Vec vb, vc;
    std::vector<std::pair<int, int>> picks;
    struct Batch {
        WindowBatch windows;
        FreeScratch scratch;
    } full, tail;  // full batches and the epoch's last, shorter one
    FreeDirection d;

    FreeTrainer(const TopLayer& l, int batch_size)
        : vA(Mat::Zero(l.A.rows(), l.A.cols())),
          vB(Mat::Zero(l.B.rows(), l.B.cols())),
          vV(Mat::Zero(l.V.rows(), l.V.cols())),
          vb(Vec::Zero(l.b.size())),
          vc(Vec::Zero(l.c.size())) {
        picks.reserve(static_cast<std::size_t>(batch_size));
    }

    // One epoch of `per_epoch` windows; draws from `rng` in the order of the reference scheme.
    void train_epoch(TopLayer& l, const WindowDraws& draws, int per_epoch,
                     const TrainingSchedule& s, Real t, Real m, const SesmTerms& sesm, Rng& rng) {
        for (int done = 0; done < per_epoch; done += s.batch_size) {
            const int n = std::min(s.batch_size, per_epoch - done);
            Batch& b = n == s.batch_size ? full : tail;
            picks.clear();
            draws.draw(rng, n, picks);
            window_fill(*draws.seqs, l.history, l.frame_step, picks, b.windows);
            free_direction(l, b.windows, t, sesm, rng, b.scratch, d);
            sgd_apply(l.A, vA, d.dA, s, m);
            sgd_apply(l.B, vB, d.dB, s, m);
            sgd_apply(l.V, vV, d.dV, s, m);
            sgd_apply(l.b, vb, d.db, s, m);
            sgd_apply(l.c, vc, d.dc, s, m);
        }
    }
};

}  // namespace

bool top_layer_train(TopLayer& l, const std::vector<LabelledSequence>& seqs,
                     const TrainingSchedule& s, const SesmTerms& sesm, const SesmTerms& monitor,
                     MonitorEpochs monitor_epochs, Rng& rng, int threads,
                     const EpochCallback& on_epoch) {
    const auto start = std::chrono::steady_clock::now();
    WindowDraws draws{&seqs, {}, l.history * l.frame_step, {}, {}};
    int total_frames = 0;
    for (int i = 0; i < static_cast<int>(seqs.size()); ++i) {
        total_frames += static_cast<int>(seqs[i].frames.cols());
        if (seqs[i].frames.cols() > draws.span + 1) draws.usable.push_back(i);
    }
    if (draws.usable.empty() || s.epochs < 1) return !draws.usable.empty();
    draws.prepare();
    const int per_epoch = s.samples_per_epoch > 0 ? s.samples_per_epoch : total_frames;
    const bool clamped = l.mode == TopLayerMode::kClamped;

    // Participants: the calling thread and persistent workers. Clamped: each trains a range of
    // the visible rows; free: the calling thread trains, a second one only monitors. Every
    // participant then evaluates chunks of the previous epoch's monitoring windows.
    const int participants =
        clamped ? static_cast<int>(row_ranges(l.visible_count(), std::max(threads, 1)).size())
                : std::clamp(threads, 1, 2);
    std::vector<ClampedRows> ranges;
    if (clamped)
        for (const auto& [first, count] : row_ranges(l.visible_count(), participants))
            ranges.emplace_back(l, first, count);
    std::optional<FreeTrainer> free_trainer;
    if (!clamped) free_trainer.emplace(l, s.batch_size);
    // Clamped: an epoch's windows are drawn before it starts (the batches' draws are all the random
    // numbers the clamped layer uses, so the order is that of the reference scheme).
    std::vector<std::pair<int, int>> picks[2];
    if (clamped) {
        for (auto& p : picks) p.reserve(static_cast<std::size_t>(per_epoch));
        draws.draw(rng, per_epoch, picks[0]);
    }

    // Monitoring of epoch e runs during epoch e + 1 on snapshots[e % 2], chunk by chunk, each
    // chunk taken by whichever participant is free; the sums are added in chunk order.
    const std::vector<std::pair<int, int>> windows = window_all(seqs, l.history, l.frame_step);
    const auto window_count = static_cast<Eigen::Index>(windows.size());
    const int chunks = static_cast<int>((window_count + kEvalChunk - 1) / kEvalChunk);
    TopLayer snapshots[2] = {l, l};
    std::vector<EvalSums> chunk_sums[2] = {std::vector<EvalSums>(chunks),
                                           std::vector<EvalSums>(chunks)};
    std::atomic<int> next_chunk[2] = {0, 0};
    std::vector<EvalBuffers> eval(static_cast<std::size_t>(participants));
    auto evaluate_one = [&](int p, const TopLayer& snap, int c, Real t) {
        const Eigen::Index c0 = c * kEvalChunk, n = std::min(kEvalChunk, window_count - c0);
        EvalScratch& es = eval[static_cast<std::size_t>(p)].of(n);
        window_fill(
            seqs, l.history, l.frame_step,
            std::span(windows).subspan(static_cast<std::size_t>(c0), static_cast<std::size_t>(n)),
            es.chunk);
        return evaluate_chunk(snap, t, monitor.gain, es);
    };
    auto evaluate = [&](int p, int epoch) {
        if (!monitor_epochs.at(epoch, s.epochs)) return;
        for (int c; (c = next_chunk[epoch % 2].fetch_add(1)) < chunks;)
            chunk_sums[epoch % 2][static_cast<std::size_t>(c)] =
                evaluate_one(p, snapshots[epoch % 2], c, s.temperature(epoch));
    };

    // Iteration i: participant p trains epoch i (i < epochs), stores its rows in snapshots[i % 2]
    // and evaluates epoch i - 1; the calling thread also draws epoch i + 1's windows. Then, with
    // every participant waiting, the calling thread reports epoch i - 1 and checks epoch i.
    std::vector<char> finite(static_cast<std::size_t>(participants), 1);
    auto work = [&](int p, int i) {
        // Chunks go to whichever participant is free: each sizes its buffers for a full and the
        // last chunk first (on the initial parameters, results unused).
        if (i == 0 && chunks > 0) {
            evaluate_one(p, snapshots[1], 0, s.temperature(0));
            evaluate_one(p, snapshots[1], chunks - 1, s.temperature(0));
        }
        if (i < s.epochs) {
            const Real t = s.temperature(i), m = s.momentum(i);
            if (clamped) {
                ClampedRows& r = ranges[static_cast<std::size_t>(p)];
                r.train_epoch(l, seqs, picks[i % 2], s, t, m, sesm);
                r.store(snapshots[i % 2]);
                finite[static_cast<std::size_t>(p)] = r.finite();
            } else if (p == 0) {
                free_trainer->train_epoch(l, draws, per_epoch, s, t, m, sesm, rng);
                snapshots[i % 2] = l;
                finite[0] = layer_finite(l);
            }
        }
        if (i >= 1) evaluate(p, i - 1);
        if (p == 0 && clamped && i + 1 < s.epochs) {
            picks[(i + 1) % 2].clear();
            draws.draw(rng, per_epoch, picks[(i + 1) % 2]);
        }
    };
    bool ok = true;
    int trained = -1;  // the last epoch every participant finished training
    auto between = [&](int i) -> bool {
        const bool epoch_finite = i >= s.epochs || std::all_of(finite.begin(), finite.end(),
                                                               [](char f) { return f != 0; });
        if (i >= 1) {
            const int e = i - 1;
            const EpochStats st = monitor_epochs.at(e, s.epochs)
                                      ? eval_stats(snapshots[e % 2], chunk_sums[e % 2],
                                                   window_count, s.temperature(e), monitor)
                                      : unmonitored_epoch();
            const bool go_on = epoch_report(st, true, e, s.temperature(e), start, on_epoch);
            if (!go_on && epoch_finite) return ok = false;
        }
        if (!epoch_finite) {
            epoch_report(EpochStats{}, false, i, s.temperature(i), start, on_epoch);
            return ok = false;
        }
        if (i < s.epochs) trained = i;
        next_chunk[i % 2] = 0;  // epoch i is evaluated in the next iteration
        return true;
    };
    run_in_lock_step(participants, s.epochs + 1, work, between);
    if (clamped && trained >= 0) {
        const TopLayer& last = snapshots[trained % 2];
        l.A = last.A;
        l.W = last.W;
        l.b = last.b;
    }
    return ok;
}

}  // namespace tdbn
