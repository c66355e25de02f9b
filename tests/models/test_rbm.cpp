// The RBM (models/rbm.h): free energy and its derivatives against exact enumeration and finite
// differences, CD training on a toy distribution, and the monitoring figures.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "models/rbm.h"
#include "support/random_matrix.h"

using namespace tdbn;

using tdbn::test::random_mat;

namespace {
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
