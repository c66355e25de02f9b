#include "core/progress_line.h"

#include <cmath>
#include <cstdio>

namespace tdbn {

double eta_seconds(double elapsed, int done, int total) {
    if (done <= 0 || total < done || !std::isfinite(elapsed) || elapsed < 0) return -1;
    return elapsed / done * (total - done);
}

std::string duration_text(double seconds) {
    if (!(seconds >= 0)) return "?";
    char text[32];
    if (seconds < 10) {
        std::snprintf(text, sizeof text, "%.1f s", seconds);
        return text;
    }
    const long whole = std::lround(seconds);
    if (whole < 60)
        std::snprintf(text, sizeof text, "%ld s", whole);
    else if (whole < 3600)
        std::snprintf(text, sizeof text, "%ld min %02ld s", whole / 60, whole % 60);
    else
        std::snprintf(text, sizeof text, "%ld h %02ld min", whole / 3600, whole % 3600 / 60);
    return text;
}

std::string progress_text(const ProgressReport& r) {
    const int digits = static_cast<int>(std::to_string(r.total).size());
    char steps[64];
    std::snprintf(steps, sizeof steps, "%*d/%d", digits, r.step, r.total);
    std::string line = r.stage + "  " + r.unit + " " + steps;
    if (!r.figures.empty()) line += "  " + r.figures;
    if (r.seconds_left >= 0 && r.step < r.total)
        line += "  ~" + duration_text(r.seconds_left) + " left" +
                (r.left_of.empty() ? "" : " " + r.left_of);
    return line;
}

ProgressLine::ProgressLine(bool terminal, double terminal_interval, double plain_interval)
    : terminal_(terminal), terminal_interval_(terminal_interval), plain_interval_(plain_interval) {}

std::string ProgressLine::update(const ProgressReport& r, double now) {
    const bool last = r.step >= r.total;
    const bool new_stage = r.stage != stage_;
    const double interval = terminal_ ? terminal_interval_ : plain_interval_;
    if (!last && !new_stage && last_time_ >= 0 && now - last_time_ < interval) return "";
    last_time_ = now;
    stage_ = r.stage;
    const std::string text = progress_text(r);
    if (!terminal_) return text + "\n";
    std::string out = "\r" + text;
    if (text.size() < width_) out.append(width_ - text.size(), ' ');
    width_ = text.size();
    if (last) {
        out += "\n";
        width_ = 0;
    }
    return out;
}

std::string ProgressLine::finish() {
    if (width_ == 0) return "";
    width_ = 0;
    return "\n";
}

}  // namespace tdbn
