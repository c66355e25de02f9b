// The temporal layer (models/top_layer.h): the clamped update against the logistic-regression
// gradient, two control channels, and one-sample predictions against the batch form.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "models/top_layer.h"
#include "support/random_matrix.h"

using namespace tdbn;
using tdbn::test::random_mat;

namespace {

// T/5 times the logistic log-likelihood sum v log p + (1-v) log(1-p), p = sigmoid(z / T), of the
// five-sample batches below: the quantity whose gradient the clamped update direction is.
double clamped_loglik(const Mat& z, const Mat& v, Real t) {
    double s = 0;
    for (Eigen::Index i = 0; i < z.size(); ++i) {
        const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(z.data()[i]) / t));
        const double target = v.data()[i];
        s += target * std::log(p) + (1 - target) * std::log(1 - p);
    }
    return s * t / 5.0;
}

}  // namespace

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
        return clamped_loglik(z, b.v, t);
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
        return clamped_loglik(z, b.v, t);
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
