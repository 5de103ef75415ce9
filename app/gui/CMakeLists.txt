# The app's engine side (worker thread, session frames): a library so tests can drive it.
add_library(jamscope_engine_thread STATIC Engine.cpp EngineWorker.cpp)
target_include_directories(jamscope_engine_thread PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jamscope_engine_thread PUBLIC jamscope_core Qt6::Core)

# The desktop app. Its widgets (packing view, plots, tables) live in widgets/.
if(TARGET jamscope_widgets)
  add_library(jamscope_window STATIC ControlPanel.cpp DemoGuide.cpp ExportDialog.cpp ExportMenu.cpp
    HelpMenu.cpp Inspector.cpp MainWindow.cpp MovieJob.cpp NewPackingDialog.cpp)
  target_include_directories(jamscope_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(jamscope_window PUBLIC JAMSCOPE_VERSION="${PROJECT_VERSION}")
  target_link_libraries(jamscope_window PUBLIC jamscope_engine_thread jamscope_widgets Qt6::Widgets)
  # The display check talks to the X server through xcb (libxcb1-dev, which libvtk9-dev brings).
  find_package(X11 REQUIRED)
  add_executable(jamscope main.cpp DisplayCheck.cpp HeadlessRun.cpp)
  target_link_libraries(jamscope PRIVATE jamscope_window jamscope_exit_codes X11::xcb)
endif()
