# The Python module (import swingwrapper): pybind11 bindings over sww_core, built by the main
# build into <build>/python/swingwrapper/ (PYTHONPATH=<build>/python) and by the package's
# build backend (python/build_backend.py, for `pip install .`) from the same objects.
pybind11_add_module(sww_python MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(sww_python PRIVATE sww_core)
target_compile_definitions(sww_python PRIVATE SWW_VERSION="${PROJECT_VERSION}")
set(sww_python_dir "${CMAKE_BINARY_DIR}/python/swingwrapper")
set_target_properties(sww_python PROPERTIES OUTPUT_NAME _swingwrapper
  LIBRARY_OUTPUT_DIRECTORY "${sww_python_dir}" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# The package's Python side next to the module, so that the build folder imports as installed.
add_custom_command(TARGET sww_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different
          "${CMAKE_CURRENT_SOURCE_DIR}/swingwrapper/__init__.py" "${sww_python_dir}/__init__.py")

if(SWW_BUILD_TESTS)
  add_test(NAME python.Module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python.Module PROPERTIES TIMEOUT 600 COST 200
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SWW_CLI=$<TARGET_FILE:swingwrapper>;SWW_CORPUS_DIR=${CMAKE_SOURCE_DIR}/tests/fuzz_corpus/fuzz_decode_swg;SWW_ASSETS_DIR=${CMAKE_SOURCE_DIR}/assets")
endif()
