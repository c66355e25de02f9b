#include "ui/panels.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "models/sesm.h"
#include "ui/clip_panel.h"
#include "ui/ui_audit.h"
#include "ui/widgets.h"

// [SECTION] drawing helpers: colours, the channel plot, the command timeline, the curve plot
// [SECTION] panels: one function each
// [SECTION] the layout's table and ui_draw

namespace tdbn::viewer {
namespace {

namespace wd = widgets;

// [SECTION] drawing helpers ------------------------------------------------------------------

constexpr ImU32 kMarkerColour = IM_COL32(200, 80, 40, 255);  // the start of a command change

// A command marker: a vertical line through a column of pixels' centres (AddLine adds the half
// pixel), so that it shows in its full colour rather than spread over two columns.
void marker_line(ImDrawList* dl, float x, float y0, float y1) {
    dl->AddLine(ImVec2(std::floor(x), y0), ImVec2(std::floor(x), y1), kMarkerColour);
}

ImU32 colour_of(const std::array<float, 3>& c, float a = 1.0f) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], a));
}
ImVec4 vec4_of(const std::array<float, 3>& c, float a = 1.0f) {
    return ImVec4(c[0], c[1], c[2], a);
}
float series_alpha(const UiView& v, int s) {
    return v.faded[static_cast<std::size_t>(s)] ? 0.35f : 1.0f;
}

// One channel plot with axes, labels, command markers and a series per character.
void channel_plot(const UiView& v, int channel, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const bool roomy = height >= 50;
    const float left = roomy ? 44.0f : 6.0f, bottom = roomy ? 14.0f : 2.0f;
    const ImVec2 a(p0.x + left, p0.y + 14), b(p0.x + width - 6, p0.y + height - bottom);
    float lo = 1e9f, hi = -1e9f;
    const int first = kPlotSteps - v.valid_steps;
    for (int s = 0; s < v.series; ++s)
        for (int k = first; k < kPlotSteps; ++k) {
            lo = std::min(lo, v.values[s][channel][k]);
            hi = std::max(hi, v.values[s][channel][k]);
        }
    if (!(hi > lo)) {
        lo -= 1;
        hi += 1;
    }
    const float pad = (hi - lo) * 0.08f;
    lo -= pad;
    hi += pad;
    // (No fill: the window background shows through; software GL pays for every covered pixel.)
    dl->AddRect(a, b, IM_COL32(120, 120, 120, 255));
    auto X = [&](int k) { return a.x + (b.x - a.x) * static_cast<float>(k) / (kPlotSteps - 1); };
    auto Y = [&](float val) { return b.y - (b.y - a.y) * (val - lo) / (hi - lo); };
    for (int m = 0; m < v.marker_count; ++m) marker_line(dl, X(v.markers[m]), a.y, b.y);
    char buf[64];
    if (roomy) {  // room for the axis limits at the top and bottom of the axis
        const char* format = std::max(std::abs(hi), std::abs(lo)) >= 100 ? "%.0f" : "%.1f";
        std::snprintf(buf, sizeof buf, format, hi);
        wd::canvas_text(dl, ImVec2(p0.x, a.y - 2), IM_COL32(60, 60, 60, 255), buf, a.x - 1);
        std::snprintf(buf, sizeof buf, format, lo);
        wd::canvas_text(dl, ImVec2(p0.x, b.y - 12), IM_COL32(60, 60, 60, 255), buf, a.x - 1);
        std::snprintf(buf, sizeof buf, "%s (deg)", v.channel_names[channel]);
        wd::canvas_text(dl, ImVec2(b.x - 98, b.y + 1), IM_COL32(90, 90, 90, 255), "last 300 steps",
                        b.x);
    } else {
        std::snprintf(buf, sizeof buf, "%s, %.0f..%.0f deg", v.channel_names[channel], lo, hi);
    }
    wd::canvas_text(dl, ImVec2(a.x + 2, p0.y), IM_COL32(20, 20, 20, 255), buf, b.x);
    // One polyline per series (integer width: ImGui's cheap textured anti-aliasing), with a point
    // every few steps so that segments are at least 3 pixels long: software GL pays for every
    // segment (its setup, and the 4x4 pixel blocks it touches), and the line looks the same.
    static std::array<ImVec2, kPlotSteps> points;
    const int stride = std::clamp(
        static_cast<int>(std::ceil(3.0f * (kPlotSteps - 1) / std::max(b.x - a.x, 1.0f))), 1, 8);
    for (int s = 0; s < v.series; ++s) {
        int n = 0;
        for (int k = kPlotSteps - 1; k >= std::max(first, 0); k -= stride)
            points[static_cast<std::size_t>(n++)] = ImVec2(X(k), Y(v.values[s][channel][k]));
        if (n > 1)
            dl->AddPolyline(points.data(), n, colour_of(v.colours[s], series_alpha(v, s)),
                            ImDrawFlags_None, 1.0f);
    }
    wd::audit_area(v.channel_names[channel], a, b);
    ImGui::Dummy(ImVec2(width, height));
}

// Distinct colours of the gaits in the timeline (gait 0 leaves the strip white).
ImU32 gait_colour(int g) {
    static constexpr ImU32 kColours[] = {
        IM_COL32(255, 255, 255, 255), IM_COL32(235, 150, 80, 255),  IM_COL32(110, 170, 230, 255),
        IM_COL32(140, 200, 120, 255), IM_COL32(200, 140, 210, 255), IM_COL32(230, 210, 100, 255)};
    return kColours[g % 6 == 0 && g > 0 ? 1 + (g / 6) % 5 : g % 6];
}

