# keystroke_bench: a letter key to the updated pose, on screen and on the CPU side (not a
# Google Benchmark target: it drives the real window through its own event loop).
find_package(Qt6 REQUIRED COMPONENTS 3DRender 3DExtras)
add_executable(keystroke_bench keystroke_bench.cpp)
target_link_libraries(keystroke_bench PRIVATE handcode_desktop Qt6::3DRender Qt6::3DExtras)
