// The RBM, SESM and temporal-layer formulas against finite differences and exact enumeration.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "models/rbm.h"
#include "models/top_layer.h"

using namespace tdbn;

namespace {
Mat random_mat(int r, int c, double sd, Rng& rng) {
    Mat m(r, c);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<Real>(sd * rng.normal());
    return m;
}
double mean_free_energy(const Rbm& r, const Mat& v, Real t) {
    return rbm_free_energy(r, v, t).mean();
}
}  // namespace

TEST_CASE("free energy equals -log of the summed-out joint for a small RBM") {
    Rng rng(3);
    Rbm r = rbm_create(3, 4, 0.5f, rng);
    const Mat v = random_mat(3, 1, 1.0, rng);
    const Real t = 0.8f;
    // F(v) = -T log sum_h exp(-E(v,h)/T) with E = |v-b|^2/2 - c'h - v'Wh, up to T-scaling of the
    // quadratic.
    double sum = 0.0;
    for (int h = 0; h < 16; ++h) {
        double e = 0.0;
        for (int j = 0; j < 4; ++j)
            if (h >> j & 1) e -= r.c[j] + (r.W.col(j).transpose() * v)(0, 0);
        sum += std::exp(-e / t);
    }
    const double quad = 0.5 * (v - r.b).squaredNorm();
    CHECK(rbm_free_energy(r, v, t)[0] == doctest::Approx(quad - t * std::log(sum)).epsilon(1e-5));
}

TEST_CASE("free-energy derivatives match central finite differences") {
    Rng rng(5);
    Rbm r = rbm_create(4, 3, 0.3f, rng);
    const Mat v = random_mat(4, 6, 1.0, rng);
    const Real t = 0.9f;
    const RbmGradient g = rbm_free_energy_grad(r, v, t);
    const Real h = 1e-2f;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) {
            Rbm a = r, b = r;
            a.W(i, j) += h;
            b.W(i, j) -= h;
            const double fd = (mean_free_energy(a, v, t) - mean_free_energy(b, v, t)) / (2 * h);
            CHECK(g.dW(i, j) == doctest::Approx(fd).epsilon(2e-3).scale(1.0));
        }
    for (int i = 0; i < 4; ++i) {
        Rbm a = r, b = r;
        a.b[i] += h;
        b.b[i] -= h;
        CHECK(g.db[i] ==
              doctest::Approx((mean_free_energy(a, v, t) - mean_free_energy(b, v, t)) / (2 * h))
                  .epsilon(2e-3)
                  .scale(1.0));
    }
    for (int j = 0; j < 3; ++j) {
        Rbm a = r, b = r;
        a.c[j] += h;
        b.c[j] -= h;
        CHECK(g.dc[j] ==
              doctest::Approx((mean_free_energy(a, v, t) - mean_free_energy(b, v, t)) / (2 * h))
                  .epsilon(2e-3)
                  .scale(1.0));
    }
}

TEST_CASE("SESM sparsity derivative matches finite differences") {
    Rng rng(9);
    const Mat z = random_mat(5, 4, 2.0, rng);
    const Mat g = sesm_sparsity_grad(z, 1.5f);
    const Real h = 1e-2f;
    for (Eigen::Index i = 0; i < z.size(); ++i) {
        Mat a = z, b = z;
        a.data()[i] += h;
        b.data()[i] -= h;
        const double fd = (sesm_sparsity(a, 1.5f) - sesm_sparsity(b, 1.5f)) / (2 * h);
        CHECK(g.data()[i] == doctest::Approx(fd).epsilon(5e-3).scale(1.0));
    }
}

