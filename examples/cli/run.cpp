// The `cairn` tool's entry: builds the command line from the registered subcommands, runs the one named, and maps
// errors to exit codes: 0 success, 2 bad input or usage (one line on stderr), 1 anything else.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string_view>

#include <cairn/io/output_file.hpp>
#include <cairn/version.hpp>

#include "registry.hpp"
#include "run.hpp"

int cairn::cli::run(int argc, char** argv) {
  CLI::App app{"cairn: perception algorithms for landmark-based navigation, on CSV files", "cairn"};
  app.set_version_flag("--version", std::string("cairn ") + cairn::version);
  app.require_subcommand(1);
  auto& commands = cairn::cli::command_registry();
  std::stable_sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& entry : commands) entry.add(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "cairn: " << e.what() << " (see cairn --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    // Messages from the tool itself already start with "cairn: "; library messages name their function.
    std::string_view message = e.what();
    if (message.starts_with("cairn: ")) message.remove_prefix(7);
    std::cerr << "cairn: " << message << "\n";
    return 2;
  } catch (const cairn::io::output_error& e) {
    // An output that could not be written (disk full, I/O error): the previous file at that path is intact.
    std::string_view message = e.what();
    if (message.starts_with("cairn: ")) message.remove_prefix(7);
    std::cerr << "cairn: " << message << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "cairn: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