// One axis of the command over the plotted steps, in [a, b]: each step's `count` weights of
// `rows` stacked from the bottom (the first white: with two gaits it reads walk at the bottom,
// run at the top), the first and last names at the left, the starts of command changes marked.
template <std::size_t N>
void weight_strip(ImDrawList* dl, const UiView& v,
                  const std::array<std::array<float, N>, kPlotSteps>& rows,
                  const std::vector<std::string>& names, ImVec2 p0, ImVec2 a, ImVec2 b) {
    dl->AddRectFilled(a, b, IM_COL32(255, 255, 255, 255));
    const int first = kPlotSteps - v.valid_steps;
    const int count = std::min(static_cast<int>(names.size()), static_cast<int>(N));
    const auto X = [&](int k) {
        return a.x + (b.x - a.x) * static_cast<float>(k) / (kPlotSteps - 1);
    };
    // One rectangle per run of equal weights (axis-aligned rectangles are not anti-aliased, so
    // no seams).
    for (int k = std::max(first, 0); k < kPlotSteps;) {
        int end = k + 1;
        while (end < kPlotSteps && rows[end] == rows[k]) ++end;
        float below = rows[k][0];
        for (int g = 1; g < count; ++g) {
            const float w = rows[k][static_cast<std::size_t>(g)];
            if (w > 0)
                dl->AddRectFilled(
                    ImVec2(X(k), b.y - (b.y - a.y) * (below + w)),
                    ImVec2(X(std::min(end, kPlotSteps - 1)), b.y - (b.y - a.y) * below),
                    gait_colour(g));
            below += w;
        }
        k = end;
    }
    for (int m = 0; m < v.marker_count; ++m) marker_line(dl, X(v.markers[m]), a.y, b.y);
    dl->AddRect(a, b, IM_COL32(120, 120, 120, 255));
    if (count < 2) return;
    const ImU32 ink = IM_COL32(60, 60, 60, 255);
    if (b.y - a.y >= 24) {
        wd::canvas_text(dl, ImVec2(p0.x, a.y - 2), ink, names.back().c_str(), a.x - 1);
        wd::canvas_text(dl, ImVec2(p0.x, b.y - 12), ink, names.front().c_str(), a.x - 1);
    } else {
        // Too low for two names: the axis named inside, over the first weight's white.
        wd::canvas_text(dl, ImVec2(a.x + 3, a.y), IM_COL32(120, 120, 120, 255), "style", b.x - 1);
    }
}

// The command over the plotted steps: the gaits' strip and, under it when the model has styles,
// the styles' (as the channel plots, the starts of command changes marked).
void command_timeline(const UiView& v, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 a(p0.x + 30, p0.y), b(p0.x + width, p0.y + height);
    weight_strip(dl, v, v.commands, v.gaits, p0, a, b);
    wd::audit_area("timeline", a, b);
    float drawn = height;
    if (!v.styles.empty()) {
        const float gap = 2, strip = 14;
        const ImVec2 sa(a.x, b.y + gap), sb(b.x, b.y + gap + strip);
        weight_strip(dl, v, v.style_commands, v.styles, ImVec2(p0.x, sa.y), sa, sb);
        wd::audit_area("style timeline", sa, sb);
        if (ImGui::IsMouseHoveringRect(sa, sb)) {
            std::string names = "styles, stacked from the bottom: ";
            for (std::size_t k = 0; k < v.styles.size(); ++k)
                names += (k ? ", " : "") + v.styles[k];
            ImGui::SetTooltip("%s", names.c_str());
        }
        drawn += gap + strip;
    }
    ImGui::Dummy(ImVec2(width, drawn));
}

// Per-epoch curves over the run's epochs (so they grow left to right as it trains), one line
// each, with a title and the latest value above; log scale when they span more than a decade.
void curve_plot(const char* title, const std::vector<float>* curves, int count, int epochs,
                ImU32 colour, float width, float height) {
    wd::text(title);
    float lo = 1e30f, hi = -1e30f;
    std::size_t longest = 0;
    int latest = -1;
    for (int c = 0; c < count; ++c) {
        for (float v : curves[c]) lo = std::min(lo, v), hi = std::max(hi, v);
        if (curves[c].size() >= longest && !curves[c].empty())
            longest = curves[c].size(), latest = c;
    }
    const bool log_scale = lo > 0 && hi / lo > 10;
    if (latest >= 0)
        wd::textf("%.4g, epoch %zu of %d%s", static_cast<double>(curves[latest].back()), longest,
                  epochs, log_scale ? " (log)" : "");
    else
        wd::text("no epoch yet");
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 a(p0.x + 2, p0.y), b(p0.x + width - 2, p0.y + height);
    dl->AddRectFilled(a, b, IM_COL32(255, 255, 255, 255));
    dl->AddRect(a, b, IM_COL32(120, 120, 120, 255));
    const auto f = [&](float v) { return log_scale ? std::log10(v) : v; };
    const float flo = latest >= 0 ? f(lo) : 0.0f,
                fhi = latest >= 0 && f(hi) > f(lo) ? f(hi) : flo + 1;
    const float span = static_cast<float>(std::max(epochs - 1, 1));
    for (int c = 0; c < count; ++c) {
        const std::vector<float>& values = curves[c];
        for (std::size_t k = 1; k < values.size(); ++k) {
            const auto at = [&](std::size_t i) {
                return ImVec2(a.x + (b.x - a.x) * std::min(static_cast<float>(i) / span, 1.0f),
                              b.y - (b.y - a.y) * (f(values[i]) - flo) / (fhi - flo));
            };
            dl->AddLine(at(k - 1), at(k), colour, 1.0f);
        }
    }
    wd::audit_area(title, a, b);
    ImGui::Dummy(ImVec2(width, height + 2));
}

