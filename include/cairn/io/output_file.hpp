// An output file that is written whole or not at all: the bytes go to a temporary file beside the target, and
// commit() renames it into place. A run that is killed, fails or throws leaves the previous file intact.
#pragma once

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

#include "cairn/core/error.hpp"

namespace cairn::io {

/// A file that could be opened but not written completely (disk full, I/O error, a failed rename). Not bad
/// input, so not an invalid_input: the tool reports it with exit code 1.
class output_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output stream for `path` that replaces the file only when complete.
///
/// - A regular file (or a path that does not exist yet): the stream writes `.NAME.tmp-PID-N` in the same folder;
///   commit() flushes and closes it and renames it over `path` (atomic on POSIX file systems). Destroyed without
///   commit — an exception, an early return, a kill — the temporary is removed and `path` is untouched (after
///   SIGKILL the temporary itself remains, named so that it cannot be mistaken for the output).
/// - `-`: standard output; commit() flushes it and checks for errors.
/// - Anything else that exists (`/dev/null`, `/dev/full`, a FIFO, a terminal): written directly, checked at commit().
///
/// Throws cairn::invalid_input (naming `what`, e.g. "--output") when the file cannot be created — a missing folder,
/// no permission, a directory as the path — and io::output_error when commit() finds the data was not written.
/// Not thread-safe; one writer per object.
class OutputFile : public std::ostream {
 public:
  OutputFile(std::filesystem::path path, std::string function, std::string what = "file")
      : std::ostream(nullptr), path_(std::move(path)), function_(std::move(function)), what_(std::move(what)) {
    if (path_ == "-") {
      rdbuf(std::cout.rdbuf());
      return;
    }
    std::error_code ec;
    const auto status = std::filesystem::status(path_, ec);
    if (std::filesystem::is_directory(status)) fail_open("is a directory");
    const bool special = std::filesystem::exists(status) && !std::filesystem::is_regular_file(status);
    if (special) {
      target_ = path_;
    } else {
      const auto folder = path_.parent_path();
      if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) fail_open("its folder does not exist");
      static std::atomic<unsigned> counter{0};
      temporary_ = folder / ("." + path_.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1)));
      target_ = temporary_;
    }
    if (!buffer_.open(target_, std::ios::out | std::ios::binary | std::ios::trunc)) {
      const int error = errno;
      temporary_.clear();
      fail_open(std::string("cannot be opened for writing (") + std::strerror(error) + ")");
    }
    rdbuf(&buffer_);
  }

  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  ~OutputFile() override {
    if (committed_) return;
    if (buffer_.is_open()) buffer_.close();
    if (!temporary_.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temporary_, ignored);
    }
  }

  /// The path the data ends up at.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

  /// Finishes the file: flushes, closes, and renames the temporary over the target. Throws io::output_error
  /// naming the path when any write failed; the temporary is then removed and the previous file is untouched.
  void commit() {
    if (committed_) return;
    flush();
    bool ok = !fail();
    int error = errno;
    if (buffer_.is_open()) {
      if (buffer_.close() == nullptr) {
        ok = false;
        error = errno;
      }
    }
    if (!ok) {
      fail_write(std::strerror(error));
    }
    if (!temporary_.empty()) {
      std::error_code ec;
      std::filesystem::rename(temporary_, path_, ec);
      if (ec) fail_write("cannot replace it: " + ec.message());
    }
    committed_ = true;
  }

 private:
  [[noreturn]] void fail_open(const std::string& problem) {
    throw_invalid_input(function_, what_, "\"" + path_.string() + "\"", problem);
  }

  [[noreturn]] void fail_write(const std::string& reason) {
    if (!temporary_.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temporary_, ignored);
      temporary_.clear();
    }
    committed_ = true;  // nothing left to clean up
    const std::string where = path_ == "-" ? std::string("standard output") : what_ + " \"" + path_.string() + "\"";
    throw output_error(function_ + ": " + where + " could not be written (" + reason + ")");
  }

  std::filesystem::path path_, target_, temporary_;
  std::string function_, what_;
  std::filebuf buffer_;
  bool committed_ = false;
};

}  // namespace cairn::io
