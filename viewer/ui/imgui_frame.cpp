#include <imgui.h>

#include <backends/imgui_impl_opengl3.h>
#include "ui/panels.h"

namespace tdbn::viewer {

void ui_create() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
    ImGui::StyleColorsLight();
    ImGui::GetStyle().WindowRounding = 4.0f;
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
void ui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
void ui_destroy() { ImGui::DestroyContext(); }

}  // namespace tdbn::viewer
