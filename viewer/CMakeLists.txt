# tdbn-viewer: a GLFW window or an OSMesa offscreen context (--headless), OpenGL 3.3 core
# through a run-time function table (no libGL link), Dear ImGui 1.86 from Debian (its GLFW
# backend prebuilt; its OpenGL3 backend compiled here from the source Debian ships, with our
# loader), GLM for camera maths.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG IMPORTED_TARGET libpng)
find_package(glm QUIET)
set(TDBN_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
if(NOT GLFW3_FOUND OR NOT IMGUI_FOUND OR NOT OSMESA_FOUND OR NOT LIBPNG_FOUND OR NOT glm_FOUND OR NOT EXISTS ${TDBN_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  message(WARNING "tdbn-viewer not built: needs libglfw3-dev, libimgui-dev, libosmesa6-dev, libpng-dev, libglm-dev (run scripts/setup.sh)")
  return()
endif()
find_package(Freetype REQUIRED)

# The ImGui OpenGL3 backend, with every gl* call going through render/gl_api.h.
add_library(tdbn_imgui_gl3 STATIC ${TDBN_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(tdbn_imgui_gl3 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} /usr/include/imgui/backends)
target_compile_definitions(tdbn_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(tdbn_imgui_gl3 PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/render/gl_api.h -w)
target_link_libraries(tdbn_imgui_gl3 PUBLIC PkgConfig::IMGUI)

# Everything but main() is a library, so tests drive the app and renderer headless.
file(GLOB TDBN_VIEWER_SOURCES CONFIGURE_DEPENDS app/*.cpp capture/*.cpp platform/*.cpp render/*.cpp ui/*.cpp)
add_library(tdbn_viewer STATIC ${TDBN_VIEWER_SOURCES})
target_include_directories(tdbn_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tdbn_viewer PUBLIC
  TDBN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets" TDBN_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(tdbn_viewer PUBLIC tdbn::lab tdbn_imgui_gl3 PkgConfig::GLFW3 PkgConfig::OSMESA PkgConfig::LIBPNG PkgConfig::IMGUI
                      PkgConfig::STB Freetype::Freetype glm::glm Threads::Threads)

tdbn_precompile_common_headers(tdbn_viewer)

add_executable(tdbn-viewer main.cpp)
target_link_libraries(tdbn-viewer PRIVATE tdbn_viewer CLI11::CLI11)
# The library's precompiled header (Eigen, nlohmann_json, the standard headers): main.cpp then
# parses CLI11 and the viewer's headers alone.
if(TDBN_PCH)
  target_precompile_headers(tdbn-viewer REUSE_FROM tdbn_viewer)
endif()
add_dependencies(apps tdbn-viewer)