// "walk", or "walk 0.25 + run 0.75", into `buf` (no allocation). A blend names every gait in it;
// a model with styles adds the style with the most weight ("walk + exhausted").
void command_text(const UiView& v, char* buf, std::size_t size) {
    buf[0] = '\0';
    std::size_t used = 0;
    for (std::size_t g = 0; g < v.gaits.size() && used < size; ++g) {
        const double w = v.command.weight[g];
        if (w <= 0) continue;
        if (w >= 1) {
            used = static_cast<std::size_t>(std::snprintf(buf, size, "%s", v.gaits[g].c_str()));
            break;
        }
        used += static_cast<std::size_t>(std::snprintf(buf + used, size - used, "%s%s %.2f",
                                                       used ? " + " : "", v.gaits[g].c_str(), w));
    }
    if (v.styles.empty() || used >= size) return;
    // The styles: the one in force, or each of a blend with its weight (style 0 has the rest).
    const auto weight = [&](std::size_t k) {
        return command_style_weight(v.command, static_cast<int>(k),
                                    static_cast<int>(v.styles.size()));
    };
    const std::size_t style = static_cast<std::size_t>(v.command.dominant_style());
    if (style < v.styles.size() && weight(style) >= 0.995) {
        std::snprintf(buf + used, size - used, " + %s", v.styles[style].c_str());
        return;
    }
    for (std::size_t k = 0; k < v.styles.size() && used < size; ++k)
        if (weight(k) > 0.005)
            used += static_cast<std::size_t>(std::snprintf(buf + used, size - used, " + %s %.2f",
                                                           v.styles[k].c_str(), weight(k)));
}

// [SECTION] panels ---------------------------------------------------------------------------

// Labels of input fields on the right, their fields as wide as the widest label leaves room for.
void push_field_width(const char* widest_label) {
    ImGui::PushItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x -
                                             ImGui::CalcTextSize(widest_label).x -
                                             ImGui::GetStyle().ItemInnerSpacing.x));
}

void timeline_slider(UiState& st, const UiView& v);

// A row of style buttons (Shift + 1-9 by position), when the model has styles: each sets the
// style and keeps the gait.
void style_buttons(UiState& st, const UiView& v) {
    const int styles = std::min(static_cast<int>(v.styles.size()), kMaxStyles);
    if (styles == 0) return;
    wd::text("style");
    for (int k = 0; k < styles; ++k) {
        char label[48];
        const std::string& name = v.styles[static_cast<std::size_t>(k)];
        if (k < 9)
            std::snprintf(label, sizeof label, "%s (S-%d)", name.c_str(), k + 1);
        else
            std::snprintf(label, sizeof label, "%s", name.c_str());
        if (k > 0) wd::flow(wd::button_width(label));
        const bool chosen = st.command_target.dominant_style() == k;
        if (chosen)
            ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (wd::button(label)) st.command_target.style = GaitCommand::single(0, k).style;
        if (chosen) ImGui::PopStyleColor();
    }
}

// A weight slider per name ("walk 0.25"); when one changes the others are rescaled so that the
// `count` weights sum to 1 (and true is returned). `id` keeps the sliders of two axes apart.
bool weight_sliders(double* weights, const std::vector<std::string>& names, int count,
                    const char* id) {
    bool any = false;
    char label[96];
    float widest = 0;
    for (int g = 0; g < count; ++g)
        widest =
            std::max(widest, ImGui::CalcTextSize(names[static_cast<std::size_t>(g)].c_str()).x);
    widest += ImGui::CalcTextSize(" 0.00").x;
    ImGui::PushItemWidth(std::max(
        40.0f, ImGui::GetContentRegionAvail().x - widest - ImGui::GetStyle().ItemInnerSpacing.x));
    for (int g = 0; g < count; ++g) {
        float w = static_cast<float>(weights[g]);
        std::snprintf(label, sizeof label, "%s %.2f###%s%d",
                      names[static_cast<std::size_t>(g)].c_str(), static_cast<double>(w), id, g);
        const bool changed =
            ImGui::SliderFloat(label, &w, 0.0f, 1.0f, "", ImGuiSliderFlags_AlwaysClamp);
        wd::audit_item(label);
        if (!changed) continue;
        any = true;
        double rest = 0;
        for (int k = 0; k < count; ++k)
            if (k != g) rest += weights[k];
        for (int k = 0; k < count; ++k)
            weights[k] = k == g     ? w
                         : rest > 0 ? weights[k] * (1.0 - w) / rest
                                    : (1.0 - w) / (count - 1);
    }
    ImGui::PopItemWidth();
    return any;
}

// The style blend, a weight per style (style 0 has what the others leave), when the model has
// styles: open at first, folded by a click on its title.
void style_blend(UiState& st, const UiView& v) {
    const int styles = std::min(static_cast<int>(v.styles.size()), kMaxStyles);
    if (styles < 2) return;
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::TreeNode("style blend")) return;
    std::array<double, kMaxStyles> w{};
    for (int k = 0; k < styles; ++k)
        w[static_cast<std::size_t>(k)] = command_style_weight(st.command_target, k, styles);
    if (weight_sliders(w.data(), v.styles, styles, "style"))
        for (int k = 0; k < styles; ++k)
            st.command_target.style[static_cast<std::size_t>(k)] = w[static_cast<std::size_t>(k)];
    ImGui::TreePop();
}

