#include "models/top_layer.h"

#include <algorithm>
#include <chrono>
#include <thread>
#include <limits>

#include "models/sampling.h"

namespace tdbn {
namespace {

// Row sums of the weights of control channel g's units.
auto channel_weights(const Mat& W, int g, int units) { return W.middleCols(static_cast<Eigen::Index>(g) * units, units).rowwise().sum(); }

// [x; u_1 ... u_1; u_2 ... u_2; ...] for the free layer's conditioning input.
Mat free_conditioning(const TopLayer& l, const Mat& x, const Mat& u) {
    Mat c(x.rows() + l.control_units(), x.cols());
    c.topRows(x.rows()) = x;
    for (int g = 0; g < l.control_channels; ++g)
        c.middleRows(x.rows() + g * l.label_units, l.label_units) = Vec::Ones(l.label_units) * u.col(g).transpose();
    return c;
}

// Clamped pre-activation b + A x + W y (each channel's units all carry its value u_g).
Mat clamped_preactivation(const TopLayer& l, const Mat& x, const Mat& u) {
    Mat z = l.A * x;
    z.colwise() += l.b;
    for (int g = 0; g < l.control_channels; ++g) z.noalias() += channel_weights(l.W, g, l.label_units) * u.col(g).transpose();
    return z;
}

bool layer_finite(const TopLayer& l) {
    return l.A.allFinite() && l.W.allFinite() && l.b.allFinite() && l.B.allFinite() && l.V.allFinite() &&
           l.c.allFinite();
}

}  // namespace

TopLayer top_layer_create(TopLayerMode mode, int visible, int history, int frame_step, int label_units,
                          int control_channels, int free_hidden, Real sd, Rng& rng) {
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
    if (l.mode == TopLayerMode::kClamped) return sigmoid(clamped_preactivation(l, x, u).array() / t).matrix();
    const Mat cond = free_conditioning(l, x, u);
    Mat vbias = l.A * cond;
    vbias.colwise() += l.b;
    Mat hbias = l.B * cond;
    hbias.colwise() += l.c;
    Mat v = start;
    for (int k = 0; k < l.gibbs_steps; ++k) {
        const Mat h = sigmoid((hbias + l.V.transpose() * v).array() / t).matrix();
        v = sigmoid((vbias + l.V * h).array() / t).matrix();
    }
    return v;
}

Mat top_layer_control_weights(const TopLayer& l) {
    Mat w(l.visible_count(), l.control_channels);
    if (l.mode == TopLayerMode::kClamped)
        for (int g = 0; g < l.control_channels; ++g) w.col(g) = channel_weights(l.W, g, l.label_units);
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

void top_layer_predict_into(const TopLayer& l, const Vec& x, const Vec& u, Real t, TopLayerScratch& s, Vec& out) {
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
    for (int g = 0; g < l.control_channels; ++g) s.conditioning.segment(nx + g * l.label_units, l.label_units).setConstant(u[g]);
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
                 const std::vector<std::pair<int, int>>& picks, WindowBatch& out) {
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
        out.controls.row(k) = seqs[s].control.transpose();
    }
}

std::vector<std::pair<int, int>> window_all(const std::vector<LabelledSequence>& seqs, int history, int step) {
    std::vector<std::pair<int, int>> all;
    for (int s = 0; s < static_cast<int>(seqs.size()); ++s) {
        const int limit = static_cast<int>(seqs[s].frames.cols()) - history * step - 1;
        for (int t = 0; t < limit; ++t) all.emplace_back(s, t);
    }
    return all;
}

ClampedDirection clamped_direction(const TopLayer& l, const WindowBatch& b, Real t, const SesmTerms& sesm) {
    const Mat z = clamped_preactivation(l, b.x, b.controls);
    Mat e = b.v - sigmoid(z.array() / t).matrix();
    if (sesm.alpha_s != 0) e -= sesm.alpha_s * sesm_sparsity_grad(z, sesm.gain);
    const Real inv_n = Real(1) / static_cast<Real>(b.x.cols());
    ClampedDirection d;
    d.dA.noalias() = (e * b.x.transpose()) * inv_n;
    d.dW.resize(l.W.rows(), l.W.cols());
    for (int g = 0; g < l.control_channels; ++g) {
        const Vec ey = (e * b.controls.col(g)) * inv_n;
        d.dW.middleCols(g * l.label_units, l.label_units) = ey.replicate(1, l.label_units);
    }
    d.db = e.rowwise().sum() * inv_n;
    if (sesm.alpha_r != 0) {
        d.dA -= (2 * sesm.alpha_r) * l.A;
        d.dW -= (2 * sesm.alpha_r) * l.W;
    }
    return d;
}

namespace {

// Sums of the monitoring figures over one chunk of windows.
struct EvalSums {
    double energy = 0, sq_err = 0, sparsity = 0;
};

EvalSums evaluate_chunk(const TopLayer& l, const WindowBatch& b, Real t, Real gain) {
    EvalSums e;
    if (l.mode == TopLayerMode::kClamped) {
        const Mat z = clamped_preactivation(l, b.x, b.controls);
        // Energy of the clamped configuration: -(b + A x)' v - y' W' v.
        e.energy = -static_cast<double>(z.cwiseProduct(b.v).sum());
        const Mat p = sigmoid(z.array() / t).matrix();
        e.sq_err = static_cast<double>((p - b.v).squaredNorm());
        e.sparsity = sesm_sparsity(z, gain);
    } else {
        const Mat cond = free_conditioning(l, b.x, b.controls);
        Mat vb = l.A * cond;
        vb.colwise() += l.b;
        Mat zh = l.B * cond + l.V.transpose() * b.v;
        zh.colwise() += l.c;
        const Eigen::ArrayXXf sp = softplus((zh.array() / t).eval());
        e.energy = -static_cast<double>(vb.cwiseProduct(b.v).sum()) - static_cast<double>(t) * sp.template cast<double>().sum();
        const Mat p = top_layer_predict(l, b.x, b.controls, t, b.start);
        e.sq_err = static_cast<double>((p - b.v).squaredNorm());
        e.sparsity = sesm_sparsity(zh, gain);
    }
    return e;
}

}  // namespace

EpochStats top_layer_evaluate(const TopLayer& l, const WindowBatch& b, Real t, const SesmTerms& k) {
    // Small column chunks: no large temporaries per epoch (heap churn costs page faults).
    constexpr Eigen::Index kChunk = 64;
    EvalSums total;
    WindowBatch chunk;
    for (Eigen::Index c0 = 0; c0 < b.x.cols(); c0 += kChunk) {
        const Eigen::Index n = std::min(kChunk, b.x.cols() - c0);
        chunk.x = b.x.middleCols(c0, n);
        chunk.v = b.v.middleCols(c0, n);
        chunk.start = b.start.middleCols(c0, n);
        chunk.controls = b.controls.middleRows(c0, n);
        const EvalSums e = evaluate_chunk(l, chunk, t, k.gain);
        total.energy += e.energy;
        total.sq_err += e.sq_err;
        total.sparsity += e.sparsity;
    }
    EpochStats s;
    s.temperature = t;
    const double n = static_cast<double>(b.x.cols());
    s.free_energy = total.energy / n;
    s.recon_error = total.sq_err / static_cast<double>(b.v.size());
    s.sparsity = k.alpha_s * total.sparsity / n;
    s.regulariser = k.alpha_r * static_cast<double>(l.A.squaredNorm() + l.W.squaredNorm() + l.B.squaredNorm() + l.V.squaredNorm());
    s.objective = s.recon_error + s.sparsity + s.regulariser;
    return s;
}

namespace {

// One CD-1 direction of the free conditional RBM on a batch.
struct FreeDirection {
    Mat dA, dB, dV;
    Vec db, dc;
};
FreeDirection free_direction(const TopLayer& l, const WindowBatch& b, Real t, const SesmTerms& sesm, Rng& rng) {
    const Mat cond = free_conditioning(l, b.x, b.controls);
    Mat vbias = l.A * cond;
    vbias.colwise() += l.b;
    Mat hbias = l.B * cond;
    hbias.colwise() += l.c;
    const Mat z0 = hbias + l.V.transpose() * b.v;
    const Mat p0 = sigmoid(z0.array() / t).matrix();
    Mat h0;
    sample_bernoulli(p0, h0, rng);
    const Mat v1 = sigmoid((vbias + l.V * h0).array() / t).matrix();
    const Mat p1 = sigmoid((hbias + l.V.transpose() * v1).array() / t).matrix();
    Mat pos = p0;
    if (sesm.alpha_s != 0) pos -= sesm.alpha_s * sesm_sparsity_grad(z0, sesm.gain);
    const Real inv_n = Real(1) / static_cast<Real>(b.x.cols());
    FreeDirection d;
    const Mat ev = b.v - v1, eh = pos - p1;
    d.dV = (b.v * pos.transpose() - v1 * p1.transpose()) * inv_n;
    d.dA = (ev * cond.transpose()) * inv_n;
    d.dB = (eh * cond.transpose()) * inv_n;
    d.db = ev.rowwise().sum() * inv_n;
    d.dc = eh.rowwise().sum() * inv_n;
    if (sesm.alpha_r != 0) {
        d.dA -= (2 * sesm.alpha_r) * l.A;
        d.dB -= (2 * sesm.alpha_r) * l.B;
        d.dV -= (2 * sesm.alpha_r) * l.V;
    }
    return d;
}

}  // namespace

namespace {

// Velocities of the clamped layer's parameters.
struct ClampedVelocity {
    Mat A, W;
    Vec b;
};

// One clamped update on a batch (the direction of clamped_direction, then the SGD step).
void clamped_update(TopLayer& l, ClampedVelocity& vel, const WindowBatch& b, Real t, Real m, const SesmTerms& sesm,
                    const TrainingSchedule& s) {
    const ClampedDirection d = clamped_direction(l, b, t, sesm);
    sgd_apply(l.A, vel.A, d.dA, s, m);
    sgd_apply(l.W, vel.W, d.dW, s, m);
    sgd_apply(l.b, vel.b, d.db, s, m);
}

}  // namespace

bool top_layer_train(TopLayer& l, const std::vector<LabelledSequence>& seqs, const TrainingSchedule& s,
                     const SesmTerms& sesm, const SesmTerms& monitor, Rng& rng, int threads,
                     const EpochCallback& on_epoch) {
    const auto start = std::chrono::steady_clock::now();
    const int span = l.history * l.frame_step;
    std::vector<int> usable;
    int total_frames = 0;
    for (int i = 0; i < static_cast<int>(seqs.size()); ++i) {
        total_frames += static_cast<int>(seqs[i].frames.cols());
        if (seqs[i].frames.cols() > span + 1) usable.push_back(i);
    }
    if (usable.empty()) return false;
    const int per_epoch = s.samples_per_epoch > 0 ? s.samples_per_epoch : total_frames;
    WindowBatch monitor_batch;
    window_fill(seqs, l.history, l.frame_step, window_all(seqs, l.history, l.frame_step), monitor_batch);
    const bool clamped = l.mode == TopLayerMode::kClamped;
    ClampedVelocity clamped_vel{Mat::Zero(l.A.rows(), l.A.cols()), Mat::Zero(l.W.rows(), l.W.cols()),
                                Vec::Zero(l.b.size())};
    Mat vB = Mat::Zero(l.B.rows(), l.B.cols()), vV = Mat::Zero(l.V.rows(), l.V.cols());
    Vec vc = Vec::Zero(l.c.size());
    WindowBatch batch;
    std::vector<std::pair<int, int>> picks;
    // With a second thread, an epoch's monitoring (a third of the work) runs on a snapshot of the
    // parameters while the next epoch trains; it never feeds back, so the result is unchanged.
    const bool async_monitor = threads > 1;
    TopLayer snapshot;
    EpochStats pending;
    int pending_epoch = 0;
    Real pending_t = 0;
    std::thread monitor_thread;
    auto flush = [&]() -> bool {
        if (!monitor_thread.joinable()) return true;
        monitor_thread.join();
        return epoch_report(pending, true, pending_epoch, pending_t, start, on_epoch);
    };
    for (int epoch = 0; epoch < s.epochs; ++epoch) {
        const Real t = s.temperature(epoch);
        const Real m = s.momentum(epoch);
        for (int done = 0; done < per_epoch; done += s.batch_size) {
            const int n = std::min(s.batch_size, per_epoch - done);
            picks.clear();
            for (int k = 0; k < n; ++k) {
                const int seq = usable[rng.below(usable.size())];
                const int limit = static_cast<int>(seqs[seq].frames.cols()) - span - 1;
                picks.emplace_back(seq, static_cast<int>(rng.below(static_cast<std::uint64_t>(limit))));
            }
            window_fill(seqs, l.history, l.frame_step, picks, batch);
            if (clamped) {
                clamped_update(l, clamped_vel, batch, t, m, sesm, s);
            } else {
                const FreeDirection d = free_direction(l, batch, t, sesm, rng);
                sgd_apply(l.A, clamped_vel.A, d.dA, s, m);
                sgd_apply(l.B, vB, d.dB, s, m);
                sgd_apply(l.V, vV, d.dV, s, m);
                sgd_apply(l.b, clamped_vel.b, d.db, s, m);
                sgd_apply(l.c, vc, d.dc, s, m);
            }
        }
        if (!layer_finite(l)) {
            flush();
            epoch_report(EpochStats{}, false, epoch, t, start, on_epoch);
            return false;
        }
        if (!async_monitor) {
            if (!epoch_report(top_layer_evaluate(l, monitor_batch, t, monitor), true, epoch, t, start, on_epoch))
                return false;
            continue;
        }
        if (!flush()) return false;
        snapshot = l;
        pending_epoch = epoch;
        pending_t = t;
        monitor_thread = std::thread([&] { pending = top_layer_evaluate(snapshot, monitor_batch, pending_t, monitor); });
    }
    return flush();
}

}  // namespace tdbn
