#include "ui/widgets.h"

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "ui/ui_audit.h"

namespace tdbn::viewer {

UiAudit& ui_audit() {
    static UiAudit audit;
    return audit;
}

namespace widgets {
namespace {

const ImVec4 kErrorColour(0.78f, 0.08f, 0.08f, 1.0f), kNoticeColour(0.10f, 0.42f, 0.16f, 1.0f);

// The current window's content area (where text shows whole: across, its content region; down,
// its clip rectangle, below the title bar) and whether it scrolls.
Rect visible_rect(bool& scrolls) {
    scrolls = ImGui::GetScrollMaxY() > 0;  // the user can scroll to what is out of view
    const ImVec2 pos = ImGui::GetWindowPos(), lo = ImGui::GetWindowContentRegionMin(),
                 hi = ImGui::GetWindowContentRegionMax();
    const ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 clip_lo = dl->GetClipRectMin(), clip_hi = dl->GetClipRectMax();
    return {pos.x + lo.x, clip_lo.y, pos.x + hi.x, clip_hi.y};
}

void record_text(const char* text, const Rect& rect, const Rect* within = nullptr) {
    UiAudit& audit = ui_audit();
    if (!audit.enabled) return;
    if (audit.text_count >= static_cast<int>(audit.texts.size())) {
        audit.overflow = true;
        return;
    }
    UiTextRecord& r = audit.texts[static_cast<std::size_t>(audit.text_count++)];
    r.window = audit.window;
    std::snprintf(r.text.data(), r.text.size(), "%s", text);
    r.rect = rect;
    r.visible = visible_rect(r.scrolls);
    if (within) r.visible = *within, r.scrolls = false;
}

Rect last_item() {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    return {a.x, a.y, b.x, b.y};
}

void tooltip(const char* text) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

}  // namespace

const char* shorten(const char* label, float width, char* out, int size) {
    const char* hidden = std::strstr(label, "##");
    const char* end = hidden ? hidden : label + std::strlen(label);
    if (ImGui::CalcTextSize(label, end).x <= width || size < 8) {
        std::snprintf(out, static_cast<std::size_t>(size), "%s", label);
        return out;
    }
    // The longest prefix that leaves room for the dots (binary search on its length).
    const float dots = ImGui::CalcTextSize("...").x;
    int lo = 0, hi = static_cast<int>(end - label);
    while (lo < hi) {
        const int mid = (lo + hi + 1) / 2;
        if (ImGui::CalcTextSize(label, label + mid).x + dots <= width)
            lo = mid;
        else
            hi = mid - 1;
    }
    lo = std::min(lo, size - 5 - static_cast<int>(hidden ? std::strlen(hidden) : 0));
    std::snprintf(out, static_cast<std::size_t>(size), "%.*s...%s", std::max(lo, 0), label,
                  hidden ? hidden : "");
    return out;
}

void text(const char* text, const ImVec4* colour) {
    const float room = ImGui::GetContentRegionAvail().x;
    char buf[256];
    const bool cut = ImGui::CalcTextSize(text).x > room;
    const char* shown = cut ? shorten(text, room, buf, sizeof buf) : text;
    if (colour) ImGui::PushStyleColor(ImGuiCol_Text, *colour);
    ImGui::TextUnformatted(shown);
    if (colour) ImGui::PopStyleColor();
    if (cut && ImGui::IsItemHovered()) tooltip(text);
    record_text(text, last_item());
}

void textf(const char* format, ...) {
    char buf[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    text(buf);
}

void textf_coloured(const ImVec4& colour, const char* format, ...) {
    char buf[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    text(buf, &colour);
}

bool flow(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width > right) return false;
    ImGui::SameLine();
    return true;
}

float button_width(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

bool button(const char* label, const ImVec2& size) {
    const bool pressed = ImGui::Button(label, size);
    const Rect item = last_item();
    record_text(label, item);
    // The label, centred, with its padding, must fit inside the button.
    const float half = 0.5f * button_width(label), middle = 0.5f * (item.x0 + item.x1);
    record_text(label, {middle - half, item.y0, middle + half, item.y1}, &item);
    return pressed;
}

bool checkbox(const char* label, bool* value) {
    const bool changed = ImGui::Checkbox(label, value);
    record_text(label, last_item());
    return changed;
}

bool radio(const char* label, int* value, int button_value, const ImVec4* colour) {
    if (colour) ImGui::PushStyleColor(ImGuiCol_Text, *colour);
    const bool pressed = ImGui::RadioButton(label, value, button_value);
    if (colour) ImGui::PopStyleColor();
    record_text(label, last_item());
    return pressed;
}

void status(const StatusLine& line) {
    if (line.text.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, line.error ? kErrorColour : kNoticeColour);
    ImGui::PushTextWrapPos(0.0f);  // at the content area's right edge
    ImGui::TextUnformatted(line.text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
    record_text(line.text.c_str(), last_item());
}

void canvas_text(ImDrawList* list, ImVec2 at, ImU32 colour, const char* text, float max_x) {
    char buf[160];
    const char* shown = shorten(text, max_x - at.x, buf, sizeof buf);
    list->AddText(at, colour, shown);
    const ImVec2 size = ImGui::CalcTextSize(shown);
    record_text(text, {at.x, at.y, at.x + size.x, at.y + size.y});
}

void audit_window(const char* name) {
    UiAudit& audit = ui_audit();
    std::snprintf(audit.window.data(), audit.window.size(), "%s", name);
    if (!audit.enabled) return;
    if (audit.window_count >= static_cast<int>(audit.windows.size())) {
        audit.overflow = true;
        return;
    }
    UiWindowRecord& w = audit.windows[static_cast<std::size_t>(audit.window_count++)];
    std::snprintf(w.name.data(), w.name.size(), "%s", name);
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    w.rect = {pos.x, pos.y, pos.x + size.x, pos.y + size.y};
}

void audit_item(const char* text) { record_text(text, last_item()); }

void audit_framed_text(const char* text, float frame_width) {
    const Rect item = last_item();
    const float pad = ImGui::GetStyle().FramePadding.x;
    const Rect frame{item.x0, item.y0, item.x0 + frame_width, item.y1};
    record_text(text,
                {item.x0 + pad, item.y0, item.x0 + 2 * pad + ImGui::CalcTextSize(text).x, item.y1},
                &frame);
}

void audit_area(const char* name, ImVec2 a, ImVec2 b) {
    UiAudit& audit = ui_audit();
    if (!audit.enabled) return;
    if (audit.area_count >= static_cast<int>(audit.areas.size())) {
        audit.overflow = true;
        return;
    }
    UiAreaRecord& r = audit.areas[static_cast<std::size_t>(audit.area_count++)];
    std::snprintf(r.name.data(), r.name.size(), "%s", name);
    r.rect = {a.x, a.y, b.x, b.y};
}

}  // namespace widgets
}  // namespace tdbn::viewer
