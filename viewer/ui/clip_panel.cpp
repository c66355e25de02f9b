// The Clip panel: open a captured clip, play, pause and scrub it, and read the model's analysis:
// the posterior of each gait now (a bar), over the whole clip (a timeline with the switches and
// the playhead), the recognised gait and the one-step prediction error of the ghost.
#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "ui/panels.h"

namespace tdbn::viewer {
namespace {

// The gaits' colours, as the ghost's (app/clip_player.cpp).
ImU32 posterior_colour(int g) {
    static constexpr ImU32 kColours[] = {IM_COL32(46, 115, 191, 255), IM_COL32(230, 140, 26, 255), IM_COL32(51, 158, 64, 255),
                                         IM_COL32(140, 97, 184, 255)};
    return kColours[g % 4];
}

// The posterior at the current step: one bar, a segment per gait, with its name and share.
void posterior_bar(const ClipView& v, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 a = ImGui::GetCursorScreenPos(), b(a.x + width, a.y + height);
    dl->AddRectFilled(a, b, IM_COL32(235, 235, 235, 255));
    if (v.gait >= 0) {
        float x = a.x;
        char buf[64];
        for (int g = 0; g < static_cast<int>(v.gaits.size()); ++g) {
            const float w = width * v.posterior[static_cast<std::size_t>(g)];
            if (w <= 0) continue;
            dl->AddRectFilled(ImVec2(x, a.y), ImVec2(x + w, b.y), posterior_colour(g));
            std::snprintf(buf, sizeof buf, "%s %.0f%%", v.gaits[static_cast<std::size_t>(g)].c_str(), 100.0f * v.posterior[static_cast<std::size_t>(g)]);
            const ImVec2 size = ImGui::CalcTextSize(buf);
            if (size.x + 6 < w) dl->AddText(ImVec2(x + 4, a.y + (height - size.y) / 2), IM_COL32(255, 255, 255, 255), buf);
            x += w;
        }
    } else {
        dl->AddText(ImVec2(a.x + 4, a.y + 2), IM_COL32(90, 90, 90, 255), "no evidence yet (the model's history)");
    }
    dl->AddRect(a, b, IM_COL32(120, 120, 120, 255));
    ImGui::Dummy(ImVec2(width, height));
}

// The posterior over the whole clip, stacked from the bottom, with the switches and the playhead.
void posterior_timeline(const ClipView& v, float width, float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 a = ImGui::GetCursorScreenPos(), b(a.x + width, a.y + height);
    dl->AddRectFilled(a, b, IM_COL32(235, 235, 235, 255));
    const int n = static_cast<int>(v.timeline.size());
    const auto X = [&](int s) { return a.x + width * static_cast<float>(s) / static_cast<float>(std::max(n, 1)); };
    // A column per pixel at most: consecutive steps of one pixel share the first's column.
    for (int s = 0; s < n;) {
        int end = s + 1;
        while (end < n && X(end) - X(s) < 1.0f) ++end;
        float below = 0;
        for (int g = 0; g < static_cast<int>(v.gaits.size()); ++g) {
            const float w = v.timeline[static_cast<std::size_t>(s)][static_cast<std::size_t>(g)];
            if (w > 0) dl->AddRectFilled(ImVec2(X(s), b.y - height * (below + w)), ImVec2(X(end), b.y - height * below), posterior_colour(g));
            below += w;
        }
        s = end;
    }
    for (int s : v.switches) dl->AddLine(ImVec2(X(s), a.y), ImVec2(X(s), b.y), IM_COL32(200, 40, 40, 255), 1.0f);
    dl->AddLine(ImVec2(X(v.step), a.y - 2), ImVec2(X(v.step), b.y + 2), IM_COL32(20, 20, 20, 255), 2.0f);
    dl->AddRect(a, b, IM_COL32(120, 120, 120, 255));
    ImGui::Dummy(ImVec2(width, height));
}

}  // namespace

void clip_panel(UiState& st, const UiView& view) {
    ClipControls& c = st.clip;
    const ClipView& v = view.clip;
    const ImGuiIO& io = ImGui::GetIO();
    // Top middle, between the Gait panel and the plots; open when a clip was given at start.
    const float width = std::clamp(io.DisplaySize.x * 0.36f, 260.0f, 460.0f);
    ImGui::SetNextWindowPos(ImVec2(std::min(340.0f, io.DisplaySize.x * 0.27f), 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(width, 0), ImGuiCond_Always);  // its height fits what it shows
    ImGui::SetNextWindowCollapsed(c.clip_path[0] == '\0', ImGuiCond_FirstUseEver);
    ImGui::Begin("Clip: captured motion, as the model sees it");
    // The files: open at first, folded away once a clip plays.
    ImGui::SetNextItemOpen(!v.loaded, ImGuiCond_Appearing);
    if (ImGui::TreeNode(v.loaded ? "another clip" : "open a clip")) {
        ImGui::InputText("clip", c.clip_path.data(), c.clip_path.size());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("an AMC file (with its ASF below) or a BVH file");
        ImGui::InputText("ASF", c.asf_path.data(), c.asf_path.size());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("the clip's skeleton (empty: the model's); a BVH is read through it");
        if (ImGui::Button("open clip")) c.open = true;
        if (v.loaded) {
            ImGui::SameLine();
            if (ImGui::Button("close")) c.close = true;
        }
        ImGui::TreePop();
    }
    if (v.loaded) {
        ImGui::Text("%s: %d frames at %.0f fps, %.2f s", v.name.c_str(), v.frames, v.fps, v.duration);
        ImGui::Checkbox("play", &c.playing);
        ImGui::SameLine();
        ImGui::Checkbox("ghost", &c.show_ghost);
        ImGui::SameLine();
        ImGui::Text("%.2f s", v.time);
        int step = v.step;
        if (ImGui::SliderInt("step", &step, 0, std::max(v.steps - 1, 0), "%d")) c.seek_step = step;
        ImGui::Text("posterior of the gaits by %s (?)", v.model_label.c_str());
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s.\nGhost: the model's one-step prediction under the recognised gait.", v.measure.c_str());
        posterior_bar(v, ImGui::GetContentRegionAvail().x, 20);
        posterior_timeline(v, ImGui::GetContentRegionAvail().x, 22);
        if (v.gait >= 0)
            ImGui::Text("recognised: %s; ghost's error %.4f (clip mean %.4f)", v.gaits[static_cast<std::size_t>(v.gait)].c_str(), v.error,
                        v.mean_error);
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.35f, 0.0f, 1.0f));
        for (const std::string& w : v.warnings) ImGui::TextWrapped("%s", w.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::End();
}

}  // namespace tdbn::viewer