// Gait buttons (W and R for walk and run, 1-9 by position), the blend, the command in force,
// the recognised gait of each character, the timeline and the clock. No slider draws its value
// under its handle: the value is in the label or on the command line.
void gait_panel(UiState& st, const UiView& v) {
    const int gaits = std::min(static_cast<int>(v.gaits.size()), kMaxGaits);
    char labels[kMaxGaits][48];
    float widest = 0;
    for (int g = 0; g < gaits; ++g) {
        const std::string& name = v.gaits[static_cast<std::size_t>(g)];
        const char* key = name == "walk" ? "W, " : name == "run" ? "R, " : "";
        if (g < 9)
            std::snprintf(labels[g], sizeof labels[g], "%s (%s%d)", name.c_str(), key, g + 1);
        else
            std::snprintf(labels[g], sizeof labels[g], "%s", name.c_str());
        widest = std::max(widest, wd::button_width(labels[g]));
    }
    const float spacing = ImGui::GetStyle().ItemSpacing.x, room = ImGui::GetContentRegionAvail().x;
    const int per_row = std::clamp(static_cast<int>((room + spacing) / (widest + spacing)), 1,
                                   std::max(std::min(gaits, 3), 1));
    const float width =
        (room - spacing * static_cast<float>(per_row - 1)) / static_cast<float>(per_row);
    for (int g = 0; g < gaits; ++g) {
        if (g % per_row != 0) ImGui::SameLine();
        const bool chosen = st.command_target.weight == GaitCommand::single(g).weight;
        if (chosen)
            ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (wd::button(labels[g], ImVec2(width, 0)))
            st.command_target.weight = GaitCommand::single(g).weight;
        if (chosen) ImGui::PopStyleColor();
    }
    style_buttons(st, v);
    char label[96];
    if (gaits == 2) {
        // One slider between the two gaits (the weight of the second), their names at its ends.
        float w = static_cast<float>(st.command_target.weight[1]);
        wd::text(v.gaits[0].c_str());
        ImGui::SameLine();
        ImGui::SetNextItemWidth(std::max(40.0f, ImGui::GetContentRegionAvail().x -
                                                    ImGui::CalcTextSize(v.gaits[1].c_str()).x -
                                                    spacing));
        if (ImGui::SliderFloat("##blend", &w, 0.0f, 1.0f, "", ImGuiSliderFlags_AlwaysClamp)) {
            st.command_target.weight[0] = 1.0 - w;
            st.command_target.weight[1] = w;
        }
        if (ImGui::IsItemHovered() || ImGui::IsItemActive())
            ImGui::SetTooltip("%s %.2f, %s %.2f", v.gaits[0].c_str(), 1.0 - w, v.gaits[1].c_str(),
                              w);
        ImGui::SameLine();
        wd::text(v.gaits[1].c_str());
    } else {
        weight_sliders(st.command_target.weight.data(), v.gaits, gaits, "weight");
    }
    style_blend(st, v);
    if (v.travels) {
        // Steering: the target heading (A/D or the arrow keys turn it), and the facing now.
        float h = st.heading;
        wd::textf("heading %ld, facing %ld (A/D)", std::lround(h), std::lround(v.heading));
        if (v.learned_turn)
            wd::textf("turn asked %+ld, turning %+ld deg/s", std::lround(v.turn_asked),
                      std::lround(v.turning));
        ImGui::SetNextItemWidth(std::max(40.0f, ImGui::GetContentRegionAvail().x));
        if (ImGui::SliderFloat("##heading", &h, -180.0f, 180.0f, "", ImGuiSliderFlags_AlwaysClamp))
            st.heading = h;
        wd::audit_item("##heading");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip(v.learned_turn
                                  ? "target heading %.0f degrees; the model turns by its learned "
                                    "turn input, asked the turn towards it"
                                  : "target heading %.0f degrees; turning is edited at a bounded "
                                    "rate, not learned",
                              static_cast<double>(h));
    }
    char text[160];
    command_text(v, text, sizeof text);
    wd::textf("command: %s", text);
    wd::text("recognised:");
    for (int s = 0; s < v.series; ++s) {
        char name[96];
        std::snprintf(name, sizeof name, "%s%s%s", v.recognised[s] ? v.recognised[s] : "none",
                      v.recognised_style[s] ? " + " : "",
                      v.recognised_style[s] ? v.recognised_style[s] : "");
        wd::flow(ImGui::CalcTextSize(name).x);
        wd::textf_coloured(vec4_of(v.colours[s], series_alpha(v, s)), "%s", name);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s; %s", v.labels[s].c_str(),
                              v.recogniser_source[s] ? v.recogniser_source[s] : "");
    }
    if (std::any_of(v.ground_speed.begin(), v.ground_speed.begin() + v.series,
                    [](float f) { return f >= 0; })) {
        wd::text("speed:");
        for (int s = 0; s < v.series; ++s) {
            const float f = v.ground_speed[static_cast<std::size_t>(s)];
            if (f < 0)
                std::snprintf(label, sizeof label, "in place");
            else
                std::snprintf(label, sizeof label, "%.2f m/s", f);
            wd::flow(ImGui::CalcTextSize(label).x);
            wd::textf_coloured(vec4_of(v.colours[s], series_alpha(v, s)), "%s", label);
        }
    }
    wd::textf("step %d at %.0f Hz", v.step, v.step_rate);
    command_timeline(v, ImGui::GetContentRegionAvail().x, 28);
    ImGui::Separator();
    wd::checkbox("pause (space)", &st.paused);
    wd::flow(wd::button_width("step (.)"));
    if (wd::button("step (.)")) st.step_once = true;
    push_field_width("timeline: 4096 back");
    std::snprintf(label, sizeof label, "speed %.1fx###speed", st.speed);
    ImGui::SliderFloat(label, &st.speed, 0.1f, 4.0f, "",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    wd::audit_item(label);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ctrl+click to type a speed");
    timeline_slider(st, v);
    ImGui::PopItemWidth();
}

