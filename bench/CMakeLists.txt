# Benchmarks print figures (speed, memory, bits); they never fail on a number.
file(GLOB bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(sww_${name} ${src})
  target_link_libraries(sww_${name} PRIVATE sww_core benchmark::benchmark OpenMeshTools)
  target_compile_definitions(sww_${name} PRIVATE SWW_DEFAULT_MODELS_DIR="${SWW_MODELS_DIR}")
  # tests/support: helpers shared with the test suites (heap accounting).
  target_include_directories(sww_${name} PRIVATE "${CMAKE_SOURCE_DIR}/tests")
endforeach()
# The lossless benchmark prints Draco's size for the same mesh.
target_link_libraries(sww_lossless_bench PRIVATE sww_compare)
# The hard-input sweep reads the generated CAD-like assets.
target_compile_definitions(sww_hard_inputs_bench PRIVATE SWW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
# So does the lossless coder's table next to Draco.
target_compile_definitions(sww_lossless_bench PRIVATE SWW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
# The sharpening bench's CAD table reads the generated parts and runs the decimation baseline.
target_link_libraries(sww_sharpen_bench PRIVATE sww_compare)
target_compile_definitions(sww_sharpen_bench PRIVATE SWW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
# The mixed encoder against decimation + Draco on the shared models and the CAD parts.
target_link_libraries(sww_mixed_bench PRIVATE sww_compare)
target_compile_definitions(sww_mixed_bench PRIVATE SWW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
# The simplification path against the decimation baseline, on the shared models and the CAD parts.
target_link_libraries(sww_simplify_bench PRIVATE sww_simplify sww_compare)
target_compile_definitions(sww_simplify_bench PRIVATE SWW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
# The thickness map's predicted L against the found one, on the CAD parts, the tori and the
# shared models.
target_compile_definitions(sww_thickness_bench PRIVATE SWW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
