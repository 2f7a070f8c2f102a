// The tensegrity CLI: a thin dispatcher over the commands in app/cmd_*.cpp.
#include "app/build_info.hpp"
#include "app/command.hpp"
#include "solver/distributed/work_farm.hpp"
#include "solver/model/input_file.hpp"
#include "solver/model/model.hpp"

#include <algorithm>
#include <iostream>
#include <regex>
#include <stdexcept>
#include <utility>

namespace tensegrity::app {
std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}
}  // namespace tensegrity::app

namespace {

// CLI11's parse errors in the product's own form, "command line: FLAG:
// PROBLEM" (docs/cli.md): the flag (or argument) first, then what is wrong.
std::pair<std::string, std::string> located_parse_error(const std::string& what) {
  static const std::vector<std::pair<std::regex, std::string>> forms = {
      {std::regex(R"(^(\S+) is required$)"), "is required"},
      {std::regex(R"(^The value (.*) is not an allowed value for (\S+)$)"), "'$1' is not an allowed value"},
      {std::regex(R"(^Could not convert: (\S+) = (.*)$)"), "'$2' cannot be read as this option's value"},
      {std::regex(R"(^The following arguments? (?:was|were) not expected: (.*)$)"),
       "not expected (an unknown option or an extra argument; --help lists them)"},
      {std::regex(R"(^(\S+) (excludes|requires) (\S+)$)"), "$2 $3"},
      {std::regex(R"(^(\S+): (.*)$)"), "$2"},
  };
  std::smatch m;
  for (const auto& [form, problem] : forms) {
    if (!std::regex_match(what, m, form)) continue;
    const bool value_first = problem.rfind("'$1'", 0) == 0;
    const std::string place = value_first ? m[2].str() : m[1].str();
    std::string text = m.format(problem);
    if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    return {place, text};
  }
  return {"(arguments)", what};
}

}  // namespace

namespace {

// The commands that share their work over the ranks of `mpirun -np N`; any
// other runs on rank 0 alone (the other ranks exit at once).
bool spreads_over_ranks(const std::string& command) {
  return command == "optimize" || command == "sweep" || command == "run";
}

int run_command(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  tensegrity::distributed::init(&argc, &argv);
  const int status = run_command(argc, argv);
  tensegrity::distributed::finalize();
  return status;
}

namespace {

int run_command(int argc, char** argv) {
  using namespace tensegrity::app;
  set_command_line(argc, argv);  // recorded by the paper study (app/build_info.hpp)
  tensegrity::remember_inputs(true);  // no output of a command replaces one of its inputs
  CLI::App cli{"tensegrity: fast model predictive control of standard and clustered tensegrity structures"};
  cli.set_version_flag("--version", std::string("tensegrity ") + TENSEGRITY_VERSION);
  cli.require_subcommand(1);

  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandInfo& a, const CommandInfo& b) { return a.order < b.order; });
  std::function<int()> action;
  for (auto& info : registry) {
    CLI::App* sub = cli.add_subcommand(info.name, info.help);
    auto run = info.setup(*sub);
    sub->callback([&action, run] { action = run; });
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return cli.exit(e);  // --help, --version
    const auto [place, problem] = located_parse_error(e.what());
    std::cerr << "error: " << tensegrity::ModelError("command line", place, problem).what() << "\n";
    return kExitBadInput;
  }
  // The error policy (docs/cli.md): a located input error (file or flag,
  // place, problem) is bad input, exit 2; a broken internal precondition is
  // an internal error, exit 1; any other failure while running, exit 1.
  const auto& world = tensegrity::distributed::world();
  if (!world.leader() && !cli.get_subcommands().empty() && !spreads_over_ranks(cli.get_subcommands()[0]->get_name()))
    return kExitOk;
  try {
    return action ? action() : kExitBadInput;
  } catch (const tensegrity::ModelError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::logic_error& e) {  // std::invalid_argument, std::out_of_range, ...
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace
