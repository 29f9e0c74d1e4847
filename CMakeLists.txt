# SwingWrapper: retiling triangle meshes for Edgebreaker compression.
cmake_minimum_required(VERSION 3.25)
project(SwingWrapper VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWW_BUILD_VIEWER "Build the GLFW/ImGui viewer" ON)
option(SWW_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SWW_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SWW_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(SWW_WERROR "Treat warnings as errors" ON)
set(SWW_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address,undefined")
# The WebAssembly decoder (web/) needs Debian's emscripten and node; the sanitizer tree skips it.
find_program(SWW_EMCMAKE emcmake)
find_program(SWW_NODE node)
if(SWW_EMCMAKE AND SWW_NODE AND NOT SWW_SANITIZE)
  set(sww_web_default ON)
else()
  set(sww_web_default OFF)
endif()
option(SWW_BUILD_WEB "Build and test the WebAssembly decoder (web/, emscripten + node)"
       ${sww_web_default})
# The Python module (python/): Debian's pybind11 and python3-dev; the sanitizer tree skips it.
# The module links the core's static libraries, so with it on they are built position-independent
# (core/CMakeLists.txt), in this tree and in the package's build (python/build_backend.py), whose
# objects are then ccache hits.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, which has python3-numpy
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python_FOUND AND NOT SWW_SANITIZE AND NOT SWW_BUILD_FUZZERS)
  set(sww_python_default ON)
else()
  set(sww_python_default OFF)
endif()
option(SWW_BUILD_PYTHON "Build the Python module (python/, pybind11)" ${sww_python_default})
set(SWW_MODELS_DIR "${CMAKE_SOURCE_DIR}/../shared/models" CACHE PATH
    "Folder with the shared test meshes (tests skip when it is absent)")

find_program(SWW_CCACHE ccache)
if(SWW_CCACHE)
  # Precompiled headers (app/cli, tests) are cacheable only with this sloppiness.
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_SLOPPINESS=pch_defines,time_macros "${SWW_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${SWW_CCACHE}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Floating point must be reproducible: the decoder rebuilds the encoder's mesh bit for bit.
add_compile_options(-ffp-contract=off -fno-fast-math)
# g++ 12's SLP vectorizer drops a (double)(float) round trip the retiler relies on for the
# decoded first vertices; keep it off so that encoder and decoder agree bit for bit.
add_compile_options(-fno-tree-slp-vectorize)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(SWW_WERROR)
  add_compile_options(-Werror)
endif()
if(SWW_SANITIZE)
  add_compile_options(-fsanitize=${SWW_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # ASan's instrumentation misleads g++ 12's uninitialized-use analysis inside the standard
  # library (std::regex, std::function); the release tree keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=${SWW_SANITIZE})
  add_compile_definitions(SWW_ENABLE_ASSERTS=1)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_compile_definitions(SWW_ENABLE_ASSERTS=1)
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
# Debian's tinygltf: a shared library built from tiny_gltf.h (target TinyGLTF::TinyGLTF).
find_package(TinyGLTF CONFIG REQUIRED)
# Draco (the comparison baseline's coder, and the glTF reader's KHR_draco_mesh_compression) and
# meshoptimizer (libmeshoptimizer-dev, the glTF reader's EXT_meshopt_compression).
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)

add_subdirectory(core)
add_subdirectory(assets)
if(EXISTS "${CMAKE_SOURCE_DIR}/third_party/CMakeLists.txt")
  add_subdirectory(third_party)
endif()
add_subdirectory(app)
if(SWW_BUILD_WEB)
  include(web/web.cmake)
endif()

if(SWW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SWW_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SWW_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SWW_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
