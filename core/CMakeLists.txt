# The engine: no Qt here. The app, the command-line tool and the tests all link this library.
add_library(jamscope_core STATIC
  Precision.cpp
  generation/HexagonalCrystal.cpp
  generation/JammingGenerator.cpp
  io/AtomicFile.cpp
  io/CsvFile.cpp
  io/EventsFile.cpp
  io/ExtendedXyzFile.cpp
  io/ExtendedXyzTrajectory.cpp
  io/FileFormat.cpp
  io/FrameImage.cpp
  io/H5mdFile.cpp
  io/LammpsAtoms.cpp
  io/LammpsDataFile.cpp
  io/LammpsDumpFile.cpp
  io/ObservableFields.cpp
  io/LandscapeFile.cpp
  io/LandscapeFileCells.cpp
  io/LandscapeFileChanges.cpp
  io/LandscapeFileFamilies.cpp
  io/LandscapeFileGrid.cpp
  io/LandscapeFileLines.cpp
  io/LandscapeFileTables.cpp
  io/PackingFile.cpp
  io/PvdFile.cpp
  io/ScratchFile.cpp
  io/TextFile.cpp
  io/TrajectoryEvents.cpp
  io/TrajectoryFile.cpp
  io/VtpFile.cpp
  landscape/BoundaryLines.cpp
  landscape/Boundaries.cpp
  landscape/Column.cpp
  landscape/Families.cpp
  landscape/Landscape.cpp
  landscape/LandscapeAnalysis.cpp
  landscape/LandscapePreset.cpp
  landscape/LandscapeSpec.cpp
  landscape/ParallelFor.cpp
  landscape/Seam.cpp
  landscape/StrainSensitivity.cpp
  minimization/FireMinimizer.cpp
  minimization/LinearResponse.cpp
  minimization/Minimizer.cpp
  minimization/NewtonPolish.cpp
  minimization/ResponseCache.cpp
  observables/Measurement.cpp
  packing/Box.cpp
  packing/ContactNetwork.cpp
  packing/Interaction.cpp
  packing/NeighborList.cpp
  packing/Packing.cpp
  packing/Strain.cpp
  protocols/ContactChange.cpp
  protocols/Preset.cpp
  protocols/Protocol.cpp
  protocols/QuasistaticProtocol.cpp
  protocols/StrainRun.cpp
  session/Frame.cpp
  session/FrameHistory.cpp
  session/RunFrames.cpp
  session/Session.cpp
  session/StoredFrame.cpp
)
target_include_directories(jamscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_source_files_properties(protocols/Preset.cpp PROPERTIES
  COMPILE_DEFINITIONS JAMSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(jamscope_core PUBLIC Eigen3::Eigen)
# File formats (core/io): HDF5 stays private to the library except for linking.
target_include_directories(jamscope_core PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(jamscope_core PUBLIC ${HDF5_C_LIBRARIES})
set_source_files_properties(io/H5mdFile.cpp PROPERTIES
  COMPILE_DEFINITIONS JAMSCOPE_VERSION="${PROJECT_VERSION}")
