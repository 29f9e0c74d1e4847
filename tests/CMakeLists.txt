# One GoogleTest executable per folder of tests/ (mirroring core/), so that a module's tests
# build and run on their own.
include(GoogleTest)

add_library(sww_test_support INTERFACE)
target_include_directories(sww_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(sww_test_support INTERFACE
  SWW_DEFAULT_MODELS_DIR="${SWW_MODELS_DIR}"
  SWW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  SWW_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

# sww_test_suite(DIR DEPS ...): tests/DIR/*_test.cpp -> sww_DIR_tests.
function(sww_test_suite dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp")
  if(NOT srcs)
    return()
  endif()
  add_executable(sww_${dir}_tests ${srcs})
  target_link_libraries(sww_${dir}_tests PRIVATE ${ARG_DEPS} sww_test_support GTest::gtest_main)
  target_precompile_headers(sww_${dir}_tests PRIVATE <gtest/gtest.h>)
  gtest_discover_tests(sww_${dir}_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "${dir}."
    PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" TIMEOUT 600)
endfunction()

sww_test_suite(bitstream DEPS sww_bitstream)
sww_test_suite(entropy DEPS sww_entropy)
# The glTF tests write Draco- and meshopt-compressed primitives with those libraries' encoders.
sww_test_suite(mesh DEPS sww_mesh TinyGLTF::TinyGLTF draco::draco meshoptimizer::meshoptimizer)
sww_test_suite(metrics DEPS sww_metrics sww_assets_lib)
sww_test_suite(geometry DEPS sww_geometry)
sww_test_suite(sharpen DEPS sww_sharpen)
sww_test_suite(edgebreaker DEPS sww_edgebreaker)
sww_test_suite(retile DEPS sww_retile sww_mesh sww_metrics)
sww_test_suite(codec DEPS sww_codec TinyGLTF::TinyGLTF)
# The decimation baseline (sww_compare) only as the reference the simplifier is held to.
sww_test_suite(simplify DEPS sww_simplify sww_compare)
sww_test_suite(mixed DEPS sww_mixed)
# tests/compare/ has no tests yet; when it does, they link the baseline and Draco this way.
sww_test_suite(compare DEPS sww_compare)
sww_test_suite(cli DEPS sww_codec)
sww_test_suite(reliability DEPS sww_core)
if(TARGET sww_viewer_logic)
  sww_test_suite(viewer DEPS sww_viewer_logic)
endif()

# The WebAssembly decoder against the native one (web/test/, run by node): the native side is
# sww_decode_dump. The longest tests of the tree: their COST starts them first.
if(SWW_BUILD_WEB)
  find_package(nlohmann_json CONFIG REQUIRED)
  add_executable(sww_decode_dump web/decode_dump.cpp)
  target_link_libraries(sww_decode_dump PRIVATE sww_core nlohmann_json::nlohmann_json)
  add_test(NAME web.WasmDecoderMatchesNative
           COMMAND ${SWW_NODE} --test "${CMAKE_SOURCE_DIR}/web/test/decoder.test.mjs")
  set_tests_properties(web.WasmDecoderMatchesNative PROPERTIES TIMEOUT 900 COST 1000
    ENVIRONMENT "SWW_WEB_DIST=${SWW_WEB_DIST};SWW_DECODE_DUMP=$<TARGET_FILE:sww_decode_dump>;SWW_CLI=$<TARGET_FILE:swingwrapper>;SWW_CORPUS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus/fuzz_decode_swg;SWW_ASSETS_DIR=${CMAKE_SOURCE_DIR}/assets;SWW_MODELS_DEFAULT=${SWW_MODELS_DIR}")
  # The npm package packed, installed offline into an empty folder and imported by name.
  add_test(NAME web.PackageInstallsAndDecodes
           COMMAND ${SWW_NODE} --test "${CMAKE_SOURCE_DIR}/web/test/package.test.mjs")
  set_tests_properties(web.PackageInstallsAndDecodes PROPERTIES TIMEOUT 300 COST 300
    ENVIRONMENT "SWW_WEB_DIST=${SWW_WEB_DIST};SWW_WEB_PACKAGE=${CMAKE_BINARY_DIR}/web/package;SWW_DECODE_DUMP=$<TARGET_FILE:sww_decode_dump>;SWW_CLI=$<TARGET_FILE:swingwrapper>;SWW_CORPUS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus/fuzz_decode_swg;SWW_ASSETS_DIR=${CMAKE_SOURCE_DIR}/assets")
  # The browser demo (web/demo) in headless Chromium, when Chromium is installed; the
  # screenshots go to <build>/web/screenshots.
  find_program(SWW_CHROMIUM NAMES chromium chromium-browser)
  find_program(SWW_PYTHON python3)
  if(SWW_CHROMIUM AND SWW_PYTHON)
    add_test(NAME web.DemoStreamsInChromium
             COMMAND ${SWW_NODE} --test "${CMAKE_SOURCE_DIR}/web/test/demo.test.mjs")
    set_tests_properties(web.DemoStreamsInChromium PROPERTIES TIMEOUT 600 COST 500
      ENVIRONMENT "SWW_WEB_DIST=${SWW_WEB_DIST};SWW_WEB_PACKAGE=${CMAKE_BINARY_DIR}/web/package;SWW_CLI=$<TARGET_FILE:swingwrapper>;SWW_CHROMIUM=${SWW_CHROMIUM};SWW_PYTHON=${SWW_PYTHON};SWW_DEMO_OUT=${CMAKE_BINARY_DIR}/web/screenshots;SWW_ASSETS_DIR=${CMAKE_SOURCE_DIR}/assets;SWW_DEMO_MODEL=/usr/share/glmark2/models/bunny.obj")
  endif()
endif()