TEST_CASE("the SESM terms enter the CD direction as -2 alpha_r W and -alpha_s dh/dtheta") {
    Rng rng(11);
    Rbm r = rbm_create(3, 5, 0.4f, rng);
    const Mat v = random_mat(3, 8, 1.0, rng);
    Rng r1(42), r2(42);
    const RbmGradient plain = rbm_cd_direction(r, v, 1.0f, SesmTerms{}, r1);
    const SesmTerms terms{0.01f, 0.05f, 1.0f};
    const RbmGradient with = rbm_cd_direction(r, v, 1.0f, terms, r2);
    Mat z = r.W.transpose() * v;
    z.colwise() += r.c;
    const Mat dh = sesm_sparsity_grad(z, 1.0f);
    const Mat expect_dW =
        plain.dW - 2 * terms.alpha_r * r.W - terms.alpha_s * (v * dh.transpose()) / 8.0f;
    const Vec expect_dc = plain.dc - terms.alpha_s * dh.rowwise().mean();
    CHECK((with.dW - expect_dW).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((with.dc - expect_dc).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((with.db - plain.db).cwiseAbs().maxCoeff() < 1e-7);  // biases carry no regulariser
}

TEST_CASE("exact log-likelihood of a toy distribution rises under CD training") {
    // Binary-looking data in 2-D (two clusters) modelled by a 2-visible, 3-hidden GB-RBM. With
    // unit-variance Gaussian visibles, log p(v) = -F(v) - log Z, log Z by enumerating h and
    // integrating v analytically: Z = sum_h (2 pi)^{d/2} exp(|b + W h|^2/2 - |b|^2/2 + c'h).
    Rng rng(17);
    Mat data(2, 400);
    for (int k = 0; k < 400; ++k) {
        const bool second = k % 2;
        data(0, k) = static_cast<Real>((second ? 2.0 : -2.0) + 0.3 * rng.normal());
        data(1, k) = static_cast<Real>((second ? -1.0 : 1.5) + 0.3 * rng.normal());
    }
    auto log_likelihood = [&](const Rbm& r) {
        double z = 0.0;
        for (int h = 0; h < 8; ++h) {
            Eigen::VectorXd hv(3);
            for (int j = 0; j < 3; ++j) hv[j] = (h >> j) & 1;
            const Eigen::VectorXd mean = r.b.cast<double>() + r.W.cast<double>() * hv;
            z += 2 * M_PI *
                 std::exp(0.5 * mean.squaredNorm() - 0.5 * r.b.cast<double>().squaredNorm() +
                          r.c.cast<double>().dot(hv));
        }
        return -rbm_free_energy(r, data, 1.0f).mean() - std::log(z);
    };
    Rbm r = rbm_create(2, 3, 0.01f, rng);
    const double before = log_likelihood(r);
    TrainingSchedule s;
    s.epochs = 60;
    s.learning_rate = 0.01f;
    s.temperature_factor = 1.0f;
    SegmentSampler sampler{{0}, {400}};
    REQUIRE(rbm_train(r, data, sampler, s, SesmTerms{}, SesmTerms{}, rng, nullptr));
    const double after = log_likelihood(r);
    MESSAGE("toy log-likelihood per sample: " << before << " -> " << after);
    CHECK(after > before + 0.5);
}

TEST_CASE("clamped top-layer update equals the logistic-regression gradient") {
    Rng rng(23);
    TopLayer l = top_layer_create(TopLayerMode::kClamped, 4, 2, 1, 3, 1, 0, 0.3f, rng);
    WindowBatch b;
    b.x = random_mat(8, 5, 1.0, rng).array().abs().min(1.0f);
    b.v = random_mat(4, 5, 1.0, rng).array().abs().min(1.0f);
    b.controls = Vec::LinSpaced(5, 0.0f, 1.0f);
    const Real t = 0.9f;
    const ClampedDirection d = clamped_direction(l, b, t, SesmTerms{});
    // Logistic log-likelihood L = sum v log p + (1-v) log(1-p), p = sigmoid(z / T); the update
    // direction is T dL/dtheta / n = (v - p) [x; y; 1] / n.
    auto loglik = [&](const TopLayer& m) {
        Mat z = m.A * b.x;
        z.colwise() += m.b;
        z += m.W.rowwise().sum() * b.controls.col(0).transpose();
        double s = 0;
        for (Eigen::Index i = 0; i < z.size(); ++i) {
            const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(z.data()[i]) / t));
            const double v = b.v.data()[i];
            s += v * std::log(p) + (1 - v) * std::log(1 - p);
        }
        return s * t / 5.0;
    };
    const Real h = 1e-2f;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 8; ++j) {
            TopLayer a = l, c = l;
            a.A(i, j) += h;
            c.A(i, j) -= h;
            CHECK(d.dA(i, j) ==
                  doctest::Approx((loglik(a) - loglik(c)) / (2 * h)).epsilon(3e-3).scale(1.0));
        }
    for (int i = 0; i < 4; ++i) {
        TopLayer a = l, c = l;
        a.b[i] += h;
        c.b[i] -= h;
        CHECK(d.db[i] ==
              doctest::Approx((loglik(a) - loglik(c)) / (2 * h)).epsilon(3e-3).scale(1.0));
        TopLayer wa = l, wc = l;
        wa.W(i, 1) += h;
        wc.W(i, 1) -= h;
        CHECK(d.dW(i, 1) ==
              doctest::Approx((loglik(wa) - loglik(wc)) / (2 * h)).epsilon(3e-3).scale(1.0));
    }
}

