# Tests: one doctest executable per engine module, registered with CTest.
find_package(doctest REQUIRED)

add_library(tdbn_test_main OBJECT test_main.cpp)
target_link_libraries(tdbn_test_main PUBLIC doctest::doctest tdbn_options)

# One precompiled header for every test executable (doctest, Eigen, nlohmann_json and the common
# standard headers), built once by an empty object library and reused: a test source then parses
# only its own code and the engine's headers. (test_main.cpp defines doctest's implementation
# macro before including it, so it is compiled without.)
if(TDBN_PCH)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/pch_host.cpp "// Builds the tests' precompiled header.\n")
  add_library(tdbn_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch_host.cpp)
  target_link_libraries(tdbn_test_pch PRIVATE tdbn::lab doctest::doctest)
  tdbn_precompile_common_headers(tdbn_test_pch <doctest/doctest.h>)
endif()

# A test executable linking `library` (tdbn::runtime for the runtime's modules, tdbn::lab for the
# lab's and the integration suites; the viewer's add tdbn_viewer).
function(tdbn_add_test_executable name library)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:tdbn_test_main>)
  target_link_libraries(${name} PRIVATE ${library} doctest::doctest)
  # A module's test sources compile as one translation unit (CMake's unity build): the headers
  # each of them includes are parsed once per executable instead of once per file.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  # Apart: the malloc wrappers (their own rules on allocation functions) and the X11 key taps
  # (Xlib's Window is not the viewer's).
  set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/viewer/x11_tap.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  if(TDBN_PCH)
    target_precompile_headers(${name} REUSE_FROM tdbn_test_pch)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TDBN_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    TDBN_CMU_DIR_DEFAULT="${TDBN_CMU_DIR}"
    TDBN_BANDAI_DIR_DEFAULT="${TDBN_BANDAI_DIR}"
    TDBN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