// The recorded steps, the oldest at the left end and live at the right (a step back is shown
// paused; play jumps back to live).
void timeline_slider(UiState& st, const UiView& v) {
    char label[64];
    if (st.scrub == 0)
        std::snprintf(label, sizeof label, "timeline: live###timeline");
    else
        std::snprintf(label, sizeof label, "timeline: %d back###timeline", st.scrub);
    const int last = std::max(v.recorded_steps - 1, 0);
    int at = last - std::clamp(st.scrub, 0, last);
    const float width = ImGui::CalcItemWidth();
    if (ImGui::SliderInt(label, &at, 0, last, "", ImGuiSliderFlags_AlwaysClamp))
        st.scrub = last - std::clamp(at, 0, last);
    wd::audit_item(label);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%d steps recorded: left the oldest, right live", v.recorded_steps);
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    wd::audit_area("timeline slider", a, ImVec2(a.x + width, b.y));
}

// Character labels over their heads, kept inside the 3-D view. When neighbours are too close
// for whole labels, every other one moves up a line; any still too long gives way to its short
// name (the Model panel has them whole).
void character_labels(const UiView& v, const Rect& view) {
    ImDrawList* fg = ImGui::GetBackgroundDrawList();
    const auto room_for = [&](int s, int stride) {
        float room = view.width() - 8;
        for (int o = s % stride; o < v.series; o += stride)
            if (o != s && std::abs(v.label_at[o][1] - v.label_at[s][1]) < 30)
                room = std::min(room, std::abs(v.label_at[o][0] - v.label_at[s][0]) - 12);
        return room;
    };
    bool crowded = false;
    for (int s = 0; s < v.series; ++s)
        crowded |= ImGui::CalcTextSize(v.labels[s].c_str()).x > room_for(s, 1);
    const int stride = crowded ? 2 : 1;
    for (int s = 0; s < v.series; ++s) {
        const bool fits = ImGui::CalcTextSize(v.labels[s].c_str()).x <= room_for(s, stride);
        const char* label = fits ? v.labels[s].c_str() : v.short_labels[s].c_str();
        const ImVec2 size = ImGui::CalcTextSize(label);
        const float raise = crowded && s % 2 == 1 ? size.y + 6 : 0.0f;
        const float x = std::clamp(v.label_at[s][0] - size.x / 2, view.x0 + 4,
                                   std::max(view.x0 + 4, view.x1 - 4 - size.x));
        const float y = std::max(v.label_at[s][1] - raise, view.y0 + 2);
        const float alpha = series_alpha(v, s);
        fg->AddRectFilled(ImVec2(x - 4, y - 2), ImVec2(x + size.x + 4, y + size.y + 2),
                          colour_of(v.colours[s], 0.85f * alpha), 3.0f);
        fg->AddText(ImVec2(x, y), IM_COL32(255, 255, 255, static_cast<int>(255 * alpha)), label);
        char name[32];
        std::snprintf(name, sizeof name, "label: %s", label);
        wd::audit_area(name, ImVec2(x, y), ImVec2(x + size.x, y + size.y));
    }
}

// The clicked goal: a ring on the floor with a dot at its centre, clipped to the 3-D view (the
// docked panels' backgrounds may be filled by the renderer, so nothing under them would hide it).
void goal_marker(const UiView& v, const Rect& view) {
    if (v.goal_points < 3) return;
    ImDrawList* bg = ImGui::GetBackgroundDrawList();
    bg->PushClipRect(ImVec2(view.x0, view.y0), ImVec2(view.x1, view.y1), true);
    ImVec2 points[std::tuple_size_v<decltype(v.goal_ring)>];
    ImVec2 lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
    for (int k = 0; k < v.goal_points; ++k) {
        points[k] = ImVec2(v.goal_ring[k][0], v.goal_ring[k][1]);
        lo = ImVec2(std::min(lo.x, points[k].x), std::min(lo.y, points[k].y));
        hi = ImVec2(std::max(hi.x, points[k].x), std::max(hi.y, points[k].y));
    }
    bg->AddPolyline(points, v.goal_points, kMarkerColour, ImDrawFlags_Closed, 3.0f);
    bg->AddCircleFilled(ImVec2(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)), 3.0f, kMarkerColour);
    bg->PopClipRect();
    wd::audit_area("goal marker", lo, hi);
}

