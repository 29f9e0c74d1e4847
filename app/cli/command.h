// The command-line tool's subcommands: each cmd_*.cpp registers itself with SWW_REGISTER_COMMAND.
//
// A command's setup function adds a CLI11 subcommand whose callback does the work and returns
// the process exit code through set_exit_code(). Errors are printed as
// "swingwrapper: error: FILE: message" and exit non-zero; no partial output file is left.
#pragma once

#include <CLI/CLI.hpp>
#include <array>
#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace sww::cli {

using CommandSetup = void (*)(CLI::App& app);

// Adds a command; called from static initializers. Order is the name's order in --help.
int register_command(const char* name, CommandSetup setup);

void set_exit_code(int code);

// Prints "swingwrapper: error: <message>" to stderr and sets exit code 1.
void fail(const std::string& message);

// Prints `value` as one JSON object on stdout, with the notes of loading the input (below) as
// "load_notes" when there are any.
void print_json(const nlohmann::json& value);

// Records one note of loading an input mesh ("welded 1,438 seam vertices"), for print_json().
void add_load_note(const std::string& note);

// The label histogram as {"C": n, "L": n, "E": n, "R": n, "S": n, "M": n}.
nlohmann::json labels_json(const std::array<size_t, 6>& counts);

// --corners on|off (RetileOptions::close_corners) for the commands that retile; `*on` is set
// from the value given.
void add_corners_option(CLI::App* cmd, bool* on);

}  // namespace sww::cli

#define SWW_REGISTER_COMMAND(name, setup) \
  static const int sww_registered_##setup = ::sww::cli::register_command(name, setup)
