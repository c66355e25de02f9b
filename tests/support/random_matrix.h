// A matrix of normal random numbers (the models' formula tests).
#pragma once

#include "core/random.h"
#include "models/linear_algebra.h"

namespace tdbn::test {

inline Mat random_mat(int r, int c, double sd, Rng& rng) {
    Mat m(r, c);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<Real>(sd * rng.normal());
    return m;
}

}  // namespace tdbn::test
