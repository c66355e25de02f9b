#pragma once
// Scalar and matrix types of the models. Training runs in single precision (twice the GEMM
// throughput of double; the updates, ~1e-3 relative, are far above float rounding).
// Layout convention: one column per sample or frame.

#include <Eigen/Core>

namespace tdbn {

using Real = float;
using Mat = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
using Vec = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

// Elementwise logistic function 1 / (1 + exp(-x)).
template <class Derived>
auto sigmoid(const Eigen::ArrayBase<Derived>& x) {
    return (Real(1) + (-x).exp()).inverse();
}

// Elementwise log(1 + exp(x)), stable for large |x|.
template <class Derived>
auto softplus(const Eigen::ArrayBase<Derived>& x) {
    // log(1 + e) rather than log1p(e): Eigen vectorises log, and e in (0, 1] loses nothing here.
    return x.max(Real(0)) + (Real(1) + (-(x.abs())).exp()).log();
}

}  // namespace tdbn
