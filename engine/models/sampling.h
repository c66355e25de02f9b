#pragma once
// Random fills shared by the layers. Draw order is row-major over the storage (column-major
// data order), so a model's bytes depend only on the seed.

#include <algorithm>

#include "core/random.h"
#include "models/linear_algebra.h"

namespace tdbn {

// Every entry drawn from N(0, sd^2).
template <class Derived>
void fill_normal(Eigen::DenseBase<Derived>& m, Real sd, Rng& rng) {
    for (Eigen::Index i = 0; i < m.size(); ++i)
        m.derived().data()[i] = sd * static_cast<Real>(rng.normal());
}

// out_ij = 1 with probability p_ij, else 0. The uniforms are drawn first, into `out`, then
// compared in a separate loop the compiler vectorises: no branch per draw (it would mispredict
// half the time near p = 1/2).
inline void sample_bernoulli(const Mat& p, Mat& out, Rng& rng) {
    out.resize(p.rows(), p.cols());
    const Real* src = p.data();
    Real* dst = out.data();
    const Eigen::Index n = p.size();
    Eigen::Index i = 0;
    for (; i + 1 < n; i += 2)
        rng.uniform_float_pair(dst[i], dst[i + 1]);  // two draws per 64 random bits
    if (i < n) dst[i] = rng.uniform_float();
    for (i = 0; i < n; ++i) dst[i] = dst[i] < src[i] ? Real(1) : Real(0);
}

// Adds a draw of N(0, 1) to every entry of `m`, in storage order: the numbers of one rng.normal()
// call per entry, drawn a block at a time. Allocates nothing.
inline void add_standard_normal(Mat& m, Rng& rng) {
    constexpr Eigen::Index kBlock = 64;
    double normals[kBlock];
    Real* dst = m.data();
    for (Eigen::Index i = 0; i < m.size(); i += kBlock) {
        const Eigen::Index count = std::min(kBlock, m.size() - i);
        rng.normals(normals, static_cast<std::size_t>(count));
        for (Eigen::Index k = 0; k < count; ++k) dst[i + k] += static_cast<Real>(normals[k]);
    }
}

}  // namespace tdbn
