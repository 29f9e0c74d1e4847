# The codec library, one static library per module so that dependencies point one way
# (see the layout in README.md). No GL, GLFW or ImGui here.

# The Python module (python/) links these libraries into a shared object.
if(SWW_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

set(SWW_CORE_WARNINGS -Wconversion -Wsign-conversion)

# sww_module(NAME DEPS ...): a library from core/NAME/*.cpp; header-only while it has none.
# EXCLUDE names files of the folder that belong to another library.
function(sww_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  foreach(ex ${ARG_EXCLUDE})
    list(REMOVE_ITEM srcs "${CMAKE_CURRENT_SOURCE_DIR}/${name}/${ex}")
  endforeach()
  if(srcs)
    add_library(sww_${name} STATIC ${srcs})
    target_include_directories(sww_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(sww_${name} PUBLIC ${ARG_DEPS})
    target_compile_options(sww_${name} PRIVATE ${SWW_CORE_WARNINGS})
  else()
    add_library(sww_${name} INTERFACE)
    target_include_directories(sww_${name} INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(sww_${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

sww_module(common DEPS glm::glm)
sww_module(bitstream DEPS sww_common)
sww_module(entropy DEPS sww_bitstream)
# The flat corner table is all the coders need; file I/O and validation (OpenMesh) sit above it.
add_library(sww_mesh_base STATIC mesh/corner_table.cpp mesh/mesh_measures.cpp)
target_include_directories(sww_mesh_base PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sww_mesh_base PUBLIC sww_common)
target_compile_options(sww_mesh_base PRIVATE ${SWW_CORE_WARNINGS})
sww_module(mesh DEPS sww_mesh_base OpenMeshCore Threads::Threads EXCLUDE corner_table.cpp mesh_measures.cpp)
# glTF I/O (mesh/gltf_*.cpp, the only includers of tiny_gltf.h): Debian's tinygltf is a shared
# library built from the header, so none of it is compiled here. Compressed glTF primitives go
# through Draco (KHR_draco_mesh_compression, mesh/gltf_draco.cpp) and meshoptimizer
# (EXT_meshopt_compression, mesh/gltf_accessors.cpp), both Debian packages.
target_link_libraries(sww_mesh PRIVATE TinyGLTF::TinyGLTF draco::draco meshoptimizer::meshoptimizer)
sww_module(metrics DEPS sww_mesh_base Threads::Threads)
sww_module(geometry DEPS sww_common glm::glm)
# The decoder's sharpener (core/sharpen/): plain geometry on the flat triangle list.
sww_module(sharpen DEPS sww_geometry)
sww_module(edgebreaker DEPS sww_mesh_base sww_entropy sww_geometry)
sww_module(retile DEPS sww_mesh sww_geometry sww_edgebreaker sww_metrics OpenMeshCore)
sww_module(codec DEPS sww_edgebreaker sww_retile sww_sharpen sww_metrics sww_mesh)
# The second representation: quadric simplification, coded by the lossless coder.
sww_module(simplify DEPS sww_codec sww_metrics sww_mesh)
# sww_mixed: per part, retiling or simplification at a byte budget (mixed/mixed_encoder.h).
sww_module(mixed DEPS sww_codec sww_simplify sww_metrics sww_mesh)

# sww_report: the JSON reports of `info` and `measure`, for the CLI and the Python module.
find_package(nlohmann_json CONFIG REQUIRED)
sww_module(report DEPS sww_mixed nlohmann_json::nlohmann_json)

# sww_core: the whole codec library, what app/ links against. It needs neither Draco's encoder
# nor OpenMesh's tools (the glTF reader decodes Draco primitives).
add_library(sww_core INTERFACE)
target_link_libraries(sww_core INTERFACE sww_report sww_mixed sww_codec sww_mesh)

# sww_compare: the comparison baseline (quadric decimation + Draco) and the measured
# SwingWrapper side, for `swingwrapper compare` and the benchmarks. OpenMesh's decimater and
# Draco's encoder stay private to compare.cpp.
sww_module(compare DEPS sww_mixed sww_codec sww_metrics sww_mesh)
target_link_libraries(sww_compare PRIVATE draco::draco OpenMeshTools)
