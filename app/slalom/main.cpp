#include "budget.hpp"
#include "command.hpp"

#include "slalom_version.hpp"

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <vector>

namespace slalom::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}
}  // namespace

bool register_command(Command command) {
  registry().push_back(std::move(command));
  std::sort(registry().begin(), registry().end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  return true;
}

const std::vector<Command>& commands() { return registry(); }

}  // namespace slalom::app

namespace {

void print_help(std::ostream& out) {
  out << "slalom: plan, fly, export and render Slalom Studio courses headlessly.\n\n"
         "usage: slalom COMMAND [ARGS...]\n       slalom --version\n\ncommands:\n";
  for (const auto& c : slalom::app::commands()) out << "  " << c.name << std::string(10 - std::min<std::size_t>(9, c.name.size()), ' ') << c.summary << "\n";
  out << "\n`slalom COMMAND --help` shows the options of a command.\n"
         "exit status: 0 success, 1 the course could not be flown (or the run ran out of time or memory),\n"
         "2 bad input or usage.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace slalom::app;
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_help(std::cerr);
    return kExitBadInput;
  }
  if (args[0] == "--version") {
    std::cout << "slalom " SLALOM_VERSION << (*SLALOM_GIT_REVISION ? " (git " SLALOM_GIT_REVISION ")" : "") << "\n";
    return kExitOk;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(std::cout);
    return kExitOk;
  }
  const auto it = std::find_if(commands().begin(), commands().end(), [&](const Command& c) { return c.name == args[0]; });
  if (it == commands().end()) {
    std::cerr << "slalom: unknown command '" << args[0] << "'\n\n";
    print_help(std::cerr);
    return kExitBadInput;
  }
  const std::span<const std::string_view> rest(args.data() + 1, args.size() - 1);
  if (std::find_if(rest.begin(), rest.end(), [](std::string_view a) { return a == "--help" || a == "-h"; }) != rest.end()) {
    std::cout << it->usage;
    return kExitOk;
  }
  try {
    return it->run(rest);
  } catch (const UsageError& e) {
    std::cerr << "slalom " << it->name << ": " << e.message << "\n\n" << it->usage;
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    // The memory limit (--memory-limit) or the machine's: the input asked for more than there is.
    std::cerr << "slalom " << it->name << ": out of memory while " << current_phase()
              << " (raise --memory-limit, default 8192 MB, or make the course smaller)\n";
    return kExitOutOfBudget;
  } catch (const std::length_error&) {
    std::cerr << "slalom " << it->name << ": out of memory while " << current_phase() << ": a size beyond what can be held\n";
    return kExitOutOfBudget;
  } catch (const std::exception& e) {
    std::cerr << "slalom " << it->name << ": internal error while " << current_phase() << ": " << e.what() << "\n";
    return kExitBadInput;
  }
}
