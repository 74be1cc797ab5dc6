find_package(benchmark REQUIRED)
# One benchmark binary per module: every *_bench.cpp of bench/<module>/.
function(handcode_add_bench module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_bench.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_bench ${sources})
  target_link_libraries(${module}_bench PRIVATE ${ARGN} benchmark::benchmark benchmark::benchmark_main)
endfunction()
handcode_add_bench(core handcode_core)
handcode_add_bench(interop handcode_interop) # glTF and BVH export
# The skinning benchmark reads the shipped shapes as the tests do (tests/core/seed_codes.h), and
# times the blend loops of core/mesh/internal/mesh_dq_blend.h, a private header of core/mesh.
target_include_directories(core_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/core
  ${PROJECT_SOURCE_DIR}/core/mesh/internal)
target_compile_definitions(core_bench PRIVATE HANDCODE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET handcode_db)
  handcode_add_bench(db handcode_db handcode_core)
endif()
if(TARGET handcode_view)
  add_subdirectory(startup)
endif()
if(TARGET handcode_desktop)
  add_subdirectory(app)
endif()
