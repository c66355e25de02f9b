#include "models/rbm.h"

#include <algorithm>
#include <barrier>
#include <chrono>
#include <exception>
#include <latch>
#include <limits>
#include <thread>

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

void rbm_cd_direction(const Rbm& r, const Mat& v0, Real t, const SesmTerms& sesm, Rng& rng,
                      RbmWorkspace& w, RbmGradient& g) {
    const Eigen::Index n = v0.cols();
    const Real inv_t = Real(1) / t;
    // The matrices are a few dozen rows by `n` columns. Eigen's blocked products (GEMM) measured
    // faster here than lazy (unpacked) ones, and they fix the models' bytes: keep them.
    w.z0.noalias() = r.W.transpose() * v0;
    w.z0.colwise() += r.c;
    w.p.array() = sigmoid(w.z0.array() * inv_t);
    sample_bernoulli(w.p, w.h0, rng);
    w.v.noalias() = r.W * w.h0;
    w.v.colwise() += r.b;
    add_standard_normal(w.v, rng);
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

int rbm_eval_chunks(const Mat& data) {
    return static_cast<int>((data.cols() + kRbmEvalChunk - 1) / kRbmEvalChunk);
}

RbmEvalSums rbm_evaluate_chunk(const Rbm& r, const Mat& data, int chunk, Real t, Real gain,
                               RbmEvalScratch& scratch) {
    const Eigen::Index c0 = chunk * kRbmEvalChunk, n = std::min(kRbmEvalChunk, data.cols() - c0);
    RbmEvalChunk& w = n == kRbmEvalChunk ? scratch.full : scratch.tail;
    const auto v = data.middleCols(c0, n);
    w.z.noalias() = r.W.transpose() * v;
    w.z.colwise() += r.c;
    w.x = w.z.array() / t;
    // softplus(x) = max(x, 0) + log(1 + exp(-|x|))
    w.e = (-w.x.abs()).exp();
    RbmEvalSums s;
    s.softplus = sum_by_columns(w.x.max(Real(0))) + sum_log1p_unit(w.e);
    w.p = sigmoid(w.x).matrix();
    w.recon.noalias() = r.W * w.p;
    w.recon.colwise() += r.b;
    s.sparsity = sesm_sparsity(w.z, gain, w.sesm);
    s.quad = 0.5 * sum_by_columns((v.colwise() - r.b).colwise().squaredNorm());
    s.sq_err = sum_by_columns((w.recon - v).colwise().squaredNorm());
    return s;
}

EpochStats rbm_eval_stats(const Rbm& r, const Mat& data, std::span<const RbmEvalSums> chunks,
                          Real t, const SesmTerms& k) {
    double softplus_sum = 0, quad = 0, sq_err = 0, sparsity = 0;
    for (const RbmEvalSums& c : chunks) {
        softplus_sum += c.softplus;
        quad += c.quad;
        sq_err += c.sq_err;
        sparsity += c.sparsity;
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
    std::vector<RbmEvalSums> chunks(static_cast<std::size_t>(rbm_eval_chunks(data)));
    for (std::size_t c = 0; c < chunks.size(); ++c)
        chunks[c] = rbm_evaluate_chunk(r, data, static_cast<int>(c), t, k.gain, scratch);
    return rbm_eval_stats(r, data, chunks, t, k);
}

EpochStats unmonitored_epoch() {
    EpochStats st;
    st.free_energy = st.recon_error = st.sparsity = st.regulariser = st.objective =
        std::numeric_limits<double>::quiet_NaN();
    st.monitored = false;
    return st;
}

bool epoch_report(EpochStats st, bool finite, int epoch, Real t,
                  std::chrono::steady_clock::time_point start, const EpochCallback& on_epoch) {
    st.epoch = epoch;
    st.temperature = t;
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!finite)
        st.free_energy = st.recon_error = st.objective = std::numeric_limits<double>::quiet_NaN();
    const bool go_on = on_epoch ? on_epoch(st) : true;
    return finite && go_on;
}

SegmentSampler::SegmentSampler(std::vector<int> begin, const std::vector<int>& length)
    : begin_(std::move(begin)), segments_(begin_.size()) {
    for (int n : length) length_.emplace_back(static_cast<std::uint64_t>(n));
}

int SegmentSampler::draw(Rng& rng) const {
    const std::size_t seg = static_cast<std::size_t>(rng.below(segments_));
    return begin_[seg] + static_cast<int>(rng.below(length_[seg]));
}

RbmTrainer::RbmTrainer(Rbm& rbm, const Mat& data, const SegmentSampler& sampler,
                       const TrainingSchedule& schedule, const SesmTerms& sesm, Rng& rng)
    : rbm_(rbm),
      data_(data),
      sampler_(sampler),
      schedule_(schedule),
      sesm_(sesm),
      rng_(rng),
      vW_(Mat::Zero(rbm.W.rows(), rbm.W.cols())),
      vb_(Vec::Zero(rbm.b.size())),
      vc_(Vec::Zero(rbm.c.size())),
      copies_{rbm, rbm} {
    picks_.reserve(static_cast<std::size_t>(std::max(schedule.batch_size, 1)));
}

void RbmTrainer::gather_batch(int n, Mat& batch) {
    // The draws first, then the columns, fetched ahead: the frames are scattered over data that
    // outgrows the caches, so each column's load would otherwise wait on memory in turn.
    picks_.resize(static_cast<std::size_t>(n));
    for (int& pick : picks_) pick = sampler_.draw(rng_);
    const Eigen::Index bytes = data_.rows() * static_cast<Eigen::Index>(sizeof(Real));
    for (int pick : picks_) {
        const char* column = reinterpret_cast<const char*>(data_.col(pick).data());
        for (Eigen::Index at = 0; at < bytes; at += 64) __builtin_prefetch(column + at);
        __builtin_prefetch(column + bytes - 1);
    }
    for (int k = 0; k < n; ++k) batch.col(k) = data_.col(picks_[static_cast<std::size_t>(k)]);
}

bool RbmTrainer::train_epoch(int epoch) {
    const TrainingSchedule& s = schedule_;
    const int per_epoch =
        s.samples_per_epoch > 0 ? s.samples_per_epoch : static_cast<int>(data_.cols());
    const Real t = s.temperature(epoch);
    const Real m = s.momentum(epoch);
    for (int done = 0; done < per_epoch; done += s.batch_size) {
        const int n = std::min(s.batch_size, per_epoch - done);
        BatchBuffers& b = n == s.batch_size ? full_ : tail_;
        b.batch.resize(data_.rows(), n);
        gather_batch(n, b.batch);
        rbm_cd_direction(rbm_, b.batch, t, sesm_, rng_, b.work, g_);
        sgd_apply(rbm_.W, vW_, g_.dW, s, m);
        sgd_apply(rbm_.b, vb_, g_.db, s, m);
        sgd_apply(rbm_.c, vc_, g_.dc, s, m);
    }
    copies_[epoch % 2] = rbm_;
    return all_finite(rbm_);
}

RbmEvalSums RbmTrainer::evaluate_chunk(int epoch, int chunk, Real gain,
                                       RbmEvalScratch& scratch) const {
    return rbm_evaluate_chunk(copy_after(epoch), data_, chunk, schedule_.temperature(epoch), gain,
                              scratch);
}

EpochStats RbmTrainer::epoch_stats(int epoch, std::span<const RbmEvalSums> chunks,
                                   const SesmTerms& k) const {
    return rbm_eval_stats(copy_after(epoch), data_, chunks, schedule_.temperature(epoch), k);
}

void RbmTrainer::size_scratch(Real gain, RbmEvalScratch& scratch) const {
    if (eval_chunks() == 0) return;
    // copies_[1] holds the initial parameters until epoch 1 ends.
    rbm_evaluate_chunk(copies_[1], data_, 0, schedule_.temperature(0), gain, scratch);
    rbm_evaluate_chunk(copies_[1], data_, eval_chunks() - 1, schedule_.temperature(0), gain,
                       scratch);
}

bool rbm_train(Rbm& r, const Mat& data, const SegmentSampler& sampler, const TrainingSchedule& s,
               const SesmTerms& sesm, const SesmTerms& monitor, Rng& rng,
               const EpochCallback& on_epoch) {
    const auto start = std::chrono::steady_clock::now();
    RbmTrainer trainer(r, data, sampler, s, sesm, rng);
    RbmEvalScratch scratch;
    std::vector<RbmEvalSums> chunks(static_cast<std::size_t>(trainer.eval_chunks()));
    for (int epoch = 0; epoch < s.epochs; ++epoch) {
        const bool finite = trainer.train_epoch(epoch);
        if (finite)
            for (int c = 0; c < trainer.eval_chunks(); ++c)
                chunks[static_cast<std::size_t>(c)] =
                    trainer.evaluate_chunk(epoch, c, monitor.gain, scratch);
        if (!epoch_report(finite ? trainer.epoch_stats(epoch, chunks, monitor) : EpochStats{},
                          finite, epoch, s.temperature(epoch), start, on_epoch))
            return false;
    }
    return true;
}

void run_in_lock_step(int participants, int iterations, const std::function<void(int, int)>& work,
                      const std::function<bool(int)>& between) {
    participants = std::max(participants, 1);
    std::barrier sync(participants);
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(participants));
    bool stop = false;
    auto run = [&](int p) {
        for (int i = 0; i < iterations; ++i) {
            try {
                work(p, i);
            } catch (...) {
                errors[static_cast<std::size_t>(p)] = std::current_exception();
            }
            sync.arrive_and_wait();
            if (p == 0) {
                const bool failed = std::any_of(errors.begin(), errors.end(),
                                                [](const auto& e) { return e != nullptr; });
                try {
                    stop = failed || !between(i);
                } catch (...) {
                    errors[0] = std::current_exception();
                    stop = true;
                }
            }
            sync.arrive_and_wait();
            if (stop) break;
        }
    };
    // Workers start once all exist, so a failed thread creation leaves none waiting for it.
    std::latch created(1);
    bool abandon = false;
    std::vector<std::thread> workers;
    try {
        for (int p = 1; p < participants; ++p)
            workers.emplace_back([&, p] {
                created.wait();
                if (!abandon) run(p);
            });
    } catch (...) {
        abandon = true;
        created.count_down();
        for (auto& w : workers) w.join();
        throw;
    }
    created.count_down();
    run(0);
    for (auto& w : workers) w.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace tdbn
