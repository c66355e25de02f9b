#pragma once
// The matrix products a reference training performs (models/rbm.cpp, models/top_layer.cpp), by
// shape and count, derived from the layer sizes, the batch size, the samples per epoch, the
// epochs and the monitoring chunks; and the machine's own rate at those shapes, measured with
// Eigen in the same forms (a transposed left or right operand as the code has it).

#include <time.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "models/sampling.h"
#include "models/tdbn.h"

namespace tdbn::bench {

// How the operands are stored: C (m x n) = A (m x k) B (k x n), A' B (A stored k x m), or A B'
// (B stored n x k).
enum class Form { kAB, kAtB, kABt };

// A product of an m x k by a k x n matrix, performed `count` times.
struct Product {
    Form form = Form::kAB;
    int m = 0, k = 0, n = 0;
    double count = 0;
    double multiply_adds() const { return static_cast<double>(m) * k * n * count; }
};

// Products grouped by form and shape.
class ProductMix {
  public:
    void add(Form f, int m, int k, int n, double count) {
        if (m > 0 && k > 0 && n > 0 && count > 0) mix_[{f, m, k, n}] += count;
    }
    std::vector<Product> products() const {
        std::vector<Product> out;
        for (const auto& [key, count] : mix_) {
            const auto& [f, m, k, n] = key;
            out.push_back({f, m, k, n, count});
        }
        return out;
    }
    double multiply_adds() const {
        double s = 0;
        for (const Product& p : products()) s += p.multiply_adds();
        return s;
    }