// The models (each name in its character's colour: single mode shows the chosen one; side by
// side highlights it), the view's options, and opening and saving model files.
void model_panel(UiState& st, const UiView& v) {
    wd::status(v.status[kModelPanel]);
    const int models = static_cast<int>(v.variant_names.size());
    int* chosen = st.side_by_side ? &st.highlight : &st.variant;
    const float radio = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x;
    char label[80];
    if (st.side_by_side) {
        wd::text("highlight:");
        wd::flow(radio + ImGui::CalcTextSize("none").x);
        wd::radio("none", chosen, -1);
    }
    for (int i = 0; i < models; ++i) {
        const std::string& name = v.variant_names[static_cast<std::size_t>(i)];
        char id[96];
        std::snprintf(id, sizeof id, "%s##model%d", name.c_str(), i);
        wd::shorten(id, ImGui::GetContentRegionAvail().x - radio, label, sizeof label);
        const float width = radio + ImGui::CalcTextSize(label, nullptr, true).x;
        if (i > 0 || st.side_by_side) wd::flow(width);
        const ImVec4 colour = i < static_cast<int>(v.variant_colours.size())
                                  ? vec4_of(v.variant_colours[static_cast<std::size_t>(i)])
                                  : ImVec4(0, 0, 0, 1);
        wd::radio(label, chosen, i, &colour);
        if (ImGui::IsItemHovered() && std::strcmp(label, id) != 0)
            ImGui::SetTooltip("%s", name.c_str());
    }
    wd::checkbox("side by side", &st.side_by_side);
    wd::checkbox("follow root", &st.follow_root);
    if (wd::button("reset camera")) st.reset_camera = true;
    wd::flow(wd::button_width("reset layout"));
    if (wd::button("reset layout")) st.reset_layout = true;
    wd::checkbox("plots", &st.show_plots);
    wd::flow(ImGui::GetFrameHeight() + ImGui::CalcTextSize("joints").x +
             ImGui::GetStyle().ItemInnerSpacing.x);
    wd::checkbox("joints", &st.show_joints);
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##model", st.model_path.data(), st.model_path.size());
    if (wd::button("open")) st.open_model = true;
    wd::flow(wd::button_width("save shown"));
    if (wd::button("save shown")) st.save_model = true;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("saves under the name above, or a new numbered one if it exists");
}

// Digits only (the seed field).
int digits_only(ImGuiInputTextCallbackData* data) {
    return data->EventChar >= '0' && data->EventChar <= '9' ? 0 : 1;
}

// The seed as typed, 0..2^64-1: more is clamped to the largest; shown clamped once the field is
// left.
void seed_field(UiState& st) {
    const bool edited = ImGui::InputText("seed", st.seed_text.data(), st.seed_text.size(),
                                         ImGuiInputTextFlags_CallbackCharFilter, digits_only);
    wd::audit_item("seed");
    if (edited) {
        errno = 0;
        const unsigned long long seed = std::strtoull(st.seed_text.data(), nullptr, 10);
        st.train_seed = errno == ERANGE ? UINT64_MAX : static_cast<std::uint64_t>(seed);
    }
    if (!ImGui::IsItemActive())
        std::snprintf(st.seed_text.data(), st.seed_text.size(), "%llu",
                      static_cast<unsigned long long>(st.train_seed));
}

// An epochs field, clamped to 1..kMaxEpochs as it is typed (shown clamped once left).
void epochs_field(const char* label, int* epochs, const char* tooltip) {
    ImGui::InputInt(label, epochs, 0);
    *epochs = std::clamp(*epochs, 1, kMaxEpochs);
    wd::audit_item(label);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (1 to %d)", tooltip, kMaxEpochs);
}

void training_panel(UiState& st, const UiView& v) {
    wd::status(v.status[kTrainingPanel]);
    push_field_width("L1 epochs");
    ImGui::InputText("data", st.data_path.data(), st.data_path.size());
    wd::audit_item("data");
    ImGui::InputTextWithHint("skeleton", "35.asf (default)", st.skeleton_path.data(),
                             st.skeleton_path.size());
    wd::audit_item("skeleton");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the skeleton (.asf) in the data folder, or a path to one");
    ImGui::InputTextWithHint("config", "the reference (default)", st.config_path.data(),
                             st.config_path.size());
    wd::audit_item("config");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a configuration file, e.g. configs/bandai-styles.json: its data description (BVH "
            "clips, labels, styles) and schedule; the epochs below replace its own");
    static const std::array<const char*, kAllVariants.size()> variants = [] {
        std::array<const char*, kAllVariants.size()> labels{};
        for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = variant_label(kAllVariants[i]);
        return labels;
    }();
    const int last = static_cast<int>(variants.size()) - 1;
    ImGui::Combo("variant", &st.train_variant, variants.data(), last + 1);
    wd::audit_item("variant");
    wd::audit_framed_text(variants[static_cast<std::size_t>(std::clamp(st.train_variant, 0, last))],
                          ImGui::CalcItemWidth() - ImGui::GetFrameHeight());
    seed_field(st);
    epochs_field("L1 epochs", &st.train_layer1_epochs,
                 "epochs of layer 1: the five body-part RBMs");
    epochs_field("L2 epochs", &st.train_layer2_epochs, "epochs of layer 2: the temporal layer");
    ImGui::PopItemWidth();
    if (v.training_running) ImGui::BeginDisabled();
    if (wd::button("start training")) st.start_training = true;
    if (v.training_running) ImGui::EndDisabled();
    char percent[16];
    std::snprintf(percent, sizeof percent, "%.0f%%", 100.0 * v.training_fraction);
    ImGui::ProgressBar(static_cast<float>(v.training_fraction), ImVec2(-1, 0), percent);
    wd::text(v.training_stage.empty() ? "idle" : v.training_stage.c_str());
    const float cw = ImGui::GetContentRegionAvail().x;
    const int parts = static_cast<int>(v.curve_part_recon.size());
    curve_plot("RBM reconstruction error, per RBM", v.curve_part_recon.data(), parts,
               v.layer1_epochs, IM_COL32(46, 115, 190, 255), cw, 44);
    curve_plot("RBM free energy, per RBM", v.curve_part_free_energy.data(), parts, v.layer1_epochs,
               IM_COL32(140, 97, 184, 255), cw, 44);
    curve_plot("temporal layer prediction error", &v.curve_top_recon, 1, v.layer2_epochs,
               IM_COL32(204, 56, 51, 255), cw, 44);
}

