#include "models/sesm.h"

namespace tdbn {

namespace {

// Each variant's option name and table label, indexed by the enum.
struct VariantNames {
    const char* name;
    const char* label;
};
constexpr VariantNames kVariantNames[] = {
    {"original", "original"}, {"r", "R"}, {"s", "S"}, {"rs", "R+S"}};

}  // namespace

const char* variant_name(Variant v) { return kVariantNames[static_cast<int>(v)].name; }

const char* variant_label(Variant v) { return kVariantNames[static_cast<int>(v)].label; }

bool variant_parse(const std::string& t, Variant& out) {
    if (t == "original" || t == "orig")
        out = Variant::kOriginal;
    else if (t == "r" || t == "R")
        out = Variant::kR;
    else if (t == "s" || t == "S")
        out = Variant::kS;
    else if (t == "rs" || t == "RS" || t == "R+S" || t == "r+s")
        out = Variant::kRS;
    else
        return false;
    return true;
}

SesmTerms SesmTerms::for_variant(Variant v, Real alpha_r, Real alpha_s, Real gain) {
    SesmTerms t;
    t.gain = gain;
    if (v == Variant::kR || v == Variant::kRS) t.alpha_r = alpha_r;
    if (v == Variant::kS || v == Variant::kRS) t.alpha_s = alpha_s;
    return t;
}

double sesm_sparsity(const Mat& z, Real gain, SesmScratch& s) {
    s.l = z.array() * gain;
    s.l = sigmoid(s.l);
    s.h = s.l.square();
    return sum_log1p_unit(s.h);
}

void sesm_sparsity_grad(const Mat& z, Real gain, SesmScratch& s, Mat& out) {
    s.l = z.array() * gain;
    s.l = sigmoid(s.l);
    s.h = gain * s.l * (Real(1) - s.l);  // l'(z)
    out = (Real(2) * s.l * s.h / (Real(1) + s.l.square())).matrix();
}

double sesm_sparsity(const Mat& z, Real gain) {
    SesmScratch s;
    return sesm_sparsity(z, gain, s);
}

Mat sesm_sparsity_grad(const Mat& z, Real gain) {
    SesmScratch s;
    Mat out;
    sesm_sparsity_grad(z, gain, s, out);
    return out;
}

}  // namespace tdbn
