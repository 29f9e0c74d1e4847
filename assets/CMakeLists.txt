# The project's generated test meshes: the geometry library, the generator program that writes
# assets/*.obj and assets/broken/*, and its tests (tests/assets/*_test.cpp).
add_library(sww_assets_lib STATIC
  generator/asset_files.cpp
  generator/asset_shapes.cpp
  generator/asset_topology.cpp
  generator/cad_shapes.cpp)
target_include_directories(sww_assets_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/generator")
target_link_libraries(sww_assets_lib PUBLIC sww_mesh)
target_compile_options(sww_assets_lib PRIVATE -Wconversion -Wsign-conversion)

add_executable(sww_make_assets generator/make_assets.cpp)
target_link_libraries(sww_make_assets PRIVATE sww_assets_lib)
target_compile_definitions(sww_make_assets PRIVATE
  SWW_ASSETS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(SWW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB asset_test_srcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/assets/*_test.cpp")
  if(asset_test_srcs)
    add_executable(sww_assets_tests ${asset_test_srcs})
    # sww_test_support is defined in tests/, which is configured later; links resolve at the end.
    target_link_libraries(sww_assets_tests PRIVATE sww_assets_lib sww_test_support
                          GTest::gtest_main)
    gtest_discover_tests(sww_assets_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "assets."
                         PROPERTIES TIMEOUT 600)
  endif()
endif()
