#pragma once
// Checks of a drawn viewer frame, from ImGui's draw data, the panels' records (ui/ui_audit.h) and
// the app's projected joints: panel rectangles, the characters' screen boxes, and text the panels
// drew outside the part of their window where it shows whole.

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

// Every window drawn in the last frame (panels, the hint line): each window that has a draw list
// in ImGui's draw data, with the rectangle ImGui put it at as the panels recorded it (ui_audit:
// on screen or not). A window drawn without that record gets the extent of the vertices it drew
// (uncut, so a window off the screen still shows as such). Child windows (inside their parent),
// tooltips, and the background and foreground lists (the overlay) are left out.
inline std::vector<NamedRect> drawn_windows() {
    std::vector<NamedRect> out;
    const ImDrawData* data = ImGui::GetDrawData();
    if (data == nullptr) return out;
    const tdbn::viewer::UiAudit& audit = tdbn::viewer::ui_audit();
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList& list = *data->CmdLists[l];
        const std::string name = list._OwnerName != nullptr ? list._OwnerName : "";
        if (name.find('/') != std::string::npos || name.rfind("##Tooltip", 0) == 0 ||
            name == "##Background" || name == "##Foreground" || name.rfind("Debug##", 0) == 0)
            continue;
        bool recorded = false;
        for (int w = 0; w < audit.window_count && !recorded; ++w)
            if (name == audit.windows[static_cast<std::size_t>(w)].name.data()) {
                out.push_back({name, audit.windows[static_cast<std::size_t>(w)].rect});
                recorded = true;
            }
        if (recorded || list.VtxBuffer.Size == 0) continue;
        Rect box{1e9f, 1e9f, -1e9f, -1e9f};
        for (const ImDrawVert& v : list.VtxBuffer)
            box = {std::min(box.x0, v.pos.x), std::min(box.y0, v.pos.y), std::max(box.x1, v.pos.x),
                   std::max(box.y1, v.pos.y)};
        out.push_back({name, box});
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
