// How the `cairn` tool's parts plug in: each component's file registers its subcommands and its part of
// `cairn demo` with a static object, so adding a component touches no shared file.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cairn::cli {

/// What a demo step gets: where to print, where the bundled data is, where to write its files.
struct DemoContext {
  std::ostream& out;
  std::filesystem::path data_dir;
  std::filesystem::path output_dir;
};

struct CommandEntry {
  int order;
  std::function<void(CLI::App&)> add;
};

struct DemoEntry {
  int order;
  std::string title;
  std::function<void(DemoContext&)> run;
};

inline std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

inline std::vector<DemoEntry>& demo_registry() {
  static std::vector<DemoEntry> entries;
  return entries;
}

/// `static RegisterCommand reg{20, [](CLI::App& app) { ... app.add_subcommand(...) ... }};`
/// `order` fixes the position in `cairn --help` (lower first).
struct RegisterCommand {
  RegisterCommand(int order, std::function<void(CLI::App&)> add) {
    command_registry().push_back({order, std::move(add)});
  }
};

/// `static RegisterDemo reg{20, "ROC/AUC", [](DemoContext& ctx) { ... }};` — one step of `cairn demo`.
struct RegisterDemo {
  RegisterDemo(int order, std::string title, std::function<void(DemoContext&)> run) {
    demo_registry().push_back({order, std::move(title), std::move(run)});
  }
};

}  // namespace cairn::cli
