// `cairn demo`: the tour of every component on bundled data.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>

#include <cairn/core/error.hpp>

#include "registry.hpp"

namespace {

/// Where the bundled data is: beside an installed tool, `<prefix>/share/cairn/data` (the install puts it there);
/// otherwise the source tree the tool was built from.
std::string default_data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "cairn" / "data";
    if (std::filesystem::is_directory(installed, ec)) return installed.string();
  }
  return CAIRN_SOURCE_DIR "/examples/data";
}

struct DemoOptions {
  std::string data_dir = default_data_dir();
  std::string output_dir = "cairn-demo";
};

void run_demo(const DemoOptions& options) {
  auto& demos = cairn::cli::demo_registry();
  std::stable_sort(demos.begin(), demos.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::error_code ec;
  if (std::filesystem::exists(options.output_dir, ec) && !std::filesystem::is_directory(options.output_dir, ec)) {
    cairn::throw_invalid_input("cairn demo", "--output-dir", "\"" + options.output_dir + "\"",
                               "is a file, not a folder");
  }
  std::filesystem::create_directories(options.output_dir, ec);
  if (ec) {
    cairn::throw_invalid_input("cairn demo", "--output-dir", "\"" + options.output_dir + "\"",
                               "cannot be created (" + ec.message() + ")");
  }
  cairn::cli::DemoContext context{std::cout, options.data_dir, options.output_dir};
  std::cout << "cairn demo: " << demos.size() << " component" << (demos.size() == 1 ? "" : "s") << ", data from "
            << options.data_dir << ", files written to " << options.output_dir << "\n";
  for (const auto& demo : demos) {
    std::cout << "\n== " << demo.title << " ==\n";
    demo.run(context);
  }
  std::cout << "\ncairn demo: done\n";
}

const cairn::cli::RegisterCommand registration{
    0, [](CLI::App& app) {
      auto options = std::make_shared<DemoOptions>();
      auto* demo = app.add_subcommand("demo", "Tour of the components on bundled data");
      demo->add_option("--data-dir", options->data_dir, "Folder with the bundled data")
          ->check(CLI::ExistingDirectory)
          ->capture_default_str();
      demo->add_option("--output-dir", options->output_dir, "Folder for the files the tour writes (plots, CSV)");
      demo->callback([options] { run_demo(*options); });
    }};

}  // namespace