void export_panel(UiState& st, const UiView& v) {
    wd::status(v.status[kExportPanel]);
    push_field_width("folder");
    ImGui::InputText("folder", st.export_dir.data(), st.export_dir.size());
    wd::audit_item("folder");
    ImGui::PopItemWidth();
    wd::text("each export: a new numbered folder in it");
    wd::checkbox("BVH", &st.export_bvh);
    wd::flow(ImGui::GetFrameHeight() + 30);
    wd::checkbox("AMC", &st.export_amc);
    wd::flow(ImGui::GetFrameHeight() + 30);
    wd::checkbox("CSV", &st.export_csv);
    if (wd::button("export motion")) st.export_motion = true;
    char text[48];
    std::snprintf(text, sizeof text, "%d steps", v.recorded_steps);
    wd::flow(ImGui::CalcTextSize(text).x);
    wd::text(text);
    wd::checkbox("record PNG frames", &st.record_frames);
    if (st.record_frames) {
        std::snprintf(text, sizeof text, "%d frames", v.recorded_frames);
        wd::flow(ImGui::CalcTextSize(text).x);
        wd::text(text);
    }
    if (wd::button("screenshot (F12)")) st.screenshot = true;
}

void stats_panel(UiState&, const UiView& v) {
    wd::status(v.status[kStatsPanel]);
    wd::textf("%.0f fps, %.1f ms/frame", v.fps, v.frame_ms);
    wd::textf("model step %.1f us", v.step_us);
}

void plots_panel(UiState&, const UiView& v) {
    const float w = ImGui::GetContentRegionAvail().x;
    // As tall as the panel allows, down to a readable minimum (then the panel scrolls).
    const float h = std::max(30.0f, (ImGui::GetContentRegionAvail().y - 4) / kPlotChannels -
                                        ImGui::GetStyle().ItemSpacing.y);
    for (int c = 0; c < kPlotChannels; ++c) channel_plot(v, c, w, h);
}

// The mouse and keys, along the bottom of the 3-D view.
void hint_line(const Rect& r) {
    if (r.width() < 40 || r.height() < 8) return;
    ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(r.width(), r.height()), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.6f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 2));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(8, 8));
    constexpr ImGuiWindowFlags kFlags =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
        ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
        ImGuiWindowFlags_NoBringToFrontOnFocus;
    const bool open = ImGui::Begin("##hint", nullptr, kFlags);
    wd::audit_window("##hint");
    if (open)
        wd::text(
            "drag: orbit, right drag: pan, wheel: zoom, Home: reset view, W/R: walk/run, A/D: "
            "turn, click: walk there, L: reset layout");
    ImGui::End();
    ImGui::PopStyleVar(3);
}

// [SECTION] the layout's table and ui_draw ---------------------------------------------------

// A panel: where the layout puts it, what draws it, whether it is drawn at all, and whether it
// starts collapsed in a display of that size.
struct PanelEntry {
    PanelSpec spec;
    void (*draw)(UiState&, const UiView&);
    bool (*shown)(const UiState&);
    bool (*starts_collapsed)(const UiState&, const ImVec2& display);
};

bool always(const UiState&) { return true; }
bool collapsed_never(const UiState&, const ImVec2&) { return false; }
bool collapsed_always(const UiState&, const ImVec2&) { return true; }
bool collapsed_when_short(const UiState&, const ImVec2& d) { return d.y < 640; }
bool collapsed_unless_asked(const UiState& st, const ImVec2&) { return !st.show_training; }
bool plots_shown(const UiState& st) { return st.show_plots; }
bool collapsed_without_clip(const UiState& st, const ImVec2&) {
    return st.clip.clip_path[0] == '\0';
}

// Each column stacks its panels in this order from the top.
const PanelEntry kPanels[kPanelCount] = {
    {{"Gait", Column::kLeft, false, 120}, gait_panel, always, collapsed_never},
    {{"Model", Column::kLeft, false, 90}, model_panel, always, collapsed_when_short},
    {{"Export", Column::kLeft, false, 90}, export_panel, always, collapsed_always},
    {{"Stats", Column::kLeft, false, 80}, stats_panel, always, collapsed_never},
    {{"Clip", Column::kRight, false, 150}, clip_panel, always, collapsed_without_clip},
    {{"Training", Column::kRight, false, 140}, training_panel, always, collapsed_unless_asked},
    {{"Plots", Column::kRight, true, 150}, plots_panel, plots_shown, collapsed_never},
};

void layout_defaults(UiState& st, const ImVec2& display) {
    for (int i = 0; i < kPanelCount; ++i) {
        PanelState& p = st.panels[static_cast<std::size_t>(i)];
        p = PanelState{};
        p.collapsed = kPanels[i].starts_collapsed(st, display);
    }
}

// A window's title must fit its title bar (after the collapse arrow).
void audit_title(const char* title) {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    const ImGuiStyle& style = ImGui::GetStyle();
    const float x = pos.x + style.FramePadding.x + ImGui::GetFontSize() + style.ItemInnerSpacing.x;
    const Rect bar{pos.x, pos.y, pos.x + size.x - style.FramePadding.x,
                   pos.y + ImGui::GetFrameHeight()};
    const Rect text{x, pos.y, x + ImGui::CalcTextSize(title, nullptr, true).x,
                    pos.y + ImGui::GetFrameHeight()};
    UiAudit& audit = ui_audit();
    if (!audit.enabled || audit.text_count >= static_cast<int>(audit.texts.size())) return;
    UiTextRecord& r = audit.texts[static_cast<std::size_t>(audit.text_count++)];
    std::snprintf(r.window.data(), r.window.size(), "%s", title);
    std::snprintf(r.text.data(), r.text.size(), "%s (title)", title);
    r.rect = text;
    r.visible = bar;
    r.scrolls = false;
}

