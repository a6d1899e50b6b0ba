// The `cairn` tool's entry: builds the command line from the registered subcommands, runs the one named, and maps
// errors to exit codes: 0 success, 2 bad input or usage (one line on stderr), 1 anything else. Every message on
// stderr starts with the subcommand's name, "cairn roc: …", and speaks of the flags the user typed.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <cairn/io/output_file.hpp>
#include <cairn/version.hpp>

#include "cli_support.hpp"
#include "common_options.hpp"
#include "registry.hpp"
#include "run.hpp"

namespace {

using cairn::cli::run_state;

std::vector<std::string> subcommand_names(CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// The subcommand that argv names (the deepest App reached by its words), for the messages' prefix; sets --quiet
/// early so that notes made while parsing respect it. Throws invalid_input for an unknown subcommand.
CLI::App* named_subcommand(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;
    if (arg == "--quiet") run_state().quiet = true;
    if (arg.empty()) continue;
    if (arg.front() == '-') {
      // An option's value is not a subcommand: skip it.
      const std::string name(arg.substr(0, arg.find('=')));
      const CLI::Option* option = current->get_option_no_throw(name);
      if (option != nullptr && arg.find('=') == std::string_view::npos && option->get_items_expected_min() > 0) ++i;
      continue;
    }
    CLI::App* next = nullptr;
    for (CLI::App* sub : current->get_subcommands([](CLI::App*) { return true; })) {
      if (sub->get_name() == arg) next = sub;
    }
    if (next != nullptr) {
      current = next;
      continue;
    }
    const auto names = subcommand_names(current);
    if (current == &app) {
      cairn::throw_invalid_input(
          "cairn", "subcommand", "\"" + cairn::cli::escape_for_message(arg) + "\"",
          "is not a cairn subcommand" + cairn::cli::did_you_mean(arg, names) + " (subcommands: " + joined(names) + ")");
    }
    if (!names.empty() && current->get_require_subcommand_min() > 0) {
      run_state().command = cairn::cli::command_name(current);
      cairn::throw_invalid_input(run_state().command, "subcommand", "\"" + cairn::cli::escape_for_message(arg) + "\"",
                                 "is not a subcommand of " + run_state().command +
                                     cairn::cli::did_you_mean(arg, names) + " (subcommands: " + joined(names) + ")");
    }
  }
  return current;
}

/// Option names of `app` (long forms), for "did you mean".
std::vector<std::string> option_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app->get_options()) {
    for (const auto& n : option->get_lnames()) names.push_back("--" + n);
  }
  return names;
}

/// A CLI11 parse error in the user's words.
std::string parse_error_message(const CLI::ParseError& e, CLI::App* app) {
  std::string message = e.what();
  const std::string_view extras_one = "The following argument was not expected: ";
  const std::string_view extras_many = "The following arguments were not expected: ";
  if (message.starts_with(extras_one) || message.starts_with(extras_many)) {
    // CLI11 lists the extras last first.
    std::vector<std::string> words;
    std::string rest = message.substr(message.find(": ") + 2);
    for (std::size_t start = 0; start <= rest.size();) {
      const std::size_t end = std::min(rest.find(' ', start), rest.size());
      if (end > start) words.push_back(rest.substr(start, end - start));
      start = end + 1;
    }
    std::reverse(words.begin(), words.end());
    for (const auto& w : words) {
      if (w.starts_with("-")) {
        const std::string flag = w.substr(0, w.find('='));
        return "unknown option " + flag + cairn::cli::did_you_mean(flag, option_names(app)) + " (see " +
               cairn::cli::command_name(app) + " --help)";
      }
    }
    const auto subs = subcommand_names(app);
    if (!subs.empty() && !words.empty()) {
      return "\"" + words.front() + "\" is not a subcommand of " + cairn::cli::command_name(app) +
             cairn::cli::did_you_mean(words.front(), subs) + " (subcommands: " + joined(subs) + ")";
    }
    return "unexpected argument" + std::string(words.size() > 1 ? "s " : " ") + joined(words) +
           " (options take the form --name VALUE; see " + cairn::cli::command_name(app) + " --help)";
  }
  if (message.starts_with("A subcommand is required") || message.find("subcommand") != std::string::npos) {
    const auto subs = subcommand_names(app);
    if (!subs.empty())
      return "needs a subcommand: " + joined(subs) + " (see " + cairn::cli::command_name(app) + " --help)";
  }
  return message + " (see " + cairn::cli::command_name(app) + " --help)";
}

/// `message` without a leading "cairn: " or "cairn <words>: " (the prefix is printed once, by print_error).
std::string_view without_prefix(std::string_view message) {
  if (!message.starts_with("cairn")) return message;
  const std::size_t colon = message.find(": ");
  if (colon == std::string_view::npos) return message;
  const std::string_view head = message.substr(5, colon - 5);
  const bool words =
      std::all_of(head.begin(), head.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == ' ' || c == '-'; });
  if (!words || (!head.empty() && head.front() != ' ')) return message;
  return message.substr(colon + 2);
}

void print_error(std::string_view message) {
  std::cerr << cairn::cli::command() << ": " << cairn::cli::escape_for_message(without_prefix(message)) << "\n";
}

}  // namespace

int cairn::cli::run(int argc, char** argv) {
  run_state() = RunState{};
  input_paths().clear();
  CLI::App app{"cairn: perception algorithms for landmark-based navigation, on CSV files", "cairn"};
  app.set_version_flag("--version", std::string("cairn ") + cairn::version);
  app.require_subcommand(1);
  auto& commands = cairn::cli::command_registry();
  std::stable_sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& entry : commands) entry.add(app);
  cairn::cli::apply_common_grammar(app);

  CLI::App* named = &app;
  try {
    named = named_subcommand(app, argc, argv);
    run_state().command = command_name(named);
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    print_error(parse_error_message(e, named));
    return 2;
  } catch (const std::invalid_argument& e) {
    print_error(e.what());
    return 2;
  } catch (const cairn::io::output_error& e) {
    // An output that could not be written (disk full, I/O error): the previous file at that path is intact.
    print_error(e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    print_error("out of memory (the input is too large for this machine; see --max-memory)");
    return 1;
  } catch (const std::exception& e) {
    print_error(std::string("internal error: ") + e.what());
    return 1;
  }
  cairn::cli::flush_notes_when_done();
  return 0;
}
