#include "report/figure_png.h"

#include "report/line_chart.h"

namespace tdbn::report {

Status figure_write_png(const FigureData& f, const std::string& path) {
    Canvas canvas(f.width, f.height);
    if (!f.heading.empty()) canvas.text(12, 8, f.heading, {20, 20, 20});
    for (const ChartData& c : f.charts) {
        LineChart chart{c.title, c.x_label, c.y_label, {}, c.markers, c.log_y};
        for (const SeriesData& s : c.series)
            chart.series.push_back({s.name, variant_colour(s.colour), s.x, s.y});
        chart_draw(canvas, chart, c.x, c.y, c.width, c.height);
    }
    return canvas.write_png(path);
}

}  // namespace tdbn::report
