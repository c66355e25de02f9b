#include "models/rbm.h"

#include <chrono>
#include <limits>

#include "models/sampling.h"

namespace tdbn {
namespace {

bool all_finite(const Rbm& r) { return r.W.allFinite() && r.b.allFinite() && r.c.allFinite(); }

}  // namespace

Rbm rbm_create(int visible, int hidden, Real sd, Rng& rng) {
    Rbm r;
    r.W.resize(visible, hidden);
    r.b.resize(visible);
    r.c.resize(hidden);
    fill_normal(r.W, sd, rng);
    fill_normal(r.b, sd, rng);
    fill_normal(r.c, sd, rng);
    return r;
}

Mat rbm_hidden_probs(const Rbm& r, const Mat& v, Real t) {
    Mat pre = r.W.transpose() * v;
    pre.colwise() += r.c;
    return sigmoid(pre.array() / t).matrix();
}

Mat rbm_visible_mean(const Rbm& r, const Mat& h) {
    Mat v = r.W * h;
    v.colwise() += r.b;
    return v;
}

void rbm_visible_mean_into(const Rbm& r, const Eigen::Ref<const Vec>& h, Eigen::Ref<Vec> out) {
    out.noalias() = r.W * h;
    out += r.b;
}

Eigen::VectorXd rbm_free_energy(const Rbm& r, const Mat& v, Real t) {
    const Eigen::MatrixXd vd = v.cast<double>(), Wd = r.W.cast<double>();
    const Eigen::VectorXd bd = r.b.cast<double>(), cd = r.c.cast<double>();
    Eigen::MatrixXd pre = Wd.transpose() * vd;
    pre.colwise() += cd;
    const double td = t;
    const Eigen::ArrayXXd x = pre.array() / td;
    const Eigen::ArrayXXd sp = x.max(0.0) + (-(x.abs())).exp().log1p();
    const Eigen::VectorXd quad = 0.5 * (vd.colwise() - bd).colwise().squaredNorm().transpose();
    return quad - td * sp.colwise().sum().matrix().transpose();
}

RbmGradient rbm_free_energy_grad(const Rbm& r, const Mat& v, Real t) {
    // dF/dW_ij = -v_i p_j, dF/db_i = b_i - v_i, dF/dc_j = -p_j  (p = p(h|v) at temperature t)
    const Mat p = rbm_hidden_probs(r, v, t);
    const Real inv_n = Real(1) / static_cast<Real>(v.cols());
    RbmGradient g;
    g.dW = -(v * p.transpose()) * inv_n;
    g.db = r.b - v.rowwise().mean();
    g.dc = -p.rowwise().mean();
    return g;
}

void rbm_cd_direction(const Rbm& r, const Mat& v0, Real t, const SesmTerms& sesm, Rng& rng, RbmWorkspace& w,
                      RbmGradient& g) {
    const Eigen::Index n = v0.cols();
    const Real inv_t = Real(1) / t;
    // The matrices are a few dozen rows by `n` columns: lazy (unpacked) products beat GEMM here.
    w.z0.noalias() = r.W.transpose() * v0;
    w.z0.colwise() += r.c;
    w.p.array() = sigmoid(w.z0.array() * inv_t);
    sample_bernoulli(w.p, w.h0, rng);
    w.v.noalias() = r.W * w.h0;
    w.v.colwise() += r.b;
    for (Eigen::Index i = 0; i < w.v.size(); ++i) w.v.data()[i] += static_cast<Real>(rng.normal());
    w.z.noalias() = r.W.transpose() * w.v;
    w.z.colwise() += r.c;
    w.p.array() = sigmoid(w.z.array() * inv_t);
    sample_bernoulli(w.p, w.h1, rng);
    w.v.noalias() = r.W * w.h1;  // v2
    w.v.colwise() += r.b;
    w.z.noalias() = r.W.transpose() * w.v;
    w.z.colwise() += r.c;
    w.p.array() = sigmoid(w.z.array() * inv_t);  // h2
    // Positive hidden statistics, with the sparsity term folded in: dh/dc_j = dh/dz_j.
    if (sesm.alpha_s != 0) {
        sesm_sparsity_grad(w.z0, sesm.gain, w.sesm, w.sparsity_grad);
        w.h0 -= sesm.alpha_s * w.sparsity_grad;
    }
    const Real inv_n = Real(1) / static_cast<Real>(n);
    g.dW.noalias() = v0 * w.h0.transpose();
    g.dW.noalias() -= w.v * w.p.transpose();
    g.dW *= inv_n;
    if (sesm.alpha_r != 0) g.dW -= (2 * sesm.alpha_r) * r.W;
    g.db = (v0 - w.v).rowwise().sum() * inv_n;
    g.dc = (w.h0 - w.p).rowwise().sum() * inv_n;
}

RbmGradient rbm_cd_direction(const Rbm& r, const Mat& v0, Real t, const SesmTerms& sesm, Rng& rng) {
    RbmWorkspace w;
    RbmGradient g;
    rbm_cd_direction(r, v0, t, sesm, rng, w, g);
    return g;
}

EpochStats rbm_evaluate(const Rbm& r, const Mat& data, Real t, const SesmTerms& k, RbmEvalScratch& scratch) {
    // Column chunks keep the buffers small and cache-resident.
    constexpr Eigen::Index kChunk = 256;
    double softplus_sum = 0, quad = 0, sq_err = 0, sparsity = 0;
    for (Eigen::Index c0 = 0; c0 < data.cols(); c0 += kChunk) {
        const Eigen::Index n = std::min(kChunk, data.cols() - c0);
        RbmEvalChunk& w = n == kChunk ? scratch.full : scratch.tail;
        const auto v = data.middleCols(c0, n);
        w.z.noalias() = r.W.transpose() * v;
        w.z.colwise() += r.c;
        w.x = w.z.array() / t;
        w.sp = softplus(w.x);  // evaluated in float first so it vectorises
        softplus_sum += w.sp.template cast<double>().sum();
        quad += 0.5 * (v.colwise() - r.b).array().square().template cast<double>().sum();
        w.p = sigmoid(w.x).matrix();
        w.recon.noalias() = r.W * w.p;
        w.recon.colwise() += r.b;
        sq_err += (w.recon - v).array().square().template cast<double>().sum();
        sparsity += sesm_sparsity(w.z, k.gain, w.sesm);
    }
    EpochStats s;
    s.temperature = t;
    const double n = static_cast<double>(data.cols());
    s.free_energy = (quad - static_cast<double>(t) * softplus_sum) / n;
    s.recon_error = sq_err / static_cast<double>(data.size());
    s.sparsity = k.alpha_s * sparsity / n;
    s.regulariser = k.alpha_r * static_cast<double>(r.W.squaredNorm());
    s.objective = s.recon_error + s.sparsity + s.regulariser;
    return s;
}

EpochStats rbm_evaluate(const Rbm& r, const Mat& data, Real t, const SesmTerms& k) {
    RbmEvalScratch scratch;
    return rbm_evaluate(r, data, t, k, scratch);
}

bool epoch_report(EpochStats st, bool finite, int epoch, Real t, std::chrono::steady_clock::time_point start,
                  const EpochCallback& on_epoch) {
    st.epoch = epoch;
    st.temperature = t;
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!finite) st.free_energy = st.recon_error = st.objective = std::numeric_limits<double>::quiet_NaN();
    const bool go_on = on_epoch ? on_epoch(st) : true;
    return finite && go_on;
}

