#pragma once
// Checks of a drawn viewer frame, from ImGui's draw data and the app's projected joints:
// panel rectangles, the characters' screen boxes, and text the panels drew outside the part of
// their window where it shows whole (ui/ui_audit.h).

#include <imgui.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "app/viewer_app.h"
#include "ui/ui_audit.h"

namespace ui_checks {

using tdbn::viewer::Rect;

struct NamedRect {
    std::string name;
    Rect rect;
};

// Every window drawn in the last frame (panels, the hint line), read from what reached the screen:
// each window's draw list in ImGui's draw data, its extent the union over its draw commands of
// the vertices drawn, cut to the command's clip rectangle. Child windows (inside their parent),
// tooltips, and the background and foreground lists (the overlay) are left out.
inline std::vector<NamedRect> drawn_windows() {
    std::vector<NamedRect> out;
    const ImDrawData* data = ImGui::GetDrawData();
    if (data == nullptr) return out;
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList& list = *data->CmdLists[l];
        const std::string name = list._OwnerName != nullptr ? list._OwnerName : "";
        if (name.find('/') != std::string::npos || name.rfind("##Tooltip", 0) == 0 ||
            name == "##Background" || name == "##Foreground" || name.rfind("Debug##", 0) == 0)
            continue;
        Rect box{1e9f, 1e9f, -1e9f, -1e9f};
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            if (cmd.UserCallback != nullptr || cmd.ElemCount == 0) continue;
            Rect drawn{1e9f, 1e9f, -1e9f, -1e9f};
            for (unsigned i = 0; i < cmd.ElemCount; ++i) {
                const ImDrawIdx index = list.IdxBuffer[static_cast<int>(cmd.IdxOffset + i)];
                const ImVec2 p = list.VtxBuffer[static_cast<int>(cmd.VtxOffset + index)].pos;
                drawn = {std::min(drawn.x0, p.x), std::min(drawn.y0, p.y), std::max(drawn.x1, p.x),
                         std::max(drawn.y1, p.y)};
            }
            drawn = {std::max(drawn.x0, cmd.ClipRect.x), std::max(drawn.y0, cmd.ClipRect.y),
                     std::min(drawn.x1, cmd.ClipRect.z), std::min(drawn.y1, cmd.ClipRect.w)};
            if (drawn.x1 <= drawn.x0 || drawn.y1 <= drawn.y0) continue;
            box = {std::min(box.x0, drawn.x0), std::min(box.y0, drawn.y0),
                   std::max(box.x1, drawn.x1), std::max(box.y1, drawn.y1)};
        }
        if (box.x1 > box.x0) out.push_back({name, box});
    }
    return out;
}

// The screen box of each shown character: its projected joints, grown by 6% of its height on
// every side (the body's volume around the joints, the head above its joint).
inline std::vector<NamedRect> character_boxes(const tdbn::viewer::ViewerApp& app, int width,
                                              int height) {
    std::vector<NamedRect> out;
    std::vector<glm::vec2> joints;
    for (int i = 0; i < app.character_count(); ++i) {
        if (!app.shown(i)) continue;
        app.joint_pixels(i, width, height, joints);
        Rect r{1e9f, 1e9f, -1e9f, -1e9f};
        for (const glm::vec2& p : joints)
            r = {std::min(r.x0, p.x), std::min(r.y0, p.y), std::max(r.x1, p.x),
                 std::max(r.y1, p.y)};
        const float pad = 0.06f * r.height();
        out.push_back({app.character(i).label(), {r.x0 - pad, r.y0 - pad, r.x1 + pad, r.y1 + pad}});
    }
    return out;
}

inline std::string describe(const Rect& r) {
    std::ostringstream s;
    s << "(" << r.x0 << ", " << r.y0 << ")-(" << r.x1 << ", " << r.y1 << ")";
    return s.str();
}

// Text the audit saw outside where it shows whole: beyond its window's content area across, or
// above or below it in a window that does not scroll. One line per piece.
inline std::vector<std::string> clipped_text(const tdbn::viewer::UiAudit& audit) {
    std::vector<std::string> out;
    for (int i = 0; i < audit.text_count; ++i) {
        const tdbn::viewer::UiTextRecord& t = audit.texts[static_cast<std::size_t>(i)];
        constexpr float kSlack = 0.5f;
        const bool across = t.rect.x0 < t.visible.x0 - kSlack || t.rect.x1 > t.visible.x1 + kSlack;
        const bool down =
            !t.scrolls && (t.rect.y0 < t.visible.y0 - kSlack || t.rect.y1 > t.visible.y1 + kSlack);
        if (across || down)
            out.push_back(std::string(t.window.data()) + ": '" + t.text.data() + "' at " +
                          describe(t.rect) + " outside " + describe(t.visible));
    }
    return out;
}

}  // namespace ui_checks
