#include "app/contact_sheet.h"

#include <algorithm>
#include <string>

#include "synthesis/step_script.h"
#include "ui/panels.h"

namespace tdbn::viewer {

int ContactSheetLayout::width() const {
    return label_width + tile_width * static_cast<int>(steps.size()) + gap;
}
int ContactSheetLayout::height(int rows) const { return header_height + rows * tile_height; }

namespace {

// The command of `script` in force at `step`, as written there; empty before its first item or
// where it does not split into items.
std::string command_in_force(const std::string& script, int step) {
    auto items = step_script_split(script, "command script");
    std::string found;
    if (items)
        for (const StepScriptItem& item : items.value())
            if (item.step <= step) found = std::string(item.value);
    return found;
}

// "walk -> run (run commanded from step 100)", or "walk (no change at step 100)".
std::string strip_title(const std::string& script, int step) {
    const std::string from = command_in_force(script, step - 1),
                      to = command_in_force(script, step);
    if (from == to) return to + " (no change at step " + std::to_string(step) + ")";
    return from + " -> " + to + " (" + to + " commanded from step " + std::to_string(step) + ")";
}

}  // namespace

std::array<std::string, 2> contact_sheet_titles(const ContactSheetLayout& l) {
    return {strip_title(l.script, l.switch_step), strip_title(l.script, l.switch_back_step)};
}

void contact_sheet_render(ViewerApp& app, const ContactSheetLayout& l,
                          std::vector<unsigned char>& rgb) {
    const int rows = app.character_count(), w = l.width(), h = l.height(rows);
    const int middle = (l.switch_step + l.switch_back_step) / 2;
    std::vector<int> column_x;
    for (std::size_t k = 0; k < l.steps.size(); ++k)
        column_x.push_back(l.label_width + static_cast<int>(k) * l.tile_width +
                           (l.steps[k] >= middle ? l.gap : 0));
    const double dt = 1.0 / app.view().step_rate;
    const InputState no_input;
    while (app.view().step <= l.steps.back() && !app.finished()) {
        app.update(dt, no_input, false, w, h);
        const auto at = std::find(l.steps.begin(), l.steps.end(), app.view().step);
        if (at == l.steps.end()) continue;
        const int x = column_x[static_cast<std::size_t>(at - l.steps.begin())];
        for (int r = 0; r < rows; ++r)
            app.render_tile(r, x, h - l.header_height - (r + 1) * l.tile_height, l.tile_width,
                            l.tile_height);
    }
    // Labels and the margins (the tiles cleared only themselves).
    const std::array<float, 3> white{1, 1, 1}, grey{0.35f, 0.35f, 0.35f},
        accent{0.75f, 0.25f, 0.1f};
    std::vector<OverlayRect> rects{
        {0, 0, static_cast<float>(w), static_cast<float>(l.header_height), white},
        {0, 0, static_cast<float>(l.label_width), static_cast<float>(h), white}};
    std::vector<OverlayText> texts;
    const std::array<std::string, 2> titles = contact_sheet_titles(l);
    for (std::size_t k = 0; k < l.steps.size(); ++k) {
        const float x = static_cast<float>(column_x[k]);
        if (k > 0 && l.steps[k] >= middle && l.steps[k - 1] < middle)
            rects.push_back({x - l.gap, 0, x, static_cast<float>(h), white});
        const bool switched = l.steps[k] == l.switch_step || l.steps[k] == l.switch_back_step;
        texts.push_back(
            {x + 8, 24, "step " + std::to_string(l.steps[k]), switched ? accent : grey});
    }
    texts.push_back({static_cast<float>(column_x.front()) + 4, 4, titles[0]});
    const auto second =
        std::find_if(l.steps.begin(), l.steps.end(), [&](int s) { return s >= middle; });
    if (second != l.steps.end())
        texts.push_back(
            {static_cast<float>(column_x[static_cast<std::size_t>(second - l.steps.begin())]) + 4,
             4, titles[1]});
    for (int r = 0; r < rows; ++r) {
        const float y =
            static_cast<float>(l.header_height + r * l.tile_height + l.tile_height / 2 - 8);
        texts.push_back({8, y, app.character(r).label()});
        // A thin line between rows.
        rects.push_back({static_cast<float>(l.label_width),
                         static_cast<float>(l.header_height + r * l.tile_height) - 0.5f,
                         static_cast<float>(w),
                         static_cast<float>(l.header_height + r * l.tile_height) + 0.5f, white});
    }
    ui_new_frame_headless(w, h, dt);
    ui_draw_overlay(rects, texts);
    ui_render();
    app.read_pixels(w, h, rgb);
}

}  // namespace tdbn::viewer
