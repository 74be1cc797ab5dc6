find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets 3DCore 3DRender 3DExtras 3DInput)
set(CMAKE_AUTOMOC ON)

# Order matters: the CLI links the view library when it exists.
foreach(dir session view desktop)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(cli)
