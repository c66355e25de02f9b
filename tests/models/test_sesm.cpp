// The SESM terms (models/sesm.h) against finite differences, and how they enter the CD direction.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "models/rbm.h"
#include "models/sesm.h"
#include "support/random_matrix.h"

using namespace tdbn;
using tdbn::test::random_mat;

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
