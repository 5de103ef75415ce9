add_executable(jamscope-cli
  main.cpp
  Arguments.cpp
  ConvertCommand.cpp
  GenerateCommand.cpp
  InputOptions.cpp
  LandscapeCommand.cpp
  LandscapeReport.cpp
  MeasureCommand.cpp
  MediaFormats.cpp
  MinimizeCommand.cpp
  MovieCommand.cpp
  OutputFiles.cpp
  PictureOptions.cpp
  Progress.cpp
  RenderCommand.cpp
  StrainCommand.cpp
)
# render and movie draw with Qt Gui's painters (jamscope_render, no VTK and no widgets); the other
# commands never start Qt, so they need no display.
target_link_libraries(jamscope-cli PRIVATE jamscope_core jamscope_render jamscope_exit_codes)