  private:
    std::map<std::tuple<Form, int, int, int>, double> mix_;
};

// Rows of one product of the temporal layer (models/top_layer.cpp, product_by_row_blocks): whole
// register panels, as many as Eigen packs on the stack for a left operand of `depth` columns.
inline int rows_per_product(int depth) {
    constexpr int panel = Eigen::internal::gebp_traits<Real, Real>::mr;
    const int rows = static_cast<int>(EIGEN_STACK_ALLOCATION_LIMIT / sizeof(Real)) / depth;
    return std::max(panel, rows / panel * panel);
}

// The temporal layer's visible rows split among `threads` (models/top_layer.cpp, row_ranges):
// the rows of each range.
inline std::vector<int> row_ranges(int rows, int threads) {
    constexpr int panel = Eigen::internal::gebp_traits<Real, Real>::mr;
    const int panels = (rows + panel - 1) / panel;
    const int parts = std::clamp(threads, 1, std::max(panels, 1));
    std::vector<int> out;
    for (int p = 0; p < parts; ++p)
        out.push_back(std::min(rows, panels * (p + 1) / parts * panel) -
                      panels * p / parts * panel);
    return out;
}

// Adds the products of an (rows x depth) by (depth x n) product done in row blocks.
inline void add_by_row_blocks(ProductMix& mix, int rows, int depth, int n, double count) {
    const int step = rows_per_product(depth);
    for (int r = 0; r < rows; r += step)
        mix.add(Form::kAB, std::min(step, rows - r), depth, n, count);
}

// Batches of an epoch of `per_epoch` samples in batches of `batch`: (size, count) pairs.
inline std::vector<std::pair<int, double>> batches(int per_epoch, int batch) {
    std::vector<std::pair<int, double>> out{{batch, per_epoch / batch}};
    if (per_epoch % batch) out.emplace_back(per_epoch % batch, 1);
    return out;
}

// The products of a clamped-mode training of `model` (its shapes) under `cfg`'s schedules on
// sequences of `frames` columns each, with the temporal layer's rows split into `row_ranges`
// (rows each; see row_ranges). Layer 1 per batch of n: W'v0, W h0, W'v1, W h1, W'v2 and the two
// statistics v h' (method.md section 3); monitoring per chunk of 256 columns: W'v and W p. Layer 2
// per batch: A x and (v - p) x', and per control channel the rank-1 terms; monitoring per chunk of
// 64 windows: A x, at the epochs `monitor` names. Layer 2's input is encoded once (W'v per part).
struct TrainingProducts {
    ProductMix layer1, layer2;  // layer 1 with the encoding of layer 2's input
};
inline TrainingProducts training_products(const Tdbn& model, const TdbnConfig& cfg,
                                          const std::vector<int>& frames,
                                          const std::vector<int>& row_ranges,
                                          MonitorEpochs monitor = {}) {
    TrainingProducts out;
    ProductMix& mix = out.layer1;
    int total = 0, windows = 0;
    const int span = cfg.history * cfg.frame_step;
    for (int f : frames) {
        total += f;
        windows += std::max(0, f - span - 1);
    }
    const int p1 = cfg.layer1.samples_per_epoch > 0 ? cfg.layer1.samples_per_epoch : total;
    const int p2 = cfg.layer2.samples_per_epoch > 0 ? cfg.layer2.samples_per_epoch : total;
    const double e1 = cfg.layer1.epochs, e2 = cfg.layer2.epochs;
    auto monitored = [&](int epochs) {
        double n = 0;
        for (int e = 0; e < epochs; ++e) n += monitor.at(e, epochs) ? 1 : 0;
        return n;
    };
    const double m1 = monitored(cfg.layer1.epochs), m2 = monitored(cfg.layer2.epochs);
    for (const Rbm& r : model.rbms) {
        const int nv = r.visible_count(), nh = r.hidden_count();
        for (const auto& [n, count] : batches(p1, cfg.layer1.batch_size)) {
            mix.add(Form::kAtB, nh, nv, n, 3 * count * e1);
            mix.add(Form::kAB, nv, nh, n, 2 * count * e1);
            mix.add(Form::kABt, nv, n, nh, 2 * count * e1);
        }
        for (const auto& [n, count] : batches(total, static_cast<int>(kRbmEvalChunk))) {
            mix.add(Form::kAtB, nh, nv, n, count * m1);
            mix.add(Form::kAB, nv, nh, n, count * m1);
        }
        for (int f : frames) mix.add(Form::kAtB, nh, nv, f, 1);
    }
    ProductMix& top = out.layer2;
    const TopLayer& t = model.top;
    const int hx = t.conditioning_count(), channels = t.control_channels;
    for (int rows : row_ranges)
        for (const auto& [n, count] : batches(p2, cfg.layer2.batch_size)) {
            add_by_row_blocks(top, rows, hx, n, count * e2);
            top.add(Form::kABt, rows, n, hx, count * e2);
            top.add(Form::kABt, rows, 1, n, channels * count * e2);  // channel weights u'
            top.add(Form::kAB, rows, n, 1, channels * count * e2);   // e u_g
        }
    for (const auto& [n, count] : batches(windows, 64)) {
        add_by_row_blocks(top, t.visible_count(), hx, n, count * m2);
        top.add(Form::kABt, t.visible_count(), 1, n, channels * count * m2);
    }
    return out;
}

// CPU seconds of the calling thread.
inline double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds of one product of `p`'s form and shape on this thread, by repeating it for at
// least `min_seconds` (operands drawn once, so they stay in cache as the training's do).
inline double product_seconds(const Product& p, double min_seconds) {
    Rng rng(7, 0);
    const int ar = p.form == Form::kAtB ? p.k : p.m, ac = p.form == Form::kAtB ? p.m : p.k;
    const int br = p.form == Form::kABt ? p.n : p.k, bc = p.form == Form::kABt ? p.k : p.n;
    Mat a(ar, ac), b(br, bc), c(p.m, p.n);
    fill_normal(a, 1.0f, rng);
    fill_normal(b, 1.0f, rng);
    long reps = 0;
    const double start = thread_cpu_seconds();
    double elapsed = 0;
    for (long batch = 1; elapsed < min_seconds; batch *= 2) {
        for (long i = 0; i < batch; ++i) {
            switch (p.form) {
                case Form::kAB:
                    c.noalias() = a * b;
                    break;
                case Form::kAtB:
                    c.noalias() = a.transpose() * b;
                    break;
                case Form::kABt:
                    c.noalias() = a * b.transpose();
                    break;
            }
            a(0, 0) += c(0, 0) * 1e-30f;  // keep every product live
        }
        reps += batch;
        elapsed = thread_cpu_seconds() - start;
    }
    return elapsed / static_cast<double>(reps);
}

}  // namespace tdbn::bench
