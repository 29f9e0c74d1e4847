# The command-line tool: one file per subcommand (cmd_*.cpp), registered in main.cpp.
file(GLOB cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(swingwrapper ${cli_srcs})
target_link_libraries(swingwrapper PRIVATE sww_core sww_compare CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# CLI11 and nlohmann/json are large header-only libraries that every command includes.
target_precompile_headers(swingwrapper PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
