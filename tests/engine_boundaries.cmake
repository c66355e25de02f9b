# The engine's dependency boundaries (README: the engine depends on Eigen and nlohmann_json only;
# engine/models knows nothing of motion capture). Run by CTest as
#   cmake -DENGINE_DIR=<engine/> -DENGINE_LINKS=<a|b|...> -DBINARY=<a test linking only the engine>
#         -DREADELF=<readelf> -P engine_boundaries.cmake
# and fails, naming the file and line or the library, when
#   - an #include <...> in engine/ is not the C++ or POSIX library, Eigen or nlohmann_json, or names
#     a GL, EGL, GLFW, epoxy, glad, GLM, X11, OSMesa, ImGui or stb header;
#   - an #include "..." leaves engine/ (a relative path with "..", or a folder that is not an
#     engine module, such as a viewer header) or names a file that is not there;
#   - a file of engine/models reaches, through its includes, anything outside core/ and models/;
#   - a file of the runtime (core, mocap, features, models, gait, synthesis) reaches the lab
#     (metrics, analysis, evaluation);
#   - the engine target's link closure (ENGINE_LINKS, computed by tests/CMakeLists.txt) names a
#     GL, EGL, GLFW, epoxy, GLEW, X11, OSMesa or ImGui library;
#   - BINARY needs such a shared library (readelf -d).
cmake_minimum_required(VERSION 3.25)

set(modules core mocap features models gait synthesis metrics analysis evaluation)
list(JOIN modules ", " module_names)
set(gl_words "gl|glu|glx|glext|egl|eglext|opengl|gles[0-9]*|khr|glfw|glfw3|glad|glew|glut|epoxy|glm|x11|osmesa|imgui[a-z0-9_]*|stb[a-z0-9_]*")
set(problems "")

file(GLOB_RECURSE sources RELATIVE "${ENGINE_DIR}" "${ENGINE_DIR}/*")
list(FILTER sources INCLUDE REGEX "\\.(h|hpp|cpp|cc|inc)$")
list(LENGTH sources source_count)
if(source_count LESS 10)
  message(FATAL_ERROR "engine_boundaries: only ${source_count} sources under '${ENGINE_DIR}'")
endif()

# Quoted includes of each file, for the engine/models closure below: includes_<file> = targets.
foreach(src IN LISTS sources)
  file(STRINGS "${ENGINE_DIR}/${src}" lines)
  set(line_number 0)
  set(quoted "")
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]*)[>\"]")
      continue()
    endif()
    set(kind "${CMAKE_MATCH_1}")
    set(path "${CMAKE_MATCH_2}")
    string(TOLOWER "${path}" lower)
    if(kind STREQUAL "<")
      set(where "engine/${src}:${line_number}: #include <${path}>")
    else()
      set(where "engine/${src}:${line_number}: #include \"${path}\"")
    endif()
    if(kind STREQUAL "<")
      if(lower MATCHES "(^|/)(${gl_words})(/|\\.h|\\.hpp|$)")
        list(APPEND problems "${where}: a GL, windowing or UI header")
      elseif(NOT path MATCHES "^(Eigen/[A-Za-z]+|nlohmann/[a-z_]+\\.hpp|[a-z_]+|(sys/)?[a-z_]+\\.h)$")
        list(APPEND problems "${where}: not the C++ or POSIX library, Eigen or nlohmann_json")
      endif()
    else()
      string(REGEX MATCH "^[^/]*" first "${path}")
      if(path MATCHES "\\.\\.|^/")
        list(APPEND problems "${where}: a path leaving engine/")
      elseif(NOT first IN_LIST modules)
        list(APPEND problems "${where}: '${first}/' is not an engine module (${module_names})")
      elseif(NOT EXISTS "${ENGINE_DIR}/${path}")
        list(APPEND problems "${where}: no such file in engine/")
      else()
        list(APPEND quoted "${path}")
      endif()
    endif()
  endforeach()
  string(MAKE_C_IDENTIFIER "${src}" id)
  set(includes_${id} "${quoted}")
endforeach()

# Closures: every file of the modules matching `from` reaches, through its includes, only files of
# the modules matching `allowed`; each breach is a problem naming the include chain and `why`.
set(reached 0)
macro(check_closure from allowed why)
  set(queue "")
  foreach(src IN LISTS sources)
    if(src MATCHES "^(${from})/")
      list(APPEND queue "${src}|${src}")
    endif()
  endforeach()
  set(visited "")
  while(queue)
    list(POP_FRONT queue item)
    string(REPLACE "|" ";" parts "${item}")
    list(GET parts 0 file)
    list(GET parts 1 chain)
    if(file IN_LIST visited)
      continue()
    endif()
    list(APPEND visited "${file}")
    if(NOT file MATCHES "^(${allowed})/")
      list(APPEND problems "engine/${chain}: ${why}")
      continue()
    endif()
    string(MAKE_C_IDENTIFIER "${file}" id)
    foreach(next IN LISTS includes_${id})
      list(APPEND queue "${next}|${chain} -> ${next}")
    endforeach()
  endwhile()
  list(LENGTH visited count)
  math(EXPR reached "${reached} + ${count}")
endmacro()
# engine/models knows nothing of mocap or features.
check_closure("models" "core|models" "models must know nothing of mocap or features")
# The runtime library (core to synthesis) never reaches the lab (metrics, analysis, evaluation).
check_closure("core|mocap|features|models|gait|synthesis" "core|mocap|features|models|gait|synthesis"
              "the runtime (core, mocap, features, models, gait, synthesis) must not include the lab")

# The engine target's link closure.
string(REPLACE "|" ";" links "${ENGINE_LINKS}")
list(LENGTH links link_count)
if(link_count EQUAL 0)
  list(APPEND problems "no link closure given for the engine target (ENGINE_LINKS)")
endif()
foreach(lib IN LISTS links)
  string(TOLOWER "${lib}" lower)
  if(lower MATCHES "(^|[^a-z0-9])(lib)?(${gl_words})([^a-z0-9]|$)" OR lower MATCHES "^-l(${gl_words})$")
    list(APPEND problems "the engine target links '${lib}'")
  endif()
endforeach()

# What a test binary linking only the engine needs at run time.
execute_process(COMMAND "${READELF}" -d "${BINARY}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  list(APPEND problems "${READELF} -d ${BINARY} failed")
endif()
string(REGEX MATCHALL "Shared library: \\[[^ ]+\\]" needed "${dynamic}")
list(LENGTH needed needed_count)
if(needed_count EQUAL 0)
  list(APPEND problems "${BINARY}: no NEEDED entries found (not a dynamic executable?)")
endif()
foreach(entry IN LISTS needed)
  string(TOLOWER "${entry}" lower)
  if(lower MATCHES "\\[lib(${gl_words}|gldispatch|glx_[a-z]+|egl_[a-z]+)\\.so")
    list(APPEND problems "${BINARY} needs ${entry}")
  endif()
endforeach()

message(STATUS "engine_boundaries: ${source_count} files, closures visit ${reached} files, "
               "${link_count} link items (${ENGINE_LINKS}), ${needed_count} shared libraries needed")
if(problems)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "engine boundaries broken:\n  ${text}")
endif()
