jamscope_add_test(test_io test_io.cpp FileChecks.hpp Hdf5Editing.hpp)
# test_io builds malformed HDF5 files by hand.
target_include_directories(test_io PRIVATE ${HDF5_INCLUDE_DIRS})
jamscope_add_test(test_minimizer test_minimizer.cpp)
jamscope_add_test(test_linear_response test_linear_response.cpp)
jamscope_add_test(test_interaction test_interaction.cpp Fixtures.hpp)
set_target_properties(test_interaction PROPERTIES AUTOMOC ON)
jamscope_add_test(test_strain_derivatives test_strain_derivatives.cpp Fixtures.hpp)
set_target_properties(test_strain_derivatives PROPERTIES AUTOMOC ON)
jamscope_add_test(test_neighbors test_neighbors.cpp Fixtures.hpp)
set_target_properties(test_neighbors PROPERTIES AUTOMOC ON)
jamscope_add_test(test_crystal test_crystal.cpp Fixtures.hpp)
set_target_properties(test_crystal PROPERTIES AUTOMOC ON)
jamscope_add_test(test_protocols test_protocols.cpp ProtocolFixtures.hpp)
jamscope_add_test(test_events test_events.cpp ProtocolFixtures.hpp)
jamscope_add_test(test_trajectory test_trajectory.cpp FileChecks.hpp Hdf5Editing.hpp)
# test_trajectory checks the file's structure and builds malformed files with the HDF5 C API.
target_include_directories(test_trajectory PRIVATE ${HDF5_INCLUDE_DIRS})
jamscope_add_test(test_frame_history test_frame_history.cpp)
jamscope_add_test(test_session test_session.cpp)
jamscope_add_test(test_json test_json.cpp)
jamscope_add_test(test_atomic_file test_atomic_file.cpp)
jamscope_add_test(test_run_limits test_run_limits.cpp ProtocolFixtures.hpp)
jamscope_add_test(test_formats test_formats.cpp FileChecks.hpp ProtocolFixtures.hpp)
# test_formats edits trajectory files with the HDF5 C API.
target_include_directories(test_formats PRIVATE ${HDF5_INCLUDE_DIRS})
# test_vtk reads the .vtp exports back with VTK's own XML reader (core writes them without VTK).
jamscope_add_test(test_vtk test_vtk.cpp FileChecks.hpp ProtocolFixtures.hpp)
target_link_libraries(test_vtk PRIVATE VTK::IOXML VTK::CommonDataModel)
# test_lammps runs LAMMPS (the Debian package lammps, `lmp`) on the exported data file.
jamscope_add_test(test_lammps test_lammps.cpp FileChecks.hpp ProtocolFixtures.hpp)
jamscope_add_test(test_landscape test_landscape.cpp LandscapeFixtures.hpp Fixtures.hpp)
jamscope_add_test(test_landscape_file test_landscape_file.cpp LandscapeFixtures.hpp)
# test_landscape_file damages and forges files with the HDF5 C API.
target_include_directories(test_landscape_file PRIVATE ${HDF5_INCLUDE_DIRS})
jamscope_add_test(test_landscape_cli test_landscape_cli.cpp LandscapeFixtures.hpp)
add_dependencies(test_landscape_cli jamscope-cli)
jamscope_add_test(test_generation test_generation.cpp)
set_target_properties(test_generation PROPERTIES AUTOMOC ON)
# test_hostile_input reads the fuzz corpus's forged files (tests/fuzz/corpus).
jamscope_add_test(test_hostile_input test_hostile_input.cpp)
set_target_properties(test_hostile_input PROPERTIES AUTOMOC ON)
target_compile_definitions(test_hostile_input PRIVATE
  JAMSCOPE_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
