# handcode: the desktop application (a thin Qt Widgets shell over handcode_view and core).
add_executable(handcode main.cpp mainwindow.cpp)
target_link_libraries(handcode PRIVATE handcode_view handcode_core Qt6::Widgets)
if(TARGET handcode_db)
  target_link_libraries(handcode PRIVATE handcode_db)
endif()
install(TARGETS handcode RUNTIME DESTINATION bin)
