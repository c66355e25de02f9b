#include "report/line_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tdbn::report {
namespace {

// About `count` round tick values covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int count) {
    const double span = hi - lo;
    if (!(span > 0)) return {lo};
    const double raw = span / count;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double norm = raw / mag;
    const double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
    std::vector<double> ticks;
    for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

std::string format_tick(double v) {
    char buf[32];
    if (v != 0 && (std::abs(v) < 1e-3 || std::abs(v) >= 1e5))
        std::snprintf(buf, sizeof buf, "%.1e", v);
    else
        std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

Rgb variant_colour(int i) {
    static const Rgb kColours[] = {{31, 119, 180},  {214, 39, 40},  {44, 160, 44},
                                   {148, 103, 189}, {255, 127, 14}, {23, 190, 207}};
    return kColours[i % 6];
}

void chart_draw(Canvas& cv, const LineChart& c, int x, int y, int w, int h) {
    const Rgb axis{60, 60, 60}, grid{225, 225, 225}, text{20, 20, 20};
    const int left = x + 78, right = x + w - 12, top = y + 30, bottom = y + h - 46;
    auto ty = [&](double v) { return c.log_y ? std::log10(std::max(v, 1e-300)) : v; };
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Series& s : c.series)
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (!std::isfinite(s.y[i])) continue;
            x0 = std::min(x0, s.x[i]);
            x1 = std::max(x1, s.x[i]);
            y0 = std::min(y0, ty(s.y[i]));
            y1 = std::max(y1, ty(s.y[i]));
        }
    if (!(x1 > x0)) x1 = x0 + 1;
    if (!(y1 > y0)) {
        y0 -= 0.5;
        y1 += 0.5;
    }
    const double pad = (y1 - y0) * 0.05;
    y0 -= pad;
    y1 += pad;
    auto px = [&](double v) { return left + (v - x0) / (x1 - x0) * (right - left); };
    auto py = [&](double v) { return bottom - (ty(v) - y0) / (y1 - y0) * (bottom - top); };
    const int title_scale =
        Canvas::text_width(c.title, 2) <= w - 12 ? 2 : 1;  // shrink titles that do not fit
    cv.text(x + (w - Canvas::text_width(c.title, title_scale)) / 2, y + 6, c.title, text,
            title_scale);
    for (double t : nice_ticks(x0, x1, 6)) {
        const double X = px(t);
        cv.line(X, top, X, bottom, grid);
        const std::string s = format_tick(t);
        cv.text(static_cast<int>(X) - Canvas::text_width(s, 1) / 2, bottom + 6, s, text, 1);
    }
    std::vector<double> yticks;
    if (c.log_y) {  // 1, 2 and 5 times powers of ten, in log10 units
        for (double d = std::floor(y0); d <= std::ceil(y1); d += 1)
            for (double m : {1.0, 2.0, 5.0})
                if (const double t = d + std::log10(m); t >= y0 && t <= y1) yticks.push_back(t);
    } else {
        yticks = nice_ticks(y0, y1, 5);
    }
    for (double t : yticks) {
        const double Y = bottom - (t - y0) / (y1 - y0) * (bottom - top);
        cv.line(left, Y, right, Y, grid);
        const std::string s = c.log_y ? format_tick(std::pow(10.0, t)) : format_tick(t);
        cv.text(left - 6 - Canvas::text_width(s, 1), static_cast<int>(Y) - 3, s, text, 1);
    }
    for (double m : c.markers) {
        const double X = px(m);
        for (int yy = top; yy < bottom; yy += 8)
            cv.line(X, yy, X, std::min(yy + 4, bottom), {120, 120, 120});
    }
    cv.line(left, bottom, right, bottom, axis);
    cv.line(left, top, left, bottom, axis);
    cv.text(left + (right - left - Canvas::text_width(c.x_label)) / 2, bottom + 22, c.x_label,
            text);
    cv.text_vertical(x + 4, bottom - (bottom - top - Canvas::text_width(c.y_label)) / 2, c.y_label,
                     text);
    for (const Series& s : c.series)
        for (std::size_t i = 1; i < s.x.size(); ++i)
            if (std::isfinite(s.y[i - 1]) && std::isfinite(s.y[i]))
                cv.line(px(s.x[i - 1]), py(s.y[i - 1]), px(s.x[i]), py(s.y[i]), s.colour, 2);
    // Legend, top right inside the plot.
    int ly = top + 6;
    int widest = 0;
    for (const Series& s : c.series) widest = std::max(widest, Canvas::text_width(s.name, 1));
    const int lx = right - widest - 34;
    if (c.series.size() > 1 || !c.series.empty()) {
        cv.fill_rect(lx - 6, ly - 4, widest + 38, static_cast<int>(c.series.size()) * 12 + 6,
                     {255, 255, 255});
        for (const Series& s : c.series) {
            cv.line(lx, ly + 3, lx + 20, ly + 3, s.colour, 2);
            cv.text(lx + 26, ly, s.name, text, 1);
            ly += 12;
        }
    }
}

}  // namespace tdbn::report
