# handcode_session: what the user works on (pose, animation, spelling, errors, the open
# library, the authored bookmarks and keys, keyboard authoring and its undo history, a lesson
# being taken), for every front end. Qt Core (and Gui for QUndoStack): no widgets, no Qt 3D.
# The lesson host over the library (libraryhost.h) is Qt-free; handcode-cli uses it too.
add_library(handcode_session STATIC animationplayer.cpp animationauthoring.cpp authoring.cpp
            autosave.cpp bookmarks.cpp lessonpack.cpp lessonpack_zip.cpp
            lessonsession.cpp libraryhost.cpp libraryimport.cpp
            posecommands.cpp qtlog.cpp session.cpp sessionlibrary.cpp studentprogress.cpp)
target_sources(handcode_session PRIVATE classresults.cpp) # the Class view's figures
target_include_directories(handcode_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_session PUBLIC handcode_db handcode_scripting handcode_notation
                      Qt6::Core Qt6::Gui # Gui: QUndoStack (no widgets)
                      PRIVATE handcode_hand)
# Lesson packs are zip files (lessonpack.h): libarchive reads and writes them.
find_package(LibArchive REQUIRED)
target_link_libraries(handcode_session PRIVATE LibArchive::LibArchive)
