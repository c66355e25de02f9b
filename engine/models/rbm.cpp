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

RbmGradient rbm_cd_direction(const Rbm& r, const Mat& v0, Real t, const SesmTerms& sesm, Rng& rng) {
    const Eigen::Index n = v0.cols();
    Mat z0 = r.W.transpose() * v0;
    z0.colwise() += r.c;
    const Mat p0 = sigmoid(z0.array() / t).matrix();
    Mat h0;
    sample_bernoulli(p0, h0, rng);
    Mat v1 = rbm_visible_mean(r, h0);
    for (Eigen::Index i = 0; i < v1.size(); ++i) v1.data()[i] += static_cast<Real>(rng.normal());
    Mat h1;
    sample_bernoulli(rbm_hidden_probs(r, v1, t), h1, rng);
    const Mat v2 = rbm_visible_mean(r, h1);
    const Mat h2 = rbm_hidden_probs(r, v2, t);
    // Positive hidden statistics, with the sparsity term folded in: dh/dc_j = dh/dz_j.
    Mat pos = h0;
    if (sesm.alpha_s != 0) pos -= sesm.alpha_s * sesm_sparsity_grad(z0, sesm.gain);
    const Real inv_n = Real(1) / static_cast<Real>(n);
    RbmGradient g;
    g.dW.noalias() = v0 * pos.transpose();
    g.dW.noalias() -= v2 * h2.transpose();
    g.dW *= inv_n;
    if (sesm.alpha_r != 0) g.dW -= (2 * sesm.alpha_r) * r.W;
    g.db = (v0 - v2).rowwise().sum() * inv_n;
    g.dc = (pos - h2).rowwise().sum() * inv_n;
    return g;
}

EpochStats rbm_evaluate(const Rbm& r, const Mat& data, Real t, const SesmTerms& k) {
    EpochStats s;
    s.temperature = t;
    const double n = static_cast<double>(data.cols());
    Mat z = r.W.transpose() * data;
    z.colwise() += r.c;
    // Free energy: vectorised float terms, summed in double.
    const auto x = (z.array() / t).eval();
    const Eigen::ArrayXXf sp = softplus(x);  // evaluated in float first so it vectorises
    const double softplus_sum = sp.template cast<double>().sum();
    const double quad = 0.5 * (data.colwise() - r.b).array().square().template cast<double>().sum();
    s.free_energy = (quad - static_cast<double>(t) * softplus_sum) / n;
    const Mat p = sigmoid(x).matrix();
    Mat recon = r.W * p;
    recon.colwise() += r.b;
    s.recon_error = (recon - data).array().square().template cast<double>().sum() / static_cast<double>(data.size());
    s.sparsity = k.alpha_s * sesm_sparsity(z, k.gain) / n;
    s.regulariser = k.alpha_r * static_cast<double>(r.W.squaredNorm());
    s.objective = s.recon_error + s.sparsity + s.regulariser;
    return s;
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
    Mat batch(data.rows(), s.batch_size);
    for (int epoch = 0; epoch < s.epochs; ++epoch) {
        const Real t = s.temperature(epoch);
        const Real m = s.momentum(epoch);
        for (int done = 0; done < per_epoch; done += s.batch_size) {
            const int n = std::min(s.batch_size, per_epoch - done);
            batch.resize(data.rows(), n);
            for (int k = 0; k < n; ++k) batch.col(k) = data.col(sampler.draw(rng));
            const RbmGradient g = rbm_cd_direction(r, batch, t, sesm, rng);
            sgd_apply(r.W, vW, g.dW, s, m);
            sgd_apply(r.b, vb, g.db, s, m);
            sgd_apply(r.c, vc, g.dc, s, m);
        }
        const bool finite = all_finite(r);
        if (!epoch_report(finite ? rbm_evaluate(r, data, t, monitor) : EpochStats{}, finite, epoch, t, start, on_epoch))
            return false;
    }
    return true;
}

}  // namespace tdbn
