// swingwrapper: the command-line tool (encode, decode, info, measure, retile, compare).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "command.h"

namespace sww::cli {
namespace {

std::vector<std::pair<std::string, CommandSetup>>& registry() {
  static std::vector<std::pair<std::string, CommandSetup>> commands;
  return commands;
}

int& exit_code() {
  static int code = 0;
  return code;
}

}  // namespace

int register_command(const char* name, CommandSetup setup) {
  registry().emplace_back(name, setup);
  return static_cast<int>(registry().size());
}

void set_exit_code(int code) {
  exit_code() = code;
}

void fail(const std::string& message) {
  std::fprintf(stderr, "swingwrapper: error: %s\n", message.c_str());
  set_exit_code(1);
}

std::vector<std::string>& load_notes() {
  static std::vector<std::string> notes;
  return notes;
}

void add_load_note(const std::string& note) {
  load_notes().push_back(note);
}

void print_json(const nlohmann::json& value) {
  if (!value.is_object() || load_notes().empty()) {
    std::cout << value.dump(2) << std::endl;
    return;
  }
  nlohmann::json with_notes = value;
  with_notes["load_notes"] = load_notes();
  std::cout << with_notes.dump(2) << std::endl;
}

nlohmann::json labels_json(const std::array<size_t, 6>& counts) {
  return {{"C", counts[0]}, {"L", counts[1]}, {"E", counts[2]},
          {"R", counts[3]}, {"S", counts[4]}, {"M", counts[5]}};
}

void add_corners_option(CLI::App* cmd, bool* on) {
  cmd->add_option_function<std::string>(
         "--corners", [on](const std::string& value) { *on = value == "on"; },
         "Corner closing for valence 6 before the paper's snap: on (default), or off (the "
         "paper's rule alone)")
      ->check(CLI::IsMember({"on", "off"}));
}

}  // namespace sww::cli

int main(int argc, char** argv) {
  CLI::App app{"SwingWrapper: retiling triangle meshes for compact Edgebreaker compression"};
  app.require_subcommand(1);
  auto& commands = sww::cli::registry();
  std::sort(commands.begin(), commands.end());
  for (const auto& [name, setup] : commands) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "swingwrapper: error: %s\n", e.what());
    std::fprintf(stderr, "Run with --help for usage.\n");
    return 2;
  }
  return sww::cli::exit_code();
}
