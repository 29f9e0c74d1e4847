# libFuzzer targets for every decoder, built with clang (SWW_BUILD_FUZZERS=ON). The sanitizer
# tree of scripts/test.sh (the `asan` preset) builds them beside the tests, from the same
# instrumented core objects, and fuzz/run.sh runs each for a bounded time on a copy of its seed
# corpus in tests/fuzz_corpus/<target>/:
#
#   cmake --preset asan && cmake --build --preset asan
#   fuzz/run.sh build-asan/bin 20
#
# sww_fuzz_corpus (a plain program) rewrites the seed corpus from synthetic meshes and assets.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SWW_BUILD_FUZZERS needs clang (libFuzzer), e.g. CXX=clang++-14")
endif()

# Coverage feedback for the code under test: instrument the core libraries too.
foreach(lib sww_common sww_bitstream sww_entropy sww_mesh_base sww_mesh sww_geometry
            sww_sharpen sww_edgebreaker sww_retile sww_metrics sww_codec)
  get_target_property(type ${lib} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()

# sww_fuzzer(NAME): fuzz/NAME.cpp -> bin/NAME.
function(sww_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sww_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer -Wconversion -Wsign-conversion)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

sww_fuzzer(fuzz_decode_swg)
sww_fuzzer(fuzz_stream_chunks)
sww_fuzzer(fuzz_lossless_payload)
sww_fuzzer(fuzz_swingwrapper_payload)
sww_fuzzer(fuzz_parts_payload)
sww_fuzzer(fuzz_mesh_readers)

add_executable(sww_fuzz_corpus make_corpus.cpp)
target_link_libraries(sww_fuzz_corpus PRIVATE sww_core)
target_include_directories(sww_fuzz_corpus PRIVATE "${CMAKE_SOURCE_DIR}/tests")
