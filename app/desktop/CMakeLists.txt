# handcode: the desktop application (a thin Qt Widgets shell over handcode_session and
# handcode_view: layout, and wiring of the widgets to the session).
# The windows live in a small library so that tests/app can build and drive them.
add_library(handcode_desktop STATIC authoringui.cpp bookmarksdock.cpp dofpanel.cpp
            duplicatesdialog.cpp entrydialog.cpp handconfigdock.cpp hotkeys.cpp
            keyboardreference.cpp lessonpackui.cpp lessonpicker.cpp lessonplayer.cpp libraryactions.cpp
            librarypanel.cpp mainwindow.cpp mainwindow_authoring.cpp mainwindow_student.cpp
            progressview.cpp appmenus.cpp appsettings.cpp closeprompts.cpp speedbox.cpp statusreport.cpp
            proportionsdialog.cpp studentmode.cpp timelinedock.cpp timelinewidget.cpp)
target_sources(handcode_desktop PRIVATE classview.cpp) # Student > Class results
target_include_directories(handcode_desktop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_desktop PUBLIC handcode_session handcode_view handcode_db handcode_core Qt6::Widgets)
# File > Export animation (glTF, BVH)
target_sources(handcode_desktop PRIVATE animationexport.cpp)
target_link_libraries(handcode_desktop PUBLIC handcode_interop)
# Tells shared test code (tests/app/gui_fixture.h) that widgets need a QApplication.
target_compile_definitions(handcode_desktop INTERFACE HANDCODE_WIDGETS=1)

add_executable(handcode main.cpp)
target_link_libraries(handcode PRIVATE handcode_desktop)
target_compile_definitions(handcode PRIVATE HANDCODE_VERSION="${PROJECT_VERSION}")
install(TARGETS handcode RUNTIME DESTINATION bin)
