# Qt Test executables, one per concern, run by ctest. Test data lives in tests/data.
function(jamscope_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE jamscope_core Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    JAMSCOPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    JAMSCOPE_CLI="$<TARGET_FILE_DIR:${name}>/jamscope-cli")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endfunction()

# GUI and rendering tests: Qt Test executables linking the widgets. They need an X display (CI runs
# `xvfb-run -a ctest`); reference images live in tests/baselines.
if(NOT COMMAND jamscope_add_gui_test)
  function(jamscope_add_gui_test name)
    add_executable(${name} ${ARGN})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE jamscope_widgets Qt6::Test)
    target_compile_definitions(${name} PRIVATE
      JAMSCOPE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
      JAMSCOPE_BASELINES="${PROJECT_SOURCE_DIR}/tests/baselines")
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS gui)
  endfunction()
endif()

add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(widgets)
add_subdirectory(fuzz)
