# handcode_view: the Qt 3D view of the hand and the offscreen renderer (all Qt 3D code).
set(HANDCODE_VIEW_SOURCES
  capture.cpp
  contactsheet.cpp
  handview.cpp
  labelatlas.cpp
  offscreenrender.cpp
  orbitcamera.cpp
  qt3dlifetime.cpp
  riggedscene.cpp
  scenegeometry.cpp
  scenematerials.cpp
  scenemesh.cpp
  studiobackdrop.cpp
  viewtypes.cpp
)
add_library(handcode_view STATIC ${HANDCODE_VIEW_SOURCES})
target_include_directories(handcode_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_view
  PUBLIC handcode_core handcode_rig Qt6::Core Qt6::Gui
  PRIVATE Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput)
