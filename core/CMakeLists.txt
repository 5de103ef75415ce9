# The engine: no Qt here. The app, the command-line tool and the tests all link this library.
add_library(jamscope_core STATIC
  Box.cpp
  ContactNetwork.cpp
  HexagonalCrystal.cpp
  Interaction.cpp
  LinearResponse.cpp
  Measurement.cpp
  NeighborList.cpp
  Packing.cpp
  Precision.cpp
  Strain.cpp
)
target_include_directories(jamscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jamscope_core PUBLIC Eigen3::Eigen)
