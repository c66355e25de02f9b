// The Clip panel: open a captured clip, play, pause and scrub it, and read the model's analysis:
// the posterior of each gait at the playhead (a bar), over the whole clip (a timeline with the
// recognised gait, the switches and the playhead), and the novelty, the one-step prediction
// error of the ghost (a curve over the clip).
#include "ui/clip_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "ui/widgets.h"

namespace tdbn::viewer {
namespace {

namespace wd = widgets;

constexpr ImU32 kSwitchColour = IM_COL32(200, 40, 40, 255),
                kPlayheadColour = IM_COL32(20, 20, 20, 255);
constexpr ImU32 kFrameColour = IM_COL32(120, 120, 120, 255),
                kEmptyColour = IM_COL32(235, 235, 235, 255);

ImU32 gait_colour(const ClipView& v, int g) {
    const auto& c = v.gait_colours[static_cast<std::size_t>(g % kMaxGaits)];
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], 1.0f));
}

// Screen x of step s in a strip from x0 to x1 over the clip's steps.
float step_x(const ClipView& v, float x0, float x1, int s) {
    return x0 + (x1 - x0) * static_cast<float>(s) / static_cast<float>(std::max(v.steps - 1, 1));
}

// The posterior at the playhead: one bar, a segment per gait with its name and share where it fits.
void posterior_bar(const ClipView& v, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 a = ImGui::GetCursorScreenPos(), b(a.x + width, a.y + height);
    dl->AddRectFilled(a, b, kEmptyColour);
    if (v.gait >= 0) {
        float x = a.x;
        char buf[64];
        for (int g = 0; g < static_cast<int>(v.gaits.size()) && g < kMaxGaits; ++g) {
            const float share = v.posterior[static_cast<std::size_t>(g)], w = width * share;
            if (w <= 0) continue;
            dl->AddRectFilled(ImVec2(x, a.y), ImVec2(x + w, b.y), gait_colour(v, g));
            std::snprintf(buf, sizeof buf, "%s %.0f%%",
                          v.gaits[static_cast<std::size_t>(g)].c_str(), 100.0f * share);
            const ImVec2 size = ImGui::CalcTextSize(buf);
            if (size.x + 8 < w)
                dl->AddText(ImVec2(x + 4, a.y + (height - size.y) / 2),
                            IM_COL32(255, 255, 255, 255), buf);
            x += w;
        }
    } else {
        wd::canvas_text(dl, ImVec2(a.x + 4, a.y + (height - ImGui::GetFontSize()) / 2),
                        IM_COL32(90, 90, 90, 255), "no evidence yet (the model's history)",
                        b.x - 2);
    }
    dl->AddRect(a, b, kFrameColour);
    wd::audit_area("posterior bar", a, b);
    ImGui::Dummy(ImVec2(width, height));
}

// The posterior over the whole clip, each gait's share stacked from the bottom, a strip of the
// recognised gait under it, the switches (red) and the playhead (black) across both.
void posterior_timeline(const ClipView& v, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const float strip = 5;
    const ImVec2 a = p0, b(p0.x + width, p0.y + height - strip - 1);
    dl->AddRectFilled(a, ImVec2(b.x, p0.y + height), kEmptyColour);
    const int n = static_cast<int>(v.timeline.size()),
              gaits = std::min(static_cast<int>(v.gaits.size()), kMaxGaits);
    const auto X = [&](int s) { return step_x(v, a.x, b.x, s); };
    // A column per pixel at most: consecutive steps within one pixel share the first's column.
    for (int s = 0; s < n;) {
        int end = s + 1;
        while (end < n && X(end) - X(s) < 1.0f) ++end;
        const float x0 = X(s), x1 = std::max(X(std::min(end, n - 1)), x0 + 1.0f);
        float below = 0;
        for (int g = 0; g < gaits; ++g) {
            const float w = v.timeline[static_cast<std::size_t>(s)][static_cast<std::size_t>(g)];
            if (w > 0)
                dl->AddRectFilled(ImVec2(x0, b.y - (b.y - a.y) * (below + w)),
                                  ImVec2(x1, b.y - (b.y - a.y) * below), gait_colour(v, g));
            below += w;
        }
        if (const int r = v.recognised[static_cast<std::size_t>(s)]; r >= 0)
            dl->AddRectFilled(ImVec2(x0, p0.y + height - strip), ImVec2(x1, p0.y + height),
                              gait_colour(v, r));
        s = end;
    }
    for (int s : v.switches)
        dl->AddLine(ImVec2(X(s), a.y), ImVec2(X(s), p0.y + height), kSwitchColour, 1.0f);
    dl->AddLine(ImVec2(X(v.step), a.y - 2), ImVec2(X(v.step), p0.y + height + 2), kPlayheadColour,
                2.0f);
    dl->AddRect(a, ImVec2(b.x, p0.y + height), kFrameColour);
    wd::audit_area("posterior timeline", a, ImVec2(b.x, p0.y + height));
    ImGui::Dummy(ImVec2(width, height + 2));
}

