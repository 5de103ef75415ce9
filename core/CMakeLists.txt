# The engine: no Qt here. The app, the command-line tool and the tests all link this library.
add_library(jamscope_core STATIC
  Box.cpp
  ContactChange.cpp
  ContactNetwork.cpp
  FireMinimizer.cpp
  Frame.cpp
  FrameHistory.cpp
  HexagonalCrystal.cpp
  Interaction.cpp
  JammingGenerator.cpp
  LinearResponse.cpp
  Measurement.cpp
  Minimizer.cpp
  NeighborList.cpp
  NewtonPolish.cpp
  Packing.cpp
  Precision.cpp
  Preset.cpp
  Protocol.cpp
  QuasistaticProtocol.cpp
  Session.cpp
  Strain.cpp
  StrainRun.cpp
  io/AtomicFile.cpp
  io/EventsFile.cpp
  io/ExtendedXyzFile.cpp
  io/FrameImage.cpp
  io/H5mdFile.cpp
  io/PackingFile.cpp
  io/ScratchFile.cpp
  io/TrajectoryFile.cpp
)
target_include_directories(jamscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_source_files_properties(Preset.cpp PROPERTIES
  COMPILE_DEFINITIONS JAMSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(jamscope_core PUBLIC Eigen3::Eigen)
# File formats (core/io): HDF5 stays private to the library except for linking.
target_include_directories(jamscope_core PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(jamscope_core PUBLIC ${HDF5_C_LIBRARIES})
set_source_files_properties(io/H5mdFile.cpp PROPERTIES
  COMPILE_DEFINITIONS JAMSCOPE_VERSION="${PROJECT_VERSION}")