function(tdbn_add_test name library)
  tdbn_add_test_executable(${name} ${library} ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# One executable per engine module: tests/<module>/test_<header>.cpp (tests/README.md).
file(GLOB TDBN_TEST_CORE CONFIGURE_DEPENDS core/*.cpp)
tdbn_add_test(test_core tdbn::runtime ${TDBN_TEST_CORE})
file(GLOB TDBN_TEST_MOCAP CONFIGURE_DEPENDS mocap/*.cpp)
tdbn_add_test(test_mocap tdbn::runtime ${TDBN_TEST_MOCAP})
file(GLOB TDBN_TEST_FEATURES CONFIGURE_DEPENDS features/*.cpp)
tdbn_add_test(test_features tdbn::runtime ${TDBN_TEST_FEATURES})

file(GLOB TDBN_TEST_MODELS CONFIGURE_DEPENDS models/test_*.cpp)
list(FILTER TDBN_TEST_MODELS EXCLUDE REGEX "test_training_allocations")
tdbn_add_test(test_models tdbn::runtime ${TDBN_TEST_MODELS})
# No heap allocation inside a training epoch after the first, in its own process.
tdbn_add_test(test_training_allocations tdbn::runtime models/test_training_allocations.cpp)
tdbn_count_allocations(test_training_allocations)

# Configuration, labels, model files and training on small synthetic data, in both passes.
file(GLOB TDBN_TEST_GAIT CONFIGURE_DEPENDS gait/test_*.cpp)
list(FILTER TDBN_TEST_GAIT EXCLUDE REGEX "test_reference_training")
tdbn_add_test(test_gait tdbn::runtime ${TDBN_TEST_GAIT})

# Locomotion on the bundled models: travel, steering, 10,000 random steps, and a step that
# allocates nothing.
file(GLOB TDBN_TEST_SYNTHESIS CONFIGURE_DEPENDS synthesis/*.cpp)
tdbn_add_test(test_synthesis tdbn::runtime ${TDBN_TEST_SYNTHESIS})
tdbn_count_allocations(test_synthesis)

file(GLOB TDBN_TEST_METRICS CONFIGURE_DEPENDS metrics/*.cpp)
tdbn_add_test(test_metrics tdbn::lab ${TDBN_TEST_METRICS})
# Gait analysis with the model itself (engine/analysis).
file(GLOB TDBN_TEST_ANALYSIS CONFIGURE_DEPENDS analysis/*.cpp)
tdbn_add_test(test_analysis tdbn::lab ${TDBN_TEST_ANALYSIS})
file(GLOB TDBN_TEST_EVALUATION CONFIGURE_DEPENDS evaluation/*.cpp)
tdbn_add_test(test_evaluation tdbn::lab ${TDBN_TEST_EVALUATION})

# The runtime judged with the lab's measures (foot contact, the recogniser, the analysis): links
# both. tests/integration/training/ trains full models on synthetic data sets (about 10x slower
# under the sanitizers): Release pass only.
file(GLOB TDBN_TEST_INTEGRATION CONFIGURE_DEPENDS integration/test_*.cpp)
list(FILTER TDBN_TEST_INTEGRATION EXCLUDE REGEX "test_bandai_feet")
tdbn_add_test(test_integration tdbn::lab ${TDBN_TEST_INTEGRATION})

# Full-size training on the reference split: a quality and reproducibility check, not a memory
# check, and ~10x slower under the sanitizers, so the sanitizer build leaves it out (as it leaves
# out every test labelled no-sanitizer that has an executable of its own: not built, not run).
if(NOT TDBN_SANITIZE)
  tdbn_add_test(test_reference_training tdbn::runtime gait/test_reference_training.cpp)
  set_tests_properties(test_reference_training PROPERTIES LABELS "slow;no-sanitizer")
  # Models of two and three gaits, of styles and of a learned turn, trained on synthetic clips.
  file(GLOB TDBN_TEST_INTEGRATION_TRAINING CONFIGURE_DEPENDS integration/training/test_*.cpp)
  tdbn_add_test(test_integration_training tdbn::lab ${TDBN_TEST_INTEGRATION_TRAINING})
  set_tests_properties(test_integration_training PROPERTIES LABELS "slow;no-sanitizer")
  # Trains a Bandai Namco model (configs/bandai.json) and checks its feet against the floor.
  tdbn_add_test(test_bandai_feet tdbn::lab integration/test_bandai_feet.cpp)
  set_tests_properties(test_bandai_feet PROPERTIES LABELS "slow;no-sanitizer")
  # How the analysis defaults were chosen (trains five models on the reference schedule).
  tdbn_add_test(test_analysis_selection tdbn::lab analysis/selection/test_analysis_selection.cpp)
  set_tests_properties(test_analysis_selection PROPERTIES LABELS "slow;no-sanitizer")
endif()

# The engine depends on Eigen and nlohmann_json only, never on GL, GLFW or ImGui, by include or
# by link, and engine/models knows nothing of mocap or features; the runtime modules' tests include
# no lab header, and tests/models only core and models (engine_boundaries.cmake).
# The link closure of the engine target: every library and target it brings, transitively.
function(tdbn_link_closure target out)
  set(queue ${target})
  set(seen "")
  while(queue)
    list(POP_FRONT queue item)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
    if(item STREQUAL "" OR item IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${item}")
    if(TARGET ${item})
      get_target_property(type ${item} TYPE)
      foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
        if(property STREQUAL "LINK_LIBRARIES" AND type STREQUAL "INTERFACE_LIBRARY")
          continue()
        endif()
        get_target_property(more ${item} ${property})
        if(more)
          list(APPEND queue ${more})
        endif()
      endforeach()
    endif()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()
tdbn_link_closure(tdbn_lab TDBN_ENGINE_LINKS)
find_program(READELF readelf REQUIRED)
string(REPLACE ";" "|" TDBN_ENGINE_LINKS_ARG "${TDBN_ENGINE_LINKS}")
add_test(NAME engine_boundaries
         COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine "-DENGINE_LINKS=${TDBN_ENGINE_LINKS_ARG}"
                 -DBINARY=$<TARGET_FILE:test_core> -DREADELF=${READELF} -DTESTS_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_boundaries.cmake)

# The command-line tool on real and bad input; its generated files are compared with the engine's
# generation by check_generated_files. The shell tests read TDBN_CMU_DIR and TDBN_REQUIRE_DATA from
# the environment as the doctest ones do (test_support.h).
add_executable(check_generated_files cli/check_generated_files.cpp)
target_link_libraries(check_generated_files PRIVATE tdbn::runtime)
target_include_directories(check_generated_files PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME cli_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_smoke.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures
                                   ${TDBN_CMU_DIR} $<TARGET_FILE:check_generated_files>)

add_test(NAME data_description COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/data_description.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR})
set_tests_properties(data_description PROPERTIES LABELS "slow;no-sanitizer")
# A BVH rig from the command line alone: the Bandai Namco walk and run of one style, by glob.
add_test(NAME bandai_bvh COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/bandai_bvh.sh $<TARGET_FILE:tdbn>
                                ${PROJECT_SOURCE_DIR}/configs ${TDBN_BANDAI_DIR})
set_tests_properties(bandai_bvh PROPERTIES LABELS "slow;no-sanitizer")
# Gaits and styles by file name (--labels): the Bandai walk and run in two styles.
add_test(NAME bandai_styles COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/bandai_styles.sh
                                   $<TARGET_FILE:tdbn> ${TDBN_BANDAI_DIR})
set_tests_properties(bandai_styles PROPERTIES LABELS "slow;no-sanitizer")

add_test(NAME analyze_bad_input COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/analyze_bad_input.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR})

# `tdbn train`'s progress lines when stderr is not a terminal.
add_test(NAME progress_lines COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress_lines.sh $<TARGET_FILE:tdbn> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR})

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
  tdbn_add_test(test_frame_capture tdbn_viewer viewer/render/test_renderer.cpp
                viewer/app/test_frame.cpp)
  tdbn_count_allocations(test_frame_capture)
  if(NOT TDBN_SANITIZE)
    tdbn_add_test(test_viewer_panels tdbn_viewer viewer/ui/test_panels.cpp)
    set_tests_properties(test_viewer_panels PROPERTIES LABELS "no-sanitizer")
  endif()
  # The layout at three window sizes, the camera's bounds, exports, errors, the key queue, the
  # body's shapes and the contact sheet's titles, in both passes; the live training curves (a full training) in the Release pass only.
  tdbn_add_test_executable(test_viewer_layout tdbn_viewer viewer/ui/test_layout.cpp
                           viewer/render/test_body_mesh.cpp viewer/app/test_camera.cpp
                           viewer/platform/test_key_events.cpp viewer/app/test_live_analysis.cpp
                           viewer/app/test_contact_sheet.cpp)
  add_test(NAME test_viewer_layout COMMAND test_viewer_layout "--test-case-exclude=*training curves*")
  add_test(NAME test_viewer_layout_training COMMAND test_viewer_layout "--test-case=*training curves*")
  set_tests_properties(test_viewer_layout_training PROPERTIES LABELS "no-sanitizer")
  # The clip player: captured clips analysed by the bundled model, played headless with the
  # panels (the ghost, the posterior bar, the timeline, bad files); both passes.
  tdbn_add_test(test_clip_player tdbn_viewer viewer/app/test_clip_player.cpp)
  tdbn_count_allocations(test_clip_player)
endif()

# Keys through the platform's path in a real window under Xvfb: X events, GLFW's callback, the
# viewer and Dear ImGui. Not under the sanitizers (the system GL driver, as viewer_smoke).
find_package(PkgConfig QUIET)
pkg_check_modules(X11 IMPORTED_TARGET x11)
if(TARGET tdbn-viewer AND X11_FOUND AND NOT TDBN_SANITIZE)
  tdbn_add_test_executable(test_window_keys tdbn_viewer viewer/test_window_keys.cpp viewer/x11_tap.cpp)
  target_link_libraries(test_window_keys PRIVATE PkgConfig::X11)
  add_test(NAME test_window_keys COMMAND xvfb-run -a -s "-screen 0 1280x720x24 -noreset" $<TARGET_FILE:test_window_keys>)
  # One Xvfb at a time: xvfb-run -a can race for the same display number.
  set_tests_properties(test_window_keys PROPERTIES LABELS "no-sanitizer" RESOURCE_LOCK xvfb)
  if(TEST viewer_smoke)
    set_tests_properties(viewer_smoke PROPERTIES RESOURCE_LOCK xvfb)
  endif()
  # The viewer as a person uses it (issue 28's tour): a real window driven by xdotool.
  find_program(TDBN_XDOTOOL xdotool)
  if(TDBN_XDOTOOL)
    tdbn_add_test_executable(test_viewer_tour tdbn_viewer viewer/test_viewer_tour.cpp)
    add_test(NAME test_viewer_tour COMMAND xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:test_viewer_tour>)
    set_tests_properties(test_viewer_tour PROPERTIES LABELS "no-sanitizer" RESOURCE_LOCK xvfb TIMEOUT 300)
  else()
    message(WARNING "test_viewer_tour not built: needs xdotool (apt-get install xdotool)")
  endif()
endif()

# Hostile input and faults through both tools (issue 14), and corrupted model files through
# `tdbn generate` and the headless viewer: refused with exit status 1, a clear message, no output.
if(TARGET tdbn-viewer)
  set(TDBN_VIEWER_FOR_TESTS $<TARGET_FILE:tdbn-viewer>)
else()
  set(TDBN_VIEWER_FOR_TESTS "")
endif()
if(TDBN_SANITIZE)
  set(TDBN_SANITIZED 1)
else()
  set(TDBN_SANITIZED 0)
endif()
add_test(NAME hostile_input COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_input.sh $<TARGET_FILE:tdbn> "${TDBN_VIEWER_FOR_TESTS}"
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${TDBN_CMU_DIR} ${TDBN_SANITIZED})
set_tests_properties(hostile_input PROPERTIES TIMEOUT 300)
add_executable(corrupt_models models/corrupt_models.cpp)
target_link_libraries(corrupt_models PRIVATE tdbn::runtime)
target_include_directories(corrupt_models PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME model_corruption COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/model_corruption.sh $<TARGET_FILE:tdbn> "${TDBN_VIEWER_FOR_TESTS}"
         $<TARGET_FILE:corrupt_models> ${PROJECT_SOURCE_DIR}/assets/models/original.tdbn ${TDBN_SANITIZED})
set_tests_properties(model_corruption PROPERTIES TIMEOUT 300)

# One format: every tracked C++ file as clang-format-14 formats it, no line over 100 characters
# (scripts/setup.sh installs clang-format-14); and the check itself refuses what it should.
find_program(TDBN_CLANG_FORMAT NAMES clang-format-14)
if(TDBN_CLANG_FORMAT)
  add_test(NAME format_check COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh
                                     ${TDBN_CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
  add_test(NAME format_check_catches
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format_catches.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh ${TDBN_CLANG_FORMAT})
  set_tests_properties(format_check format_check_catches PROPERTIES LABELS "no-sanitizer")
endif()

# The install into a temporary prefix, used from another folder; examples/embed built against it
# (tests/install/install.sh). Not under the sanitizers: the prefix's libraries would need their
# runtimes in every program built against them.
if(TARGET tdbn-viewer AND NOT TDBN_SANITIZE AND NOT TDBN_FUZZ)
  add_test(NAME install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/install.sh ${PROJECT_BINARY_DIR}
           ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER} ${TDBN_BUILD_PYTHON})
  set_tests_properties(install PROPERTIES LABELS "no-sanitizer" TIMEOUT 600)
endif()

# The Python module against the tool (tests/python, pytest from python3-pytest).
if(TARGET tdbn_python)
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES LABELS "no-sanitizer" TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:tdbn_python>;TDBN_CLI=$<TARGET_FILE:tdbn>;TDBN_SOURCE_DIR=${PROJECT_SOURCE_DIR};TDBN_CMU_DIR=${TDBN_CMU_DIR};TDBN_BANDAI_DIR=${TDBN_BANDAI_DIR}")
endif()

# The -j2 schedule: CTest starts the tests of highest COST first, and a fresh clone has no timings
# of its own (Testing/Temporary/CTestCostData.txt), so the long tests are given theirs (seconds on
# the 2-core machine, each pass its own: docs/performance.md). They start first and short tests end
# the run, instead of `install` (declared last, the longest) starting last and running alone.
# Arguments: pairs of a test and its COST in this pass; a test not in this pass is passed over.
function(tdbn_test_costs)
  while(ARGN)
    list(POP_FRONT ARGN test cost)
    if(TEST ${test})
      set_tests_properties(${test} PROPERTIES COST ${cost})
    endif()
  endwhile()
endfunction()
if(TDBN_SANITIZE)
  tdbn_test_costs(experiment_smoke 300 hostile_input 250 test_viewer_layout 170
                  test_frame_capture 100 test_clip_player 100 model_corruption 60 test_metrics 25
                  test_synthesis 25 headless_smoke 20 test_mocap 17 progress_lines 15)
else()
  tdbn_test_costs(install 300 test_analysis_selection 50 test_frame_capture 45 test_viewer_tour 40
                  hostile_input 35 test_viewer_layout 25 test_clip_player 23 test_viewer_panels 22
                  data_description 19 experiment_smoke 15 bandai_styles 14 test_integration_training 13
                  test_viewer_layout_training 13 viewer_smoke 11)
endif()
