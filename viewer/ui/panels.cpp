#include "ui/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace tdbn::viewer {
namespace {

ImU32 colour_of(const std::array<float, 3>& c, float a = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], a)); }

// One channel plot with axes, labels, command markers and a series per character.
void channel_plot(const UiView& v, int channel, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const bool roomy = height >= 56;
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
    for (int m = 0; m < v.marker_count; ++m) dl->AddLine(ImVec2(X(v.markers[m]), a.y), ImVec2(X(v.markers[m]), b.y), IM_COL32(200, 80, 40, 200));
    char buf[64];
    if (roomy) {  // room for the axis limits at the top and bottom of the axis
        std::snprintf(buf, sizeof buf, "%.1f", hi);
        dl->AddText(ImVec2(p0.x, a.y - 2), IM_COL32(60, 60, 60, 255), buf);
        std::snprintf(buf, sizeof buf, "%.1f", lo);
        dl->AddText(ImVec2(p0.x, b.y - 12), IM_COL32(60, 60, 60, 255), buf);
        std::snprintf(buf, sizeof buf, "%s (deg)", v.channel_names[channel]);
    } else {
        std::snprintf(buf, sizeof buf, "%s (deg, %.0f to %.0f)", v.channel_names[channel], lo, hi);
    }
    dl->AddText(ImVec2(a.x + 2, p0.y), IM_COL32(20, 20, 20, 255), buf);
    if (roomy) dl->AddText(ImVec2(b.x - 70, b.y + 1), IM_COL32(90, 90, 90, 255), "last 300 steps");
    // One polyline per series (integer width: ImGui's cheap textured anti-aliasing). A point
    // every other step when the plot is narrower than two pixels a step: software GL pays for
    // every line segment, and the line looks the same.
    static std::array<ImVec2, kPlotSteps> points;
    const int stride = (b.x - a.x) < 2.0f * kPlotSteps ? 2 : 1;
    for (int s = 0; s < v.series; ++s) {
        int n = 0;
        for (int k = kPlotSteps - 1; k >= std::max(first, 0); k -= stride) points[static_cast<std::size_t>(n++)] = ImVec2(X(k), Y(v.values[s][channel][k]));
        if (n > 1) dl->AddPolyline(points.data(), n, colour_of(v.colours[s]), ImDrawFlags_None, 1.0f);
    }
    ImGui::Dummy(ImVec2(width, height));
}

// Distinct colours of the gaits in the timeline (gait 0 leaves the strip white).
ImU32 gait_colour(int g) {
    static constexpr ImU32 kColours[] = {IM_COL32(255, 255, 255, 255), IM_COL32(235, 150, 80, 255), IM_COL32(110, 170, 230, 255),
                                         IM_COL32(140, 200, 120, 255), IM_COL32(200, 140, 210, 255), IM_COL32(230, 210, 100, 255)};
    return kColours[g % 6 == 0 && g > 0 ? 1 + (g / 6) % 5 : g % 6];
}

// The command over the plotted steps: a strip stacking each gait's weight from the bottom (the
// first gait white, so with two gaits it reads walk at the bottom, run at the top), with the
// starts of command changes marked, as on the channel plots.
void command_timeline(const UiView& v, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 a(p0.x + 30, p0.y), b(p0.x + width, p0.y + height);
    dl->AddRectFilled(a, b, IM_COL32(255, 255, 255, 255));
    const int first = kPlotSteps - v.valid_steps, gaits = static_cast<int>(v.gaits.size());
    const auto X = [&](int k) { return a.x + (b.x - a.x) * static_cast<float>(k) / (kPlotSteps - 1); };
    // One rectangle per run of equal commands and gait (axis-aligned rectangles are not anti-aliased, so no seams).
    for (int k = std::max(first, 0); k < kPlotSteps;) {
        int end = k + 1;
        while (end < kPlotSteps && v.commands[end] == v.commands[k]) ++end;
        float below = v.commands[k][0];
        for (int g = 1; g < gaits; ++g) {
            const float w = v.commands[k][static_cast<std::size_t>(g)];
            if (w > 0)
                dl->AddRectFilled(ImVec2(X(k), b.y - (b.y - a.y) * (below + w)), ImVec2(X(std::min(end, kPlotSteps - 1)), b.y - (b.y - a.y) * below),
                                  gait_colour(g));
            below += w;
        }
        k = end;
    }
    for (int m = 0; m < v.marker_count; ++m) dl->AddLine(ImVec2(X(v.markers[m]), a.y), ImVec2(X(v.markers[m]), b.y), IM_COL32(200, 80, 40, 255));
    dl->AddRect(a, b, IM_COL32(120, 120, 120, 255));
    if (gaits >= 2) {
        dl->AddText(ImVec2(p0.x, a.y - 2), IM_COL32(60, 60, 60, 255), v.gaits.back().c_str());
        dl->AddText(ImVec2(p0.x, b.y - 12), IM_COL32(60, 60, 60, 255), v.gaits.front().c_str());
    }
    ImGui::Dummy(ImVec2(width, height));
}