// The novelty over the whole clip: the one-step prediction error per step, 0 at the bottom and
// the clip's largest at the top, with the switches and the playhead.
void novelty_plot(const ClipView& v, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 a = ImGui::GetCursorScreenPos(), b(a.x + width, a.y + height);
    dl->AddRectFilled(a, b, IM_COL32(255, 255, 255, 255));
    const int n = static_cast<int>(v.novelty.size());
    const float top = v.max_error > 0 ? v.max_error : 1.0f;
    const auto X = [&](int s) { return step_x(v, a.x, b.x, s); };
    const auto Y = [&](float e) {
        return b.y - 1 - (b.y - a.y - 2) * std::clamp(e / top, 0.0f, 1.0f);
    };
    // The largest error of the steps within each pixel column, as a vertical line from the floor.
    for (int s = 0; s < n;) {
        int end = s + 1;
        float peak = v.novelty[static_cast<std::size_t>(s)];
        while (end < n && X(end) - X(s) < 1.0f)
            peak = std::max(peak, v.novelty[static_cast<std::size_t>(end++)]);
        if (peak > 0)
            dl->AddRectFilled(ImVec2(X(s), Y(peak)),
                              ImVec2(std::max(X(std::min(end, n - 1)), X(s) + 1.0f), b.y - 1),
                              IM_COL32(150, 150, 150, 255));
        s = end;
    }
    dl->AddLine(ImVec2(a.x, Y(v.mean_error)), ImVec2(b.x, Y(v.mean_error)),
                IM_COL32(60, 60, 60, 160), 1.0f);
    for (int s : v.switches) dl->AddLine(ImVec2(X(s), a.y), ImVec2(X(s), b.y), kSwitchColour, 1.0f);
    dl->AddLine(ImVec2(X(v.step), a.y - 2), ImVec2(X(v.step), b.y + 2), kPlayheadColour, 2.0f);
    dl->AddRect(a, b, kFrameColour);
    wd::audit_area("novelty", a, b);
    ImGui::Dummy(ImVec2(width, height));
}

// The clip and skeleton fields and the buttons that open and close a clip.
void clip_files(ClipControls& c, const ClipView& v) {
    ImGui::PushItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x -
                                             ImGui::CalcTextSize("clip").x -
                                             ImGui::GetStyle().ItemInnerSpacing.x));
    ImGui::InputText("clip", c.clip_path.data(), c.clip_path.size());
    wd::audit_item("clip");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("an AMC file (with its ASF below) or a BVH file");
    ImGui::InputText("ASF", c.asf_path.data(), c.asf_path.size());
    wd::audit_item("ASF");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the clip's skeleton (empty: the model's); a BVH is read onto it");
    ImGui::PopItemWidth();
    if (wd::button("open clip")) c.open = true;
    if (v.loaded) {
        wd::flow(wd::button_width("close clip"));
        if (wd::button("close clip")) c.close = true;
    }
}

// Playback: play, the ghost, the clock and the scrub slider (its value in its label).
void clip_playback(ClipControls& c, const ClipView& v) {
    wd::checkbox("play", &c.playing);
    wd::flow(ImGui::GetFrameHeight() + ImGui::CalcTextSize("ghost").x +
             ImGui::GetStyle().ItemInnerSpacing.x);
    wd::checkbox("ghost", &c.show_ghost);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the model's one-step prediction of each step from the clip's steps before it, under "
            "the recognised gait");
    char label[64];
    std::snprintf(label, sizeof label, "%.2f s", v.time);
    wd::flow(ImGui::CalcTextSize(label).x);
    wd::text(label);
    std::snprintf(label, sizeof label, "step %d of %d###clipstep", v.step, v.steps);
    ImGui::PushItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x -
                                             ImGui::CalcTextSize("step 0000 of 0000").x -
                                             ImGui::GetStyle().ItemInnerSpacing.x));
    int step = v.step;
    if (ImGui::SliderInt(label, &step, 0, std::max(v.steps - 1, 0), "", ImGuiSliderFlags_NoInput))
        c.seek_step = step;
    wd::audit_item(label);
    ImGui::PopItemWidth();
}

