cmake_minimum_required(VERSION 3.20)
project(Jamscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_AUTOMOC ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra)

# Sanitizer and fuzzing builds (tests/run-all.sh): JAMSCOPE_SANITIZE is a -fsanitize list
# ("address,undefined" or "thread"); JAMSCOPE_FUZZ (clang) instruments everything for libFuzzer
# and adds the fuzz_NAME executables of tests/fuzz.
set(JAMSCOPE_SANITIZE "" CACHE STRING "-fsanitize= list for the whole build (empty: none)")
option(JAMSCOPE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(JAMSCOPE_SANITIZE)
  add_compile_options(-fsanitize=${JAMSCOPE_SANITIZE} -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${JAMSCOPE_SANITIZE})
endif()
if(JAMSCOPE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The whole dependency set is settled here, even where only later parts use it, so that CI installs
# it from the start (see DESIGN.md section 5 for the Debian 12 packages).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGLWidgets Concurrent Test Charts Svg)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel FiltersCore RenderingCore RenderingOpenGL2 RenderingAnnotation
  RenderingFreeType InteractionStyle IOXML)
find_package(benchmark QUIET)

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