TEST_CASE("two control channels: each group of label units learns its own channel's gradient") {
    Rng rng(29);
    TopLayer l = top_layer_create(TopLayerMode::kClamped, 4, 2, 1, 3, 2, 0, 0.3f, rng);
    REQUIRE(l.W.cols() == 6);
    WindowBatch b;
    b.x = random_mat(8, 5, 1.0, rng).array().abs().min(1.0f);
    b.v = random_mat(4, 5, 1.0, rng).array().abs().min(1.0f);
    b.controls = random_mat(5, 2, 1.0, rng).array().abs().min(1.0f);
    const Real t = 0.8f;
    const ClampedDirection d = clamped_direction(l, b, t, SesmTerms{});
    // Unit j of group g carries u_g: y = [u_1 u_1 u_1 u_2 u_2 u_2] per sample.
    auto loglik = [&](const TopLayer& m) {
        Mat y(6, 5);
        for (int k = 0; k < 5; ++k)
            for (int j = 0; j < 6; ++j) y(j, k) = b.controls(k, j / 3);
        Mat z = m.A * b.x + m.W * y;
        z.colwise() += m.b;
        double s = 0;
        for (Eigen::Index i = 0; i < z.size(); ++i) {
            const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(z.data()[i]) / t));
            const double v = b.v.data()[i];
            s += v * std::log(p) + (1 - v) * std::log(1 - p);
        }
        return s * t / 5.0;
    };
    const Real h = 1e-2f;
    for (int i = 0; i < 4; ++i)
        for (int j : {0, 2, 3, 5}) {
            TopLayer a = l, c = l;
            a.W(i, j) += h;
            c.W(i, j) -= h;
            CHECK(d.dW(i, j) ==
                  doctest::Approx((loglik(a) - loglik(c)) / (2 * h)).epsilon(3e-3).scale(1.0));
        }
    // The groups differ (the channels' values differ), and a prediction agrees with the batch form.
    CHECK((d.dW.col(0) - d.dW.col(3)).cwiseAbs().maxCoeff() > 1e-4);
    TopLayerScratch scratch = top_layer_scratch(l);
    Vec one(4), u(2);
    u << b.controls(2, 0), b.controls(2, 1);
    top_layer_predict_into(l, b.x.col(2), u, t, scratch, one);
    const Mat batch = top_layer_predict(l, b.x, b.controls, t, b.v);
    CHECK((one - batch.col(2)).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("one-sample predictions equal the batch form in the free mode too") {
    Rng rng(41);
    for (const int channels : {1, 3}) {
        TopLayer l = top_layer_create(TopLayerMode::kFree, 5, 2, 1, 2, channels, 4, 0.4f, rng);
        l.gibbs_steps = 4;
        const Mat x = random_mat(10, 3, 1.0, rng).array().abs().min(1.0f);
        const Mat u = random_mat(3, channels, 1.0, rng).array().abs().min(1.0f);
        const Mat batch = top_layer_predict(l, x, u, 0.7f, x.bottomRows(5));
        TopLayerScratch scratch = top_layer_scratch(l);
        Vec out(5);
        for (int k = 0; k < 3; ++k) {
            top_layer_predict_into(l, x.col(k), u.row(k).transpose(), 0.7f, scratch, out);
            CHECK((out - batch.col(k)).cwiseAbs().maxCoeff() < 1e-6);
        }
    }
}

TEST_CASE("temperature and momentum schedules follow the reference scheme") {
    TrainingSchedule s;
    CHECK(s.temperature(0) == doctest::Approx(0.99));
    CHECK(s.temperature(9) == doctest::Approx(0.99));
    CHECK(s.temperature(10) == doctest::Approx(0.99 * 0.99));
    CHECK(s.temperature(199) == doctest::Approx(std::pow(0.99, 20)));
    CHECK(s.momentum(5) == 0.0f);
    CHECK(s.momentum(6) == doctest::Approx(0.9));
}

TEST_CASE(
    "SESM regulariser derivative: d(alpha_r sum W^2)/dW = 2 alpha_r W, by finite differences") {
    Rng rng(31);
    Rbm r = rbm_create(3, 4, 0.5f, rng);
    const Real alpha = 0.01f;
    const SesmTerms constants{alpha, 0.0f, 1.0f};
    const Mat v = random_mat(3, 5, 1.0, rng);
    const Real h = 1e-2f;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            Rbm a = r, b = r;
            a.W(i, j) += h;
            b.W(i, j) -= h;
            const double fd = (rbm_evaluate(a, v, 1.0f, constants).regulariser -
                               rbm_evaluate(b, v, 1.0f, constants).regulariser) /
                              (2 * h);
            CHECK(2 * alpha * r.W(i, j) == doctest::Approx(fd).epsilon(1e-3).scale(1.0));
        }
    // And the CD direction subtracts exactly that gradient.
    Rng r1(8), r2(8);
    const RbmGradient plain = rbm_cd_direction(r, v, 1.0f, SesmTerms{}, r1);
    const RbmGradient reg = rbm_cd_direction(r, v, 1.0f, constants, r2);
    CHECK(((plain.dW - reg.dW) - 2 * alpha * r.W).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("the monitoring figures equal their definitions evaluated in double precision") {
    // 70 hidden units (more than one block of the log-of-products sum), 600 columns (two full
    // chunks and a shorter one), large pre-activations in both tails.
    Rng rng(41);
    Rbm r = rbm_create(9, 70, 0.8f, rng);
    const Mat v = random_mat(9, 600, 2.0, rng);
    const Real t = 0.7f;
    const SesmTerms constants{1e-3f, 0.02f, 1.5f};
    const EpochStats s = rbm_evaluate(r, v, t, constants);
    const Eigen::MatrixXd vd = v.cast<double>(), W = r.W.cast<double>();
    Eigen::MatrixXd z = W.transpose() * vd;
    z.colwise() += r.c.cast<double>();
    const Eigen::ArrayXXd p = 1.0 / (1.0 + (-z.array() / t).exp());
    Eigen::MatrixXd recon = W * p.matrix();
    recon.colwise() += r.b.cast<double>();
    const Eigen::ArrayXXd l = 1.0 / (1.0 + (-1.5 * z.array()).exp());
    const double n = static_cast<double>(v.cols());
    CHECK(s.free_energy == doctest::Approx(mean_free_energy(r, v, t)).epsilon(1e-5));
    CHECK(
        s.recon_error ==
        doctest::Approx((recon - vd).squaredNorm() / static_cast<double>(v.size())).epsilon(1e-5));
    CHECK(s.sparsity == doctest::Approx(0.02 * (1.0 + l.square()).log().sum() / n).epsilon(1e-5));
    CHECK(s.regulariser == doctest::Approx(1e-3 * W.squaredNorm()).epsilon(1e-5));
}

TEST_CASE("Rng::normals gives the numbers of as many normal() calls, and the same state after") {
    for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{63}, std::size_t{64},
                          std::size_t{65}, std::size_t{301}}) {
        Rng one(77, 3), block(77, 3);
        if (n % 2 == 1) {  // start with a spare held
            one.normal();
            block.normal();
        }
        std::vector<double> out(n);
        block.normals(out.data(), n);
        for (std::size_t i = 0; i < n; ++i) CHECK(out[i] == one.normal());
        for (int i = 0; i < 5; ++i) CHECK(block.normal() == one.normal());
        CHECK(block.next_u64() == one.next_u64());
    }
}