// The model's analysis: the posterior now and over the clip, the recognised gait, the novelty.
void clip_analysis(const ClipView& v) {
    const float w = ImGui::GetContentRegionAvail().x;
    wd::textf("posterior of the gaits by %s", v.model_label.c_str());
    if (v.latency_steps > 0)
        wd::textf_coloured(ImVec4(0.6f, 0.3f, 0.0f, 1.0f),
                           "trails the clip by %d steps (%.2f s), the rollout", v.latency_steps,
                           v.latency_steps / v.step_rate);
    else
        wd::text("at the playhead, from the clip up to it (no lag)");
    posterior_bar(v, w, 20);
    posterior_timeline(v, w, 30);
    for (int g = 0; g < static_cast<int>(v.gaits.size()) && g < kMaxGaits; ++g) {
        const std::string& name = v.gaits[static_cast<std::size_t>(g)];
        if (g > 0) wd::flow(ImGui::CalcTextSize(name.c_str()).x);
        const auto& c = v.gait_colours[static_cast<std::size_t>(g)];
        wd::textf_coloured(ImVec4(c[0], c[1], c[2], 1.0f), "%s", name.c_str());
    }
    char text[160];
    int used = std::snprintf(text, sizeof text, "%zu switch%s", v.switches.size(),
                             v.switches.size() == 1 ? "" : "es");
    for (std::size_t k = 0; k < v.switches.size() && k < 6 && used < static_cast<int>(sizeof text);
         ++k)
        used += std::snprintf(text + used, sizeof text - static_cast<std::size_t>(used), "%s%d",
                              k ? ", " : " at step ", v.switches[k]);
    if (v.switches.size() > 6 && used < static_cast<int>(sizeof text))
        std::snprintf(text + used, sizeof text - static_cast<std::size_t>(used), ", ...");
    wd::flow(ImGui::CalcTextSize(text).x);
    wd::text(text);
    if (v.gait >= 0 && v.style >= 0 && static_cast<std::size_t>(v.style) < v.styles.size())
        wd::textf("recognised: %s + %s (style %.0f%%)",
                  v.gaits[static_cast<std::size_t>(v.gait)].c_str(),
                  v.styles[static_cast<std::size_t>(v.style)].c_str(),
                  100.0 * static_cast<double>(v.style_posterior));
    else if (v.gait >= 0)
        wd::textf("recognised: %s", v.gaits[static_cast<std::size_t>(v.gait)].c_str());
    else
        wd::text("recognised: - (the model's history)");
    if (v.learned_turn)
        wd::textf("turn (the model's input, from the clip): %+.0f deg/s",
                  static_cast<double>(v.turn_rate));
    wd::textf("novelty (prediction error) %.4f, clip mean %.4f", v.error, v.mean_error);
    novelty_plot(v, w, 26);
}

}  // namespace

void clip_panel(UiState& st, const UiView& view) {
    ClipControls& c = st.clip;
    const ClipView& v = view.clip;
    wd::status(view.status[kClipPanel]);
    if (!v.loaded) {
        clip_files(c, v);
        wd::text("plays it with the model's prediction and analysis");
        return;
    }
    wd::textf("%s: %d frames at %.0f fps, %.2f s", v.name.c_str(), v.frames, v.fps, v.duration);
    clip_playback(c, v);
    clip_analysis(v);
    const ImVec4 warning(0.70f, 0.35f, 0.0f, 1.0f);
    for (const std::string& w : v.warnings) wd::text(w.c_str(), &warning);
    const bool another = ImGui::TreeNode("another clip");
    wd::audit_item("another clip");
    if (another) {
        clip_files(c, v);
        ImGui::TreePop();
    }
}

}  // namespace tdbn::viewer
