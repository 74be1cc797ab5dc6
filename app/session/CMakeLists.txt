# handcode_session: what the user works on (pose, animation, spelling, errors, the open
# library), for every front end. Qt Core only: no widgets, no Qt 3D (STYLE.md).
add_library(handcode_session STATIC animationplayer.cpp lessonsession.cpp session.cpp
                                    sessionlibrary.cpp)
target_include_directories(handcode_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_session PUBLIC handcode_db handcode_scripting handcode_notation Qt6::Core)
