add_executable(jamscope-cli
  main.cpp
  Arguments.cpp
  ConvertCommand.cpp
  GenerateCommand.cpp
  LandscapeCommand.cpp
  LandscapeReport.cpp
  MeasureCommand.cpp
  MinimizeCommand.cpp
  StrainCommand.cpp
)
target_link_libraries(jamscope-cli PRIVATE jamscope_core)