// A small line chart of one per-epoch curve (log scale when it spans more than a decade).
void curve_plot(const char* title, const std::vector<float>& values, std::array<float, 3> colour, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 a(p0.x + 4, p0.y + 14), b(p0.x + width - 4, p0.y + height - 2);
    dl->AddRectFilled(a, b, IM_COL32(255, 255, 255, 255));
    dl->AddRect(a, b, IM_COL32(120, 120, 120, 255));
    char buf[96];
    if (values.size() >= 2) {
        float lo = values[0], hi = values[0];
        for (float v : values) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        const bool log_scale = lo > 0 && hi / lo > 10;
        const auto f = [&](float v) { return log_scale ? std::log10(v) : v; };
        const float flo = f(lo), fhi = f(hi) > f(lo) ? f(hi) : f(lo) + 1;
        ImVec2 prev;
        for (std::size_t k = 0; k < values.size(); ++k) {
            const ImVec2 q(a.x + (b.x - a.x) * static_cast<float>(k) / static_cast<float>(values.size() - 1),
                           b.y - (b.y - a.y) * (f(values[k]) - flo) / (fhi - flo));
            if (k > 0) dl->AddLine(prev, q, colour_of(colour), 1.0f);
            prev = q;
        }
        std::snprintf(buf, sizeof buf, "%s: %.4g (epoch %zu)%s", title, static_cast<double>(values.back()), values.size(), log_scale ? ", log" : "");
    } else {
        std::snprintf(buf, sizeof buf, "%s", title);
    }
    dl->AddText(ImVec2(p0.x + 4, p0.y), IM_COL32(20, 20, 20, 255), buf);
    ImGui::Dummy(ImVec2(width, height));
}

}  // namespace

void ui_draw_overlay(const std::vector<OverlayRect>& rects, const std::vector<OverlayText>& texts) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    for (const auto& r : rects) dl->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), colour_of(r.colour));
    for (const auto& t : texts) dl->AddText(ImVec2(t.x, t.y), colour_of(t.colour), t.text.c_str());
}

