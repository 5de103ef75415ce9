# Qt widgets (DESIGN.md section 3). VTK is embedded without its Qt modules (section 5).
add_library(jamscope_widgets STATIC
  PackingGeometry.cpp
  PackingView.cpp
  EventTable.cpp
  ModulusName.cpp
  AxisTicks.cpp
  PlotPanel.cpp
  StatusPanel.cpp
  Timeline.cpp
)
target_include_directories(jamscope_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(jamscope_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(jamscope_widgets PUBLIC jamscope_core Qt6::Widgets Qt6::OpenGLWidgets)
target_link_libraries(jamscope_widgets PUBLIC Qt6::Charts Qt6::Svg)
target_link_libraries(jamscope_widgets PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS jamscope_widgets MODULES ${VTK_LIBRARIES})
