add_executable(jamscope-cli
  main.cpp
  Arguments.cpp
  ConvertCommand.cpp
  GenerateCommand.cpp
  InputOptions.cpp
  LandscapeCommand.cpp
  LandscapeReport.cpp
  MeasureCommand.cpp
  MinimizeCommand.cpp
  OutputFiles.cpp
  Progress.cpp
  StrainCommand.cpp
)
target_link_libraries(jamscope-cli PRIVATE jamscope_core jamscope_exit_codes)
