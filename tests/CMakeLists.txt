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

add_subdirectory(core)
add_subdirectory(app)