// A right click on a panel's title bar: the layout's menu (L resets the layout too).
void layout_menu(UiState& st) {
    if (!ImGui::BeginPopupContextItem("##layout")) return;
    if (ImGui::MenuItem("reset layout", "L")) st.reset_layout = true;
    wd::audit_item("menu: reset layout");
    ImGui::EndPopup();
}

// Whether the user drags panel `p` by its title bar (ImGui moves it then, not the layout): the
// left button went down on the bar where the panel was last drawn (right of the collapse arrow)
// and has moved since.
bool title_dragged(PanelState& p) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) p.held = false;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const ImVec2 at = ImGui::GetIO().MousePos;
        const float bar = ImGui::GetFrameHeight();
        p.held = p.shown && p.hovered && at.x >= p.rect.x0 + bar && at.x < p.rect.x1 &&
                 at.y >= p.rect.y0 && at.y < p.rect.y0 + bar;
    }
    return p.held && ImGui::IsMouseDragging(ImGuiMouseButton_Left);
}

// Places panel i where the layout says (unless the user has moved it: then it floats, kept
// inside the window), draws it, and keeps what the layout needs next frame.
void panel_window(int i, UiState& st, const UiView& v, const Layout& layout) {
    const PanelEntry& e = kPanels[i];
    PanelState& p = st.panels[static_cast<std::size_t>(i)];
    const Rect& r = layout.panels[static_cast<std::size_t>(i)];
    const bool moving = p.held && ImGui::IsMouseDragging(ImGuiMouseButton_Left);
    if (moving) p.floating = true;
    if (layout.redocked[static_cast<std::size_t>(i)] && !moving) p.floating = false;
    if (!moving) ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0), ImGuiCond_Always);
    const float height = p.floating ? std::min(p.wanted_height > 0 ? p.wanted_height : r.height(),
                                               layout.floating_area.height())
                                    : r.height();
    ImGui::SetNextWindowSize(ImVec2(r.width(), std::max(height, ImGui::GetFrameHeight())),
                             ImGuiCond_Always);
    ImGui::SetNextWindowCollapsed(p.collapsed, ImGuiCond_Always);
    ImGuiWindowFlags flags = ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings;
    // A transparent background is not drawn at all (the border still is).
    if (st.panels_prefilled) ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(0, 0, 0, 0));
    const bool open = ImGui::Begin(e.spec.name, nullptr, flags);
    if (st.panels_prefilled) ImGui::PopStyleColor();
    p.collapsed = ImGui::IsWindowCollapsed();
    // Hovered over the windows above it and not behind a popup: a press here is this panel's.
    p.hovered = ImGui::IsWindowHovered(ImGuiHoveredFlags_RootAndChildWindows);
    wd::audit_window(e.spec.name);
    audit_title(e.spec.name);
    layout_menu(st);
    if (open) {
        e.draw(st, v);
        p.wanted_height = ImGui::GetCursorPosY() - ImGui::GetStyle().ItemSpacing.y +
                          ImGui::GetStyle().WindowPadding.y;
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    p.rect = {pos.x, pos.y, pos.x + size.x, pos.y + size.y};
    ImGui::End();
}

}  // namespace

void ui_draw_overlay(const std::vector<OverlayRect>& rects, const std::vector<OverlayText>& texts) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    for (const auto& r : rects)
        dl->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), colour_of(r.colour));
    for (const auto& t : texts) dl->AddText(ImVec2(t.x, t.y), colour_of(t.colour), t.text.c_str());
}

bool ui_draw(UiState& st, const UiView& v) {
    UiAudit& audit = ui_audit();
    audit.text_count = audit.area_count = audit.window_count = 0;
    audit.overflow = false;
    audit.window = {};
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    if (!st.layout_ready || st.reset_layout) {
        layout_defaults(st, display);
        st.layout_ready = true;
        st.reset_layout = false;
    }
    PanelSpec specs[kPanelCount];
    const ImVec4 background = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    st.panels_prefilled = background.w >= 1.0f;
    for (int i = 0; i < kPanelCount; ++i)
        if (title_dragged(st.panels[static_cast<std::size_t>(i)])) st.panels_prefilled = false;
    st.panel_background = {background.x, background.y, background.z};
    for (int i = 0; i < kPanelCount; ++i) {
        specs[i] = kPanels[i].spec;
        st.panels[static_cast<std::size_t>(i)].shown = kPanels[i].shown(st);
        if (st.panels[static_cast<std::size_t>(i)].floating) st.panels_prefilled = false;
    }
    LayoutInput in;
    in.width = display.x;
    in.height = display.y;
    in.title_height = ImGui::GetFrameHeight();
    in.hint_height = ImGui::GetFrameHeight() + 2;
    in.content_aspect = v.content_aspect;
    Layout layout;
    layout_compute(in, specs, st.panels.data(), kPanelCount, layout);
    character_labels(v, layout.view);
    goal_marker(v, layout.view);
    for (int i = 0; i < kPanelCount; ++i)
        if (st.panels[static_cast<std::size_t>(i)].shown) panel_window(i, st, v, layout);
    hint_line(layout.hint);
    const float w = std::max(display.x, 1.0f), h = std::max(display.y, 1.0f);
    st.view_region = {layout.view.x0 / w, layout.view.y0 / h, layout.view.x1 / w,
                      layout.view.y1 / h};
    return ImGui::GetIO().WantCaptureMouse;
}

}  // namespace tdbn::viewer
