#pragma once
// The reference training scheme shared by both layers (method.md sections 3 and 4):
// mini-batches, learning rate on the batch-mean gradient, a momentum switch, multiplicative
// weight decay after every update, and a temperature lowered every few epochs.

#include <algorithm>
#include <cmath>

#include "models/linear_algebra.h"

namespace tdbn {

struct TrainingSchedule {
    int epochs = 200;
    int batch_size = 20;
    int samples_per_epoch = 0;  // 0: as many as there are training frames
    Real learning_rate = 1e-3f;
    Real momentum_initial = 0.0f;
    Real momentum_final = 0.9f;
    int momentum_switch_epoch = 6;  // epochs before this use momentum_initial
    Real decay = 2e-6f;             // every parameter *= (1 - decay) after every update
    Real init_sd = 0.01f;           // parameters start as N(0, init_sd^2)
    Real temperature_initial = 1.0f;
    Real temperature_factor = 0.99f;  // T *= factor at the start of every `every`-th epoch
    int temperature_every = 10;       // (epoch 0 included)

    Real momentum(int epoch) const {
        return epoch < momentum_switch_epoch ? momentum_initial : momentum_final;
    }
    // Temperature used during `epoch`.
    Real temperature(int epoch) const {
        return temperature_initial *
               static_cast<Real>(std::pow(static_cast<double>(temperature_factor),
                                          epoch / temperature_every + 1));
    }
};

// One parameter with its velocity: v = m v + lr * direction; p = (p + v) (1 - decay). Both
// passes run chunk by chunk, so each chunk is still in L1 cache for the second; no temporaries.
template <class P, class D>
void sgd_apply(P& param, P& velocity, const D& direction, const TrainingSchedule& s,
               Real momentum) {
    constexpr Eigen::Index kChunk = 1024;
    const Real keep = Real(1) - s.decay;
    for (Eigen::Index i = 0; i < param.size(); i += kChunk) {
        const Eigen::Index n = std::min(kChunk, param.size() - i);
        Eigen::Map<Vec> p(param.data() + i, n), v(velocity.data() + i, n);
        const Eigen::Map<const Vec> d(direction.data() + i, n);
        v = momentum * v + s.learning_rate * d;
        p = (p + v) * keep;
    }
}

}  // namespace tdbn
