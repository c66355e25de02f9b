#pragma once
// Line charts for the experiment report: axes with ticks, axis labels, a legend, vertical
// markers (command changes), drawn into a region of a Canvas.

#include <string>
#include <vector>

#include "report/png_canvas.h"

namespace tdbn::report {

struct Series {
    std::string name;
    Rgb colour;
    std::vector<double> x, y;
};

struct LineChart {
    std::string title, x_label, y_label;
    std::vector<Series> series;
    std::vector<double> markers;  // x positions of vertical dashed lines
    bool log_y = false;
};

// Draws `chart` in the rectangle (x, y, w, h) of `canvas`.
void chart_draw(Canvas& canvas, const LineChart& chart, int x, int y, int w, int h);

// The four variants' colours: original, R, S, R+S.
Rgb variant_colour(int index);

}  // namespace tdbn::report
