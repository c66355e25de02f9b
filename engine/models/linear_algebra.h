#pragma once
// Scalar and matrix types of the models. Training runs in single precision (twice the GEMM
// throughput of double; the updates, ~1e-3 relative, are far above float rounding).
// Layout convention: one column per sample or frame.

#include <Eigen/Core>
#include <algorithm>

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

// Sum of all entries: in single precision down each column (vectorised), in double across columns.
template <class Derived>
double sum_by_columns(const Eigen::DenseBase<Derived>& a) {
    return a.colwise().sum().template cast<double>().sum();
}

// Sum over all entries of log(1 + a), each entry in [0, 1]: per column the log of the product of
// (1 + a) over blocks of at most 64 rows (a product below 2^64 whose logarithm is within about
// 4e-6 of the sum of the terms'), so one logarithm per block and column instead of one per entry;
// added in double.
template <class Derived>
double sum_log1p_unit(const Eigen::ArrayBase<Derived>& a) {
    constexpr Eigen::Index kBlock = 64;
    double sum = 0;
    for (Eigen::Index r = 0; r < a.rows(); r += kBlock) {
        const Eigen::Index n = std::min(kBlock, a.rows() - r);
        sum += (Real(1) + a.middleRows(r, n)).colwise().prod().log().template cast<double>().sum();
    }
    return sum;
}

}  // namespace tdbn
