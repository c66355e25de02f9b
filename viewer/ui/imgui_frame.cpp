#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdint>
#include <cstring>

#include "ui/panels.h"

namespace tdbn::viewer {

void ui_create() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
    // A panel moves by its title bar only: a drag on its labels and text does nothing.
    ImGui::GetIO().ConfigWindowsMoveFromTitleBarOnly = true;
    ImGui::StyleColorsLight();
    ImGui::GetStyle().WindowRounding =
        0.0f;  // square: the renderer fills the panels' backgrounds as rectangles
    // Lines without anti-aliased fringes: the plots' 1-pixel lines look the same (their edges are
    // already crisp with the atlas sampled nearest), with fewer triangles for a software renderer.
    ImGui::GetStyle().AntiAliasedLines = false;
}
bool ui_gl_init() { return ImGui_ImplOpenGL3_Init("#version 330"); }
void ui_new_frame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
}
void ui_new_frame_headless(int width, int height, double dt) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = dt > 0 ? static_cast<float>(dt) : 1.0f / 60.0f;
    ui_new_frame();
}
void ui_render() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}
void ui_render_parts(void (*after)(bool plots, int vertices, void* context), void* context) {
    ImGui::Render();
    const ImDrawData* all = ImGui::GetDrawData();
    // A list belongs to the Plots panel when its window is "Plots" or one of its children.
    const auto plots = [](const ImDrawList* list) {
        const char* name = list->_OwnerName ? list->_OwnerName : "";
        return std::strncmp(name, "Plots", 5) == 0 && (name[5] == '\0' || name[5] == '/');
    };
    for (int begin = 0; begin < all->CmdListsCount;) {
        const bool is_plots = plots(all->CmdLists[begin]);
        ImDrawData part = *all;
        part.CmdLists = all->CmdLists + begin;
        part.CmdListsCount = 0;
        part.TotalVtxCount = part.TotalIdxCount = 0;
        for (; begin < all->CmdListsCount && plots(all->CmdLists[begin]) == is_plots; ++begin) {
            ++part.CmdListsCount;
            part.TotalVtxCount += all->CmdLists[begin]->VtxBuffer.Size;
            part.TotalIdxCount += all->CmdLists[begin]->IdxBuffer.Size;
        }
        ImGui_ImplOpenGL3_RenderDrawData(&part);
        after(is_plots, part.TotalVtxCount, context);
    }
}
unsigned ui_font_texture() {
    return static_cast<unsigned>(reinterpret_cast<std::intptr_t>(ImGui::GetIO().Fonts->TexID));
}
void ui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
void ui_destroy() { ImGui::DestroyContext(); }

}  // namespace tdbn::viewer
