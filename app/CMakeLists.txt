# The exit codes both programs share (app/ExitCodes.hpp).
add_library(jamscope_exit_codes INTERFACE)
target_include_directories(jamscope_exit_codes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(cli)
add_subdirectory(gui)
