# The SwingWrapper stream decoder as a WebAssembly module, built with Debian's emscripten from
# the same core sources as the native decoder. The top-level build runs it (SWW_BUILD_WEB); by
# hand:  emcmake cmake -S web -B build-web -G Ninja && cmake --build build-web
# Output in <build>/dist: swingwrapper_decoder.mjs (emscripten's loader, an ES module),
# swingwrapper_decoder.wasm, and swingwrapper.js, the API (see "In the browser" in README.md).
cmake_minimum_required(VERSION 3.25)
project(SwingWrapperWeb LANGUAGES CXX)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ builds with emscripten: emcmake cmake -S web -B build-web -G Ninja")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(SWW_GLM_INCLUDE_DIR "/usr/include" CACHE PATH "The folder that holds glm/ (header-only)")

set(core "${CMAKE_CURRENT_SOURCE_DIR}/../core")
# The decoding path only: no retiler, encoder, mesh files or OpenMesh.
set(decoder_sources
  common/status.cpp
  bitstream/byte_io.cpp bitstream/container.cpp bitstream/crc32.cpp
  entropy/models.cpp entropy/range_coder.cpp
  mesh/corner_table.cpp
  edgebreaker/active_boundary.cpp edgebreaker/clers.cpp edgebreaker/clers_decoder.cpp
  edgebreaker/clers_lengths.cpp edgebreaker/clers_traversal.cpp
  geometry/denoise.cpp geometry/dihedral.cpp geometry/lift.cpp geometry/sin_cos.cpp
  geometry/sizing.cpp
  sharpen/crease_pass.cpp sharpen/face_classes.cpp sharpen/face_split_pass.cpp sharpen/guards.cpp
  sharpen/sharpen.cpp sharpen/sides.cpp sharpen/snapping.cpp sharpen/topology.cpp
  codec/lossless_decoder.cpp codec/parts_codec.cpp codec/stream_decoder.cpp
  codec/swingwrapper_decoder.cpp
  codec/swingwrapper_header.cpp)
list(TRANSFORM decoder_sources PREPEND "${core}/")

# GLM alone from the host's include folder: the whole of /usr/include would shadow
# emscripten's C library headers.
set(glm_only "${CMAKE_CURRENT_BINARY_DIR}/glm-only")
file(MAKE_DIRECTORY "${glm_only}")
file(CREATE_LINK "${SWW_GLM_INCLUDE_DIR}/glm" "${glm_only}/glm" SYMBOLIC)

set(dist "${CMAKE_CURRENT_BINARY_DIR}/dist")
add_executable(swingwrapper_decoder src/decoder_api.cpp ${decoder_sources})
target_include_directories(swingwrapper_decoder PRIVATE "${core}")
target_include_directories(swingwrapper_decoder SYSTEM PRIVATE "${glm_only}")
# The same floating-point rules as the native build (see the top-level CMakeLists.txt); wasm
# has no fused multiply-add in its base instruction set, and contraction stays off anyway.
target_compile_options(swingwrapper_decoder PRIVATE -ffp-contract=off -fno-fast-math
  -Wall -Wextra -Wpedantic -Wshadow -Werror)
set(exported _sww_decoder_create _sww_decoder_destroy _sww_decoder_input _sww_decoder_feed
  _sww_decoder_error _sww_decoder_error_code _sww_decoder_done _sww_decoder_mode
  _sww_decoder_bytes_received _sww_decoder_total_bytes _sww_decoder_expected_triangles
  _sww_decoder_num_vertices _sww_decoder_positions _sww_decoder_num_triangles
  _sww_decoder_indices _sww_decoder_num_labels _sww_decoder_labels
  _sww_decode _sww_mesh_destroy _sww_mesh_status _sww_mesh_error _sww_mesh_error_code
  _sww_mesh_mode _sww_mesh_num_vertices _sww_mesh_positions _sww_mesh_num_triangles
  _sww_mesh_indices _malloc _free)
list(JOIN exported "," exported)
target_link_options(swingwrapper_decoder PRIVATE
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createSwingWrapperModule
  -sENVIRONMENT=web,worker -sFILESYSTEM=0 -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2147483648
  -sEXPORTED_FUNCTIONS=${exported} -sEXPORTED_RUNTIME_METHODS=UTF8ToString
  -sINCOMING_MODULE_JS_API=wasmBinary,instantiateWasm,locateFile,print,printErr,onAbort)
set_target_properties(swingwrapper_decoder PROPERTIES SUFFIX ".mjs" RUNTIME_OUTPUT_DIRECTORY "${dist}")
add_custom_command(OUTPUT "${dist}/swingwrapper.js"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/src/swingwrapper.js" "${dist}/"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/swingwrapper.js")
add_custom_target(swingwrapper_js ALL DEPENDS "${dist}/swingwrapper.js")

# The npm package `swingwrapper` in <build>/web/package (`npm pack` there): the module, the
# wasm, the three.js loader (swingwrapper/three), their TypeScript declarations, a README and
# package.json at the project's version (SWW_VERSION, from the top-level project()).
set(SWW_VERSION "0.0.0" CACHE STRING "The npm package's version (the top-level build sets it)")
set(package "${CMAKE_CURRENT_BINARY_DIR}/package")
configure_file(package/package.json.in "${package}/package.json" @ONLY)
set(package_sources src/swingwrapper.js src/swingwrapper.d.ts src/three.js src/three.d.ts
  package/README.md ../LICENSE)
list(TRANSFORM package_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
add_custom_target(swingwrapper_package ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_sources}
          "${dist}/swingwrapper_decoder.mjs" "${dist}/swingwrapper_decoder.wasm" "${package}/"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different
          "${CMAKE_CURRENT_SOURCE_DIR}/src/three.js" "${CMAKE_CURRENT_SOURCE_DIR}/src/three.d.ts"
          "${CMAKE_CURRENT_SOURCE_DIR}/src/swingwrapper.d.ts" "${dist}/"
  DEPENDS swingwrapper_decoder ${package_sources}
  COMMENT "npm package in ${package}")
