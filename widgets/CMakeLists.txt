# The scene of a packing (scene/, plain C++ over jamscope_core): render primitives built from a
# Frame, which every drawer shows (OVITO's data/vis split, STYLE.md).
add_library(jamscope_scene STATIC
  scene/PackingGeometry.cpp
  scene/DiskColors.cpp
  scene/PackingScene.cpp
  scene/ScenePicking.cpp
  scene/SceneView.cpp
)
target_include_directories(jamscope_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene)
target_link_libraries(jamscope_scene PUBLIC jamscope_core)

# QPainter drawers of the scene, the atomic image writers and the movie writer (render/; Qt Gui and
# Svg, no widgets and no VTK): PNG, SVG and PDF exports, MP4, GIF and PNG sequences through ffmpeg.
# jamscope-cli links it for render and movie.
add_library(jamscope_render STATIC
  AxisTicks.cpp
  ModulusName.cpp
  render/ColorBarPainter.cpp
  render/ImageExport.cpp
  render/LegendPainter.cpp
  render/MovieEncoder.cpp
  render/MovieFormat.cpp
  render/MovieOverlay.cpp
  render/MoviePlan.cpp
  render/MovieWriter.cpp
  render/PlotsPainter.cpp
  render/ScenePainter.cpp
)
target_include_directories(jamscope_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(jamscope_render PUBLIC jamscope_scene Qt6::Gui Qt6::Svg)

# Qt widgets (DESIGN.md section 3). VTK is embedded without its Qt modules (section 5).
add_library(jamscope_widgets STATIC
  vtk/DiskLayer.cpp
  vtk/SegmentLayer.cpp
  vtk/VtkSceneDrawer.cpp
  vtk/WidgetRenderWindow.cpp
  PackingView.cpp
  EventTable.cpp
  ChartTicks.cpp
  PlotPanel.cpp
  StatusPanel.cpp
  Timeline.cpp
)
target_include_directories(jamscope_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/vtk)
set_target_properties(jamscope_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(jamscope_widgets PUBLIC jamscope_render Qt6::Widgets Qt6::OpenGLWidgets)
target_link_libraries(jamscope_widgets PUBLIC Qt6::Charts Qt6::Svg)
target_link_libraries(jamscope_widgets PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS jamscope_widgets MODULES ${VTK_LIBRARIES})
