#pragma once
// Random fills shared by the layers. Draw order is row-major over the storage (column-major
// data order), so a model's bytes depend only on the seed.

#include "core/random.h"
#include "models/linear_algebra.h"

namespace tdbn {

// Every entry drawn from N(0, sd^2).
template <class Derived>
void fill_normal(Eigen::DenseBase<Derived>& m, Real sd, Rng& rng) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m.derived().data()[i] = sd * static_cast<Real>(rng.normal());
}

// out_ij = 1 with probability p_ij, else 0.
inline void sample_bernoulli(const Mat& p, Mat& out, Rng& rng) {
    out.resize(p.rows(), p.cols());
    const Real* src = p.data();
    Real* dst = out.data();
    const Eigen::Index n = p.size();
    Eigen::Index i = 0;
    for (; i + 1 < n; i += 2) {  // two draws per 64 random bits
        float u0, u1;
        rng.uniform_float_pair(u0, u1);
        dst[i] = u0 < src[i] ? Real(1) : Real(0);
        dst[i + 1] = u1 < src[i + 1] ? Real(1) : Real(0);
    }
    if (i < n) dst[i] = rng.uniform_float() < src[i] ? Real(1) : Real(0);
}

}  // namespace tdbn