int SegmentSampler::draw(Rng& rng) const {
    const std::size_t seg = static_cast<std::size_t>(rng.below(begin.size()));
    return begin[seg] + static_cast<int>(rng.below(static_cast<std::uint64_t>(length[seg])));
}

bool rbm_train(Rbm& r, const Mat& data, const SegmentSampler& sampler, const TrainingSchedule& s,
               const SesmTerms& sesm, const SesmTerms& monitor, Rng& rng, const EpochCallback& on_epoch) {
    const auto start = std::chrono::steady_clock::now();
    const int per_epoch = s.samples_per_epoch > 0 ? s.samples_per_epoch : static_cast<int>(data.cols());
    Mat vW = Mat::Zero(r.W.rows(), r.W.cols());
    Vec vb = Vec::Zero(r.b.size()), vc = Vec::Zero(r.c.size());
    // Full batches and the epoch's last, shorter one each keep their own buffers, so nothing is
    // resized (reallocated) from epoch to epoch.
    struct BatchBuffers {
        Mat batch;
        RbmWorkspace work;
    };
    BatchBuffers full, tail;
    RbmGradient g;
    RbmEvalScratch eval;
    for (int epoch = 0; epoch < s.epochs; ++epoch) {
        const Real t = s.temperature(epoch);
        const Real m = s.momentum(epoch);
        for (int done = 0; done < per_epoch; done += s.batch_size) {
            const int n = std::min(s.batch_size, per_epoch - done);
            BatchBuffers& b = n == s.batch_size ? full : tail;
            b.batch.resize(data.rows(), n);
            for (int k = 0; k < n; ++k) b.batch.col(k) = data.col(sampler.draw(rng));
            rbm_cd_direction(r, b.batch, t, sesm, rng, b.work, g);
            sgd_apply(r.W, vW, g.dW, s, m);
            sgd_apply(r.b, vb, g.db, s, m);
            sgd_apply(r.c, vc, g.dc, s, m);
        }
        const bool finite = all_finite(r);
        if (!epoch_report(finite ? rbm_evaluate(r, data, t, monitor, eval) : EpochStats{}, finite, epoch, t, start,
                          on_epoch))
            return false;
    }
    return true;
}

}  // namespace tdbn
