# libFuzzer targets for every decoder, built with clang (SWW_BUILD_FUZZERS=ON); scripts/test.sh
# runs each for a bounded time on a copy of its seed corpus in tests/fuzz_corpus/<target>/.
#
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DSWW_BUILD_FUZZERS=ON \
#     -DSWW_BUILD_VIEWER=OFF -DSWW_BUILD_TESTS=OFF -DSWW_BUILD_BENCHMARKS=OFF \
#     -DSWW_SANITIZE=address,undefined
#   build-fuzz/bin/fuzz_lossless_payload -max_total_time=20 corpus/
#
# sww_fuzz_corpus (a plain program) rewrites the seed corpus from synthetic meshes and assets.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SWW_BUILD_FUZZERS needs clang (libFuzzer), e.g. CXX=clang++-14")
endif()

# Coverage feedback for the code under test: instrument the core libraries too.
foreach(lib sww_common sww_bitstream sww_entropy sww_mesh_base sww_mesh sww_geometry
            sww_edgebreaker sww_retile sww_metrics sww_codec)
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
if(EXISTS "${CMAKE_SOURCE_DIR}/core/codec/swingwrapper_codec.h")
  sww_fuzzer(fuzz_swingwrapper_payload)
endif()

add_executable(sww_fuzz_corpus make_corpus.cpp)
target_link_libraries(sww_fuzz_corpus PRIVATE sww_core)
target_include_directories(sww_fuzz_corpus PRIVATE "${CMAKE_SOURCE_DIR}/tests")
