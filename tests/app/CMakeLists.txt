jamscope_add_test(test_cli test_cli.cpp CliFaults.hpp)
# forkpty (CliFaults.hpp) is in libutil before glibc 2.34.
target_link_libraries(test_cli PRIVATE jamscope_exit_codes util)
add_dependencies(test_cli jamscope-cli)
jamscope_add_test(test_strain_cli test_strain_cli.cpp CliFaults.hpp)
# forkpty (CliFaults.hpp) is in libutil before glibc 2.34.
target_link_libraries(test_strain_cli PRIVATE jamscope_exit_codes util)
target_compile_definitions(test_strain_cli PRIVATE
  JAMSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(test_strain_cli jamscope-cli)
jamscope_add_test(test_worker test_worker.cpp)
target_link_libraries(test_worker PRIVATE jamscope_engine_thread)
if(TARGET jamscope_window)
  jamscope_add_test(test_mainwindow test_mainwindow.cpp)
  target_link_libraries(test_mainwindow PRIVATE jamscope_window)
endif()
if(TARGET jamscope)
  jamscope_add_test(test_headless test_headless.cpp)
  target_compile_definitions(test_headless PRIVATE JAMSCOPE_APP="$<TARGET_FILE:jamscope>")
  target_link_libraries(test_headless PRIVATE Qt6::Gui)
  add_dependencies(test_headless jamscope)
endif()
jamscope_add_test(test_render_cli test_render_cli.cpp CliFaults.hpp ../common/ImageDifference.hpp)
# forkpty (CliFaults.hpp) is in libutil before glibc 2.34.
target_link_libraries(test_render_cli PRIVATE jamscope_exit_codes util Qt6::Gui)
target_compile_definitions(test_render_cli PRIVATE
  JAMSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  JAMSCOPE_BASELINES="${PROJECT_SOURCE_DIR}/tests/baselines")
add_dependencies(test_render_cli jamscope-cli)
if(TARGET jamscope_window)
  jamscope_add_test(test_app_export test_app_export.cpp ../common/ImageDifference.hpp)
  target_link_libraries(test_app_export PRIVATE jamscope_window)
  add_dependencies(test_app_export jamscope-cli)
endif()
