#include "models/sesm.h"

namespace tdbn {

const char* variant_name(Variant v) {
    switch (v) {
        case Variant::kOriginal: return "original";
        case Variant::kR: return "r";
        case Variant::kS: return "s";
        case Variant::kRS: return "rs";
    }
    return "?";
}

bool variant_parse(const std::string& t, Variant& out) {
    if (t == "original" || t == "orig") out = Variant::kOriginal;
    else if (t == "r" || t == "R") out = Variant::kR;
    else if (t == "s" || t == "S") out = Variant::kS;
    else if (t == "rs" || t == "RS" || t == "R+S" || t == "r+s") out = Variant::kRS;
    else return false;
    return true;
}

SesmTerms SesmTerms::for_variant(Variant v, Real alpha_r, Real alpha_s, Real gain) {
    SesmTerms t;
    t.gain = gain;
    if (v == Variant::kR || v == Variant::kRS) t.alpha_r = alpha_r;
    if (v == Variant::kS || v == Variant::kRS) t.alpha_s = alpha_s;
    return t;
}

double sesm_sparsity(const Mat& z, Real gain) {
    const auto l = sigmoid((z.array() * gain).eval()).eval();
    const Eigen::ArrayXXf h = (Real(1) + l.square()).log();  // float first: vectorised log
    return h.template cast<double>().sum();
}

Mat sesm_sparsity_grad(const Mat& z, Real gain) {
    const auto l = sigmoid((z.array() * gain).eval()).eval();
    const auto dl = (gain * l * (Real(1) - l)).eval();
    return (Real(2) * l * dl / (Real(1) + l.square())).matrix();
}

}  // namespace tdbn