namespace {

// "walk", or "walk 0.25 + run 0.75", into `buf` (no allocation).
void command_text(const UiView& v, char* buf, std::size_t size) {
    buf[0] = '\0';
    std::size_t used = 0;
    for (std::size_t g = 0; g < v.gaits.size() && used < size; ++g) {
        const double w = v.command.weight[g];
        if (w <= 0) continue;
        if (w >= 1) {
            std::snprintf(buf, size, "%s", v.gaits[g].c_str());
            return;
        }
        used += static_cast<std::size_t>(std::snprintf(buf + used, size - used, "%s%s %.2f", used ? " + " : "", v.gaits[g].c_str(), w));
    }
}

// Gait buttons (W and R for walk and run, 1-9 by position), the blend, the command in force,
// the recognised gait of each character, the timeline and the clock.
void gait_panel(UiState& st, const UiView& v, bool compact) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(compact ? 230.0f : 300.0f, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Gait");
    const int gaits = static_cast<int>(v.gaits.size());
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const int per_row = std::min(gaits, 3);
    const float button = (ImGui::GetContentRegionAvail().x - spacing * static_cast<float>(per_row - 1)) / static_cast<float>(std::max(per_row, 1));
    char label[64];
    for (int g = 0; g < gaits; ++g) {
        const std::string& name = v.gaits[static_cast<std::size_t>(g)];
        const char* key = name == "walk" ? "W, " : name == "run" ? "R, " : "";
        if (g < 9) std::snprintf(label, sizeof label, "%s (%s%d)", name.c_str(), key, g + 1);
        else std::snprintf(label, sizeof label, "%s", name.c_str());
        if (g % per_row != 0) ImGui::SameLine();
        if (ImGui::Button(label, ImVec2(button, 0))) st.command_target = GaitCommand::single(g);
    }
    if (gaits == 2) {
        // One slider between the two gaits: the weight of the second.
        float w = static_cast<float>(st.command_target.weight[1]);
        std::snprintf(label, sizeof label, "%s - %s", v.gaits[0].c_str(), v.gaits[1].c_str());
        if (ImGui::SliderFloat(label, &w, 0.0f, 1.0f, "%.2f")) {
            st.command_target.weight[0] = 1.0 - w;
            st.command_target.weight[1] = w;
        }
    } else {
        // A weight per gait, renormalised when one changes.
        for (int g = 0; g < gaits; ++g) {
            float w = static_cast<float>(st.command_target.weight[static_cast<std::size_t>(g)]);
            if (!ImGui::SliderFloat(v.gaits[static_cast<std::size_t>(g)].c_str(), &w, 0.0f, 1.0f, "%.2f")) continue;
            double rest = 0;
            for (int k = 0; k < gaits; ++k)
                if (k != g) rest += st.command_target.weight[static_cast<std::size_t>(k)];
            for (int k = 0; k < gaits; ++k) {
                double& wk = st.command_target.weight[static_cast<std::size_t>(k)];
                wk = k == g ? w : rest > 0 ? wk * (1.0 - w) / rest : (1.0 - w) / (gaits - 1);
            }
        }
    }
    char text[160];
    command_text(v, text, sizeof text);
    ImGui::Text("command: %s", text);
    ImGui::TextUnformatted("recognised:");
    for (int s = 0; s < v.series; ++s) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(v.colours[s][0], v.colours[s][1], v.colours[s][2], 1), "%s", v.recognised[s] ? v.recognised[s] : "-");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s; gait recogniser %s", v.labels[s].c_str(), v.recogniser_source[s] ? v.recogniser_source[s] : "");
    }
    if (std::any_of(v.ground_speed.begin(), v.ground_speed.begin() + v.series, [](float f) { return f >= 0; })) {
        ImGui::TextUnformatted("speed:");
        for (int s = 0; s < v.series; ++s) {
            ImGui::SameLine();
            const float f = v.ground_speed[static_cast<std::size_t>(s)];
            const ImVec4 c(v.colours[s][0], v.colours[s][1], v.colours[s][2], 1);
            if (f < 0) ImGui::TextColored(c, "in place");
            else ImGui::TextColored(c, "%.2f m/s", f);
        }
    }
    ImGui::Text("step %d at %.0f Hz", v.step, v.step_rate);
    command_timeline(v, ImGui::GetContentRegionAvail().x, 28);
    ImGui::Separator();
    ImGui::Checkbox("pause (space)", &st.paused);
    ImGui::SameLine();
    if (ImGui::Button("step (.)")) st.step_once = true;
    ImGui::SliderFloat("speed", &st.speed, 0.1f, 4.0f, "%.1fx", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderInt("scrub", &st.scrub, 0, 1000, st.scrub == 0 ? "live" : "%d steps back");
    ImGui::End();
}

// Character labels over their heads.
void character_labels(const UiView& v) {
    ImDrawList* fg = ImGui::GetBackgroundDrawList();
    for (int s = 0; s < v.series; ++s) {
        const ImVec2 at(v.label_at[s][0], v.label_at[s][1]);
        const ImVec2 size = ImGui::CalcTextSize(v.labels[s].c_str());
        fg->AddRectFilled(ImVec2(at.x - size.x / 2 - 4, at.y - 2), ImVec2(at.x + size.x / 2 + 4, at.y + size.y + 2), colour_of(v.colours[s], 0.85f), 3.0f);
        fg->AddText(ImVec2(at.x - size.x / 2, at.y), IM_COL32(255, 255, 255, 255), v.labels[s].c_str());
    }
}

