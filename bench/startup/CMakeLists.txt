# The start-up yardstick (see qt3d_capture_baseline.cpp and compare.sh).
find_package(Qt6 6.4 QUIET COMPONENTS Gui 3DCore 3DRender 3DExtras)
if(Qt6_FOUND)
  add_executable(qt3d_capture_baseline qt3d_capture_baseline.cpp)
  target_link_libraries(qt3d_capture_baseline PRIVATE Qt6::Gui Qt6::3DCore Qt6::3DRender
    Qt6::3DExtras)
endif()
