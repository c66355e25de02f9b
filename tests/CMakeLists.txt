# Tests: one doctest executable per engine module, registered with CTest.
find_package(doctest REQUIRED)

add_library(tdbn_test_main OBJECT test_main.cpp)
target_link_libraries(tdbn_test_main PUBLIC doctest::doctest tdbn_options)

function(tdbn_add_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:tdbn_test_main>)
  target_link_libraries(${name} PRIVATE tdbn::engine doctest::doctest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TDBN_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    TDBN_CMU_DIR_DEFAULT="${TDBN_CMU_DIR}"
    TDBN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

file(GLOB TDBN_TEST_CORE CONFIGURE_DEPENDS core/*.cpp)
file(GLOB TDBN_TEST_MOCAP CONFIGURE_DEPENDS mocap/*.cpp)
tdbn_add_test(test_core ${TDBN_TEST_CORE})
tdbn_add_test(test_mocap ${TDBN_TEST_MOCAP})

file(GLOB TDBN_TEST_MODELS CONFIGURE_DEPENDS models/test_*.cpp)
list(FILTER TDBN_TEST_MODELS EXCLUDE REGEX "test_reference_training")
tdbn_add_test(test_models ${TDBN_TEST_MODELS} support/allocation_counter.cpp)
# Full-size training on the reference split: a quality and reproducibility check, not a memory
# check, and ~10x slower under the sanitizers, so the sanitizer run leaves it out.
tdbn_add_test(test_reference_training models/test_reference_training.cpp)
set_tests_properties(test_reference_training PROPERTIES LABELS "slow;no-sanitizer")

# The engine must not depend on GL, GLFW or ImGui.
add_test(NAME engine_has_no_gl_includes
         COMMAND sh -c "! grep -rnE '#[[:space:]]*include[[:space:]]*[<\"](GL/|GLFW/|GLES|glad|imgui|osmesa|KHR/)' '${PROJECT_SOURCE_DIR}/engine'")

# The command-line tool on real and bad input.
add_test(NAME cli_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_smoke.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR})

# Any set of gaits, any data description.
file(GLOB TDBN_TEST_GAIT CONFIGURE_DEPENDS gait/*.cpp)
tdbn_add_test(test_gait ${TDBN_TEST_GAIT})
# Trains a full model on the reference schedule: Release pass only.
set_tests_properties(test_gait PROPERTIES LABELS "slow;no-sanitizer")
add_test(NAME data_description COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/data_description.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR})
set_tests_properties(data_description PROPERTIES LABELS "slow;no-sanitizer")

file(GLOB TDBN_TEST_METRICS CONFIGURE_DEPENDS metrics/*.cpp)
tdbn_add_test(test_metrics ${TDBN_TEST_METRICS})

# Gait analysis with the model itself (engine/analysis), and how its defaults were chosen
# (trains five models on the reference schedule: Release pass only).
file(GLOB TDBN_TEST_ANALYSIS CONFIGURE_DEPENDS analysis/*.cpp)
tdbn_add_test(test_analysis ${TDBN_TEST_ANALYSIS})
tdbn_add_test(test_analysis_selection analysis/selection/test_analysis_selection.cpp)
set_tests_properties(test_analysis_selection PROPERTIES LABELS "slow;no-sanitizer")
add_test(NAME analyze_bad_input COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/analyze_bad_input.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR})

# `tdbn experiment` end to end on a shortened schedule.
add_test(NAME experiment_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/experiment_smoke.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR})

# The viewer in a real window under Xvfb (software GL). Not under the sanitizers: the system GL
# driver's own allocations would be reported as leaks.
if(TARGET tdbn-viewer)
  add_test(NAME viewer_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_smoke.sh $<TARGET_FILE:tdbn-viewer>)
  set_tests_properties(viewer_smoke PROPERTIES LABELS "no-sanitizer" TIMEOUT 300)
  add_test(NAME headless_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/viewer/headless_smoke.sh $<TARGET_FILE:tdbn-viewer>)
endif()

# Headless (OSMesa) frame capture against golden images, joints in the image against FK, and no
# allocation in a running frame; it also runs under the sanitizers (scripts/test.sh suppresses
# the GL driver's own allocations with tests/lsan.supp). The panel tests train a full model, about
# 10x slower under ASan, so they run in the Release pass only.
if(TARGET tdbn_viewer)
  tdbn_add_test(test_frame_capture viewer/test_frame_capture.cpp support/allocation_counter.cpp)
  target_link_libraries(test_frame_capture PRIVATE tdbn_viewer)
  tdbn_add_test(test_viewer_panels viewer/test_viewer_panels.cpp)
  target_link_libraries(test_viewer_panels PRIVATE tdbn_viewer)
  set_tests_properties(test_viewer_panels PROPERTIES LABELS "no-sanitizer")
  tdbn_add_test(test_clip_player viewer/test_clip_player.cpp)
  target_link_libraries(test_clip_player PRIVATE tdbn_viewer)
endif()
