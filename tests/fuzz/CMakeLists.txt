# Fuzz targets for every reader (FuzzTargets.hpp). fuzz_replay runs the committed corpus in every
# build (and in the sanitizer builds of tests/run-all.sh); with -DJAMSCOPE_FUZZ=ON and clang, each
# target is also a libFuzzer executable fuzz_NAME for longer runs (tests/fuzz/README.md).
add_library(jamscope_fuzz_targets STATIC FuzzTargets.cpp ${PROJECT_SOURCE_DIR}/app/cli/Arguments.cpp)
target_include_directories(jamscope_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/app/cli)
target_link_libraries(jamscope_fuzz_targets PUBLIC jamscope_core)
# The HDF5 targets check that the readers leave no HDF5 object open.
target_include_directories(jamscope_fuzz_targets PRIVATE ${HDF5_INCLUDE_DIRS})

add_executable(fuzz_replay FuzzReplay.cpp)
target_link_libraries(fuzz_replay PRIVATE jamscope_fuzz_targets)
set(JAMSCOPE_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
foreach(target xyz h5md trajectory lammps-data lammps-dump preset numbers)
  add_test(NAME fuzz_replay_${target}
    COMMAND fuzz_replay ${target} ${JAMSCOPE_FUZZ_CORPUS}/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
# The file readers' corpus through the command-line tool: exit 0, or 2 with one line.
foreach(target xyz h5md trajectory lammps-data lammps-dump)
  add_test(NAME fuzz_cli_${target}
    COMMAND fuzz_replay --cli $<TARGET_FILE:jamscope-cli> ${target}
      ${JAMSCOPE_FUZZ_CORPUS}/${target})
  set_tests_properties(fuzz_cli_${target} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
add_dependencies(fuzz_replay jamscope-cli)

# The HDF5 cases of the corpus are forged with the HDF5 C API (make-corpus.sh runs this).
add_executable(fuzz_make_corpus MakeCorpus.cpp)
target_include_directories(fuzz_make_corpus PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(fuzz_make_corpus PRIVATE ${HDF5_C_LIBRARIES})

if(JAMSCOPE_FUZZ)
  foreach(target xyz h5md trajectory lammps-data lammps-dump preset numbers)
    string(REPLACE "-" "_" exe fuzz_${target})
    add_executable(${exe} FuzzMain.cpp)
    target_compile_definitions(${exe} PRIVATE JAMSCOPE_FUZZ_TARGET="${target}")
    target_link_libraries(${exe} PRIVATE jamscope_fuzz_targets)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
