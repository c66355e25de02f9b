# `tdbn`: the command-line tool (info, convert, train, generate, experiment).
file(GLOB TDBN_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(tdbn ${TDBN_CLI_SOURCES})
target_link_libraries(tdbn PRIVATE tdbn::engine CLI11::CLI11)