void model_panel(UiState& st, const UiView& v, bool compact) {
    ImGui::SetNextWindowPos(ImVec2(10, 262), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(compact, ImGuiCond_FirstUseEver);
    ImGui::Begin("Model", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    for (int i = 0; i < static_cast<int>(v.variant_names.size()); ++i) {
        ImGui::RadioButton(v.variant_names[static_cast<std::size_t>(i)].c_str(), &st.variant, i);
        if (i + 1 < static_cast<int>(v.variant_names.size())) ImGui::SameLine();
    }
    ImGui::Checkbox("side by side (all variants)", &st.side_by_side);
    ImGui::Checkbox("follow root", &st.follow_root);
    ImGui::SameLine();
    if (ImGui::Button("reset camera")) st.reset_camera = true;
    ImGui::Checkbox("plots", &st.show_plots);
    ImGui::SameLine();
    ImGui::Checkbox("joints", &st.show_joints);
    ImGui::SameLine();
    if (ImGui::Button("screenshot (F12)")) st.screenshot = true;
    for (int s = 0; s < v.series; ++s) {
        ImGui::ColorButton("##c", ImVec4(v.colours[s][0], v.colours[s][1], v.colours[s][2], 1), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
        ImGui::SameLine();
        ImGui::TextUnformatted(v.labels[s].c_str());
    }
    ImGui::SetNextItemWidth(180);
    ImGui::InputText("##model", st.model_path.data(), st.model_path.size());
    ImGui::SameLine();
    if (ImGui::Button("open")) st.open_model = true;
    ImGui::SameLine();
    if (ImGui::Button("save shown")) st.save_model = true;
    if (!v.message.empty()) ImGui::TextWrapped("%s", v.message.c_str());
    ImGui::End();
}

void training_panel(UiState& st, const UiView& v, bool compact) {
    ImGui::SetNextWindowPos(ImVec2(compact ? 10.0f : 320.0f, compact ? 290.0f : 10.0f), ImGuiCond_FirstUseEver);
    // (Training opens to the right of the Gait panel; Export sits under the Model panel.)
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(!st.show_training, ImGuiCond_FirstUseEver);
    ImGui::Begin("Training");
    ImGui::InputText("data", st.data_path.data(), st.data_path.size());
    const char* variants[] = {"original", "R", "S", "R+S"};
    ImGui::Combo("variant", &st.train_variant, variants, 4);
    ImGui::InputInt("seed", &st.train_seed);
    ImGui::InputInt("layer-1 epochs", &st.train_layer1_epochs, 10);
    ImGui::InputInt("layer-2 epochs", &st.train_layer2_epochs, 5);
    if (v.training_running) ImGui::BeginDisabled();
    if (ImGui::Button("train in the background")) st.start_training = true;
    if (v.training_running) ImGui::EndDisabled();
    ImGui::ProgressBar(static_cast<float>(v.training_fraction), ImVec2(-1, 0), v.training_stage.empty() ? "idle" : v.training_stage.c_str());
    const float cw = ImGui::GetContentRegionAvail().x;
    curve_plot("RBM reconstruction error", v.curve_rbm_recon, {0.18f, 0.45f, 0.75f}, cw, 70);
    curve_plot("RBM free energy", v.curve_rbm_free_energy, {0.55f, 0.38f, 0.72f}, cw, 70);
    curve_plot("temporal layer prediction error", v.curve_top_recon, {0.80f, 0.22f, 0.20f}, cw, 70);
    ImGui::End();
}

void export_panel(UiState& st, const UiView& v, bool compact) {
    ImGui::SetNextWindowPos(ImVec2(10.0f, compact ? 320.0f : 500.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    ImGui::Begin("Export");
    ImGui::InputText("folder", st.export_dir.data(), st.export_dir.size());
    ImGui::Checkbox("BVH", &st.export_bvh);
    ImGui::SameLine();
    ImGui::Checkbox("AMC", &st.export_amc);
    ImGui::SameLine();
    ImGui::Checkbox("CSV", &st.export_csv);
    if (ImGui::Button("export the recorded motion")) st.export_motion = true;
    ImGui::SameLine();
    ImGui::Text("%d steps", v.recorded_steps);
    ImGui::Checkbox("record PNG frames", &st.record_frames);
    if (st.record_frames) {
        ImGui::SameLine();
        ImGui::Text("%d frames", v.recorded_frames);
    }
    if (ImGui::Button("screenshot")) st.screenshot = true;
    ImGui::End();
}

void stats_panel(const UiView& v) {
    ImGui::SetNextWindowPos(ImVec2(10, ImGui::GetIO().DisplaySize.y - 70), ImGuiCond_FirstUseEver);
    ImGui::Begin("Stats", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("%.0f frames/s, frame %.2f ms", v.fps, v.frame_ms);
    ImGui::Text("model step %.1f us per character", v.step_us);
    ImGui::End();
}

void plots_panel(const UiView& v) {
    const ImGuiIO& io = ImGui::GetIO();
    const float width = std::clamp(io.DisplaySize.x * 0.36f, 220.0f, 460.0f);
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - width - 10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y - 20), ImGuiCond_FirstUseEver);
    ImGui::Begin("Plots: the 11 channels of Table 1");
    const float w = ImGui::GetContentRegionAvail().x;
    const float h = std::max(34.0f, (ImGui::GetContentRegionAvail().y - 8) / kPlotChannels - 4);
    for (int c = 0; c < kPlotChannels; ++c) channel_plot(v, c, w, h);
    ImGui::End();
}

}  // namespace

bool ui_draw(UiState& st, const UiView& v) {
    // Small displays (headless captures, small windows) get narrower panels.
    const bool compact = ImGui::GetIO().DisplaySize.x < 1000;
    gait_panel(st, v, compact);
    character_labels(v);
    model_panel(st, v, compact);
    training_panel(st, v, compact);
    export_panel(st, v, compact);
    stats_panel(v);
    clip_panel(st, v);
    if (st.show_plots) plots_panel(v);
    return ImGui::GetIO().WantCaptureMouse;
}

}  // namespace tdbn::viewer
