#pragma once
// The two SESM terms added to contrastive-divergence training (method.md section 5).
//   regulariser  alpha_r * sum W^2 over weights (not biases): update direction -2 alpha_r W
//   sparsity     alpha_s * sum_j log(1 + l(z_j)^2), l(z) = sigmoid(g z), z a unit's pre-activation:
//                update direction -alpha_s * dh/dz * dz/dtheta,
//                dh/dz = 2 l(z) l'(z) / (1 + l(z)^2), l'(z) = g l(z) (1 - l(z)).

#include <array>
#include <string>

#include "models/linear_algebra.h"

namespace tdbn {

// The four variants of the paper.
enum class Variant { kOriginal, kR, kS, kRS };

// Every variant, in the paper's order (the columns of its tables).
inline constexpr std::array<Variant, 4> kAllVariants = {Variant::kOriginal, Variant::kR,
                                                        Variant::kS, Variant::kRS};

// "original", "r", "s", "rs": the name in options and file names.
const char* variant_name(Variant v);
// "original", "R", "S", "R+S": the label in tables, figures and panels.
const char* variant_label(Variant v);
// Parses "original" | "r" | "s" | "rs" (also "R", "S", "R+S"); false if unknown.
bool variant_parse(const std::string& text, Variant& out);

// Constants of the SESM terms; a term is active when its alpha is non-zero.
struct SesmTerms {
    Real alpha_r = 0;  // weight regulariser
    Real alpha_s = 0;  // sparsity
    Real gain = 1;     // g of l(z)

    // The terms a variant uses, from the configured constants.
    static SesmTerms for_variant(Variant v, Real alpha_r, Real alpha_s, Real gain);
};

// h(z) = sum log(1 + l(z)^2) over all entries of `z`.
double sesm_sparsity(const Mat& z, Real gain);

// dh/dz elementwise.
Mat sesm_sparsity_grad(const Mat& z, Real gain);

// Buffers of the two functions above, reused from call to call (no allocation once sized).
struct SesmScratch {
    Eigen::ArrayXXf l, h;
};
// The same figures with caller-owned buffers; the same arithmetic, bit for bit.
double sesm_sparsity(const Mat& z, Real gain, SesmScratch& scratch);
void sesm_sparsity_grad(const Mat& z, Real gain, SesmScratch& scratch, Mat& out);

}  // namespace tdbn
