// The options every `cairn` subcommand spells the same way (--input, --output, --delimiter, --exclude, --threads,
// --seed, --quiet, --max-memory), their parsing and checks in one place; the subcommand's name for messages
// ("cairn roc: …"), notes on stderr, "did you mean" suggestions and escaping of echoed text.
#pragma once

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <cairn/core/error.hpp>
#include <cairn/core/limits.hpp>
#include <cairn/core/parallel.hpp>

namespace cairn::cli {

/// What the whole run shares: the subcommand's name for messages, --quiet and --delimiter (every CSV file a
/// subcommand reads uses that delimiter). Set by run() before the subcommand runs.
struct RunState {
  std::string command = "cairn";
  bool quiet = false;
  char delimiter = ',';
  std::vector<std::string> notes_when_done;  ///< note_when_done's notes, printed once the subcommand succeeded
};

inline RunState& run_state() {
  static RunState state;
  return state;
}

/// "cairn roc compare" for the App of `roc compare`.
inline std::string command_name(const CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::App* a = app; a != nullptr && a->get_parent() != nullptr; a = a->get_parent()) {
    names.push_back(a->get_name());
  }
  std::string out = "cairn";
  for (auto it = names.rbegin(); it != names.rend(); ++it) out += " " + *it;
  return out;
}

/// The running subcommand's name, "cairn kmeans" (just "cairn" before one is known).
inline const std::string& command() { return run_state().command; }

/// Prints "cairn <subcommand>: note: TEXT" on stderr unless --quiet.
inline void note(std::string_view text) {
  if (!run_state().quiet) std::cerr << command() << ": note: " << text << '\n';
}

/// A note printed only when the subcommand succeeds (after its results), so that an error stays one line: a
/// choice the subcommand made for the user (`cairn roc --direction auto`). Nothing under --quiet.
inline void note_when_done(std::string text) {
  if (!run_state().quiet) run_state().notes_when_done.push_back(command() + ": note: " + std::move(text));
}

/// Prints the notes of note_when_done (run() calls it after a successful subcommand).
inline void flush_notes_when_done() {
  for (const auto& n : run_state().notes_when_done) std::cerr << n << '\n';
  run_state().notes_when_done.clear();
}

/// Text echoed in a message with control bytes escaped: tab, line breaks and NUL as \t \n \r \0, other bytes
/// below 0x20 and DEL as \xNN, so that a cell never reaches the terminal raw nor cuts the message at a NUL.
inline std::string escape_for_message(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\t') {
      out += "\\t";
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\r') {
      out += "\\r";
    } else if (ch == '\0') {
      out += "\\0";
    } else if (byte < 0x20 || byte == 0x7f) {
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 0xf];
    } else {
      out += ch;
    }
  }
  return out;
}

/// Levenshtein distance (insertions, deletions, substitutions), case-insensitive. O(|a| |b|).
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// The candidate nearest to `word` when it is close enough to be a likely misspelling (at most a third of its
/// length, at least 1, at most 3 edits; the first of equally near ones); empty when none is.
inline std::string nearest_name(std::string_view word, const std::vector<std::string>& candidates) {
  const std::size_t allowed = std::clamp<std::size_t>(word.size() / 3, 1, 3);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

/// "; did you mean \"x\"?" when nearest_name finds one, else "".
inline std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string best = nearest_name(word, candidates);
  return best.empty() ? std::string() : "; did you mean \"" + best + "\"?";
}

/// Parses a whole decimal number (digits only; "-1" and "0x10" are errors, never a wrap or another base) in
/// [lo, hi]. Throws cairn::invalid_input "cairn <subcommand>: OPTION = VALUE: must be …" in the user's words.
inline unsigned long long parse_count(std::string_view text, std::string_view option, unsigned long long lo,
                                      unsigned long long hi) {
  const std::string value = "\"" + escape_for_message(text) + "\"";
  const auto range = [&] {
    if (hi == std::numeric_limits<unsigned long long>::max()) return "a whole number >= " + std::to_string(lo);
    return "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  };
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    throw_invalid_input(command(), option, value, "must be " + range());
  }
  unsigned long long n = 0;
  for (const char c : text) {
    const auto digit = static_cast<unsigned long long>(c - '0');
    if (n > (std::numeric_limits<unsigned long long>::max() - digit) / 10) {
      throw_invalid_input(command(), option, value, "is too large; must be " + range());
    }
    n = n * 10 + digit;
  }
  if (n < lo || n > hi) throw_invalid_input(command(), option, value, "must be " + range());
  return n;
}

/// A validator for an integer option: the value must be a whole decimal number in [lo, hi] (parse_count).
inline CLI::Validator count_in(std::string option, unsigned long long lo,
                               unsigned long long hi = std::numeric_limits<unsigned long long>::max()) {
  return CLI::Validator(
      [option, lo, hi](std::string& text) {
        (void)parse_count(text, option, lo, hi);
        return std::string();
      },
      "");
}

/// A validator for a signed integer option: an optional '-' then decimal digits (no other base).
inline CLI::Validator decimal_integer(std::string option) {
  return CLI::Validator(
      [option](std::string& text) {
        std::string_view digits = text;
        if (!digits.empty() && digits.front() == '-') digits.remove_prefix(1);
        if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
          throw_invalid_input(command(), option, "\"" + escape_for_message(text) + "\"", "must be a whole number");
        }
        return std::string();
      },
      "");
}

/// The bounds of a few counts, the same in flags and in parameter files.
inline constexpr unsigned long long max_passes = 1000;                   ///< pruning passes (1 … 1000)
inline constexpr unsigned long long max_bootstrap_replicates = 1000000;  ///< --bootstrap (0 … 10⁶)
inline constexpr unsigned long long max_evaluations = 10000000;          ///< training evaluations (1 … 10⁷)

/// --input FILE ("-" = standard input).
inline CLI::Option* add_input(CLI::App* cmd, std::string& target, const std::string& help, bool required = true) {
  auto* option = cmd->add_option("--input", target, help + " (\"-\" = standard input)");
  if (required) option->required();
  return option;
}

/// --output FILE ("-" = standard output, never a file named "-").
inline CLI::Option* add_output(CLI::App* cmd, std::string& target, const std::string& help) {
  return cmd->add_option("--output", target, help + " (\"-\" = standard output)");
}

/// True when `path` means standard output: "-", or empty where a subcommand's default is standard output.
inline bool is_stdout(const std::string& path) { return path.empty() || path == "-"; }

/// --exclude A,B: columns left out of the features (names or 0-based numbers).
inline CLI::Option* add_exclude(CLI::App* cmd, std::vector<std::string>& target,
                                const std::string& help =
                                    "Columns to leave out (names or 0-based numbers, comma-"
                                    "separated), e.g. a label column; they may hold text") {
  return cmd->add_option("--exclude", target, help)->delimiter(',');
}

/// --threads N: 0 = all hardware threads; more than the hardware has is capped with a note (results never
/// depend on the count).
inline CLI::Option* add_threads(CLI::App* cmd, int& target,
                                const std::string& help = "Threads (0 = all; results do not depend on it)") {
  return cmd
      ->add_option_function<std::string>(
          "--threads",
          [&target, cmd](const std::string& text) {
            const std::string saved = run_state().command;
            run_state().command = command_name(cmd);
            const auto n = parse_count(text, "--threads", 0, std::numeric_limits<unsigned long long>::max());
            const auto hardware = static_cast<unsigned long long>(cairn::hardware_threads());
            if (n > hardware) {
              note("--threads " + text + " is more than the " + std::to_string(hardware) +
                   " hardware threads of this machine; using " + std::to_string(hardware));
            }
            target = static_cast<int>(std::min(n, hardware));
            run_state().command = saved;
          },
          help)
      ->type_name("N");
}

/// --seed S: a whole number 0 … 2⁶⁴ − 1 (negative is an error, not a wrap).
inline CLI::Option* add_seed(CLI::App* cmd, std::uint64_t& target, const std::string& help) {
  return cmd->add_option("--seed", target, help)->capture_default_str();
}

/// "," → ','; "\t", "tab", a real tab → '\t'; ";" and any other single punctuation character as it is.
inline char parse_delimiter(const std::string& text) {
  if (text == "\\t" || text == "tab" || text == "\t") return '\t';
  if (text == "comma") return ',';
  if (text == "semicolon") return ';';
  if (text.size() == 1) {
    const char d = text[0];
    const bool bad = d == '"' || d == '\n' || d == '\r' || d == '+' || d == '-' || d == '.' || d == ' ' ||
                     (d >= '0' && d <= '9') || (d >= 'a' && d <= 'z') || (d >= 'A' && d <= 'Z');
    if (!bad) return d;
  }
  throw_invalid_input(command(), "--delimiter", "\"" + escape_for_message(text) + "\"",
                      "must be one character such as , or ; or \\t (tab)");
}

/// --delimiter C for every CSV file the subcommand reads (default ",").
inline CLI::Option* add_delimiter(CLI::App* cmd) {
  return cmd
      ->add_option_function<std::string>(
          "--delimiter", [](const std::string& text) { run_state().delimiter = parse_delimiter(text); },
          "Field separator of the CSV input: , (default), ; or \\t (tab)")
      ->type_name("C");
}

/// Progress of long work on stderr, "cairn train: evaluation 412/1500, 0:07 left", redrawn in place at most four
/// times a second — only when stderr is a terminal and not under --quiet (nothing at all otherwise).
class Progress {
 public:
  Progress(std::string what, std::size_t total)
      : what_(std::move(what)),
        total_(total),
        active_(!run_state().quiet && ::isatty(2) == 1),
        start_(std::chrono::steady_clock::now()) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { finish(); }

  [[nodiscard]] bool active() const noexcept { return active_; }

  /// `done` of the total are done; `detail` is shown after the estimate.
  void update(std::size_t done, const std::string& detail = {}) {
    if (!active_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(250) && done < total_) return;
    last_ = now;
    shown_ = true;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::string line = command() + ": " + what_ + " " + std::to_string(done) + "/" + std::to_string(total_);
    if (done > 0 && done < total_) {
      const auto left =
          static_cast<long long>(elapsed / static_cast<double>(done) * static_cast<double>(total_ - done));
      const std::string seconds = std::to_string(left % 60);
      line += ", " + std::to_string(left / 60) + ":" + (seconds.size() < 2 ? "0" : "") + seconds + " left";
    }
    if (!detail.empty()) line += ", " + detail;
    std::cerr << '\r' << line << "\x1b[K" << std::flush;
  }

  /// Ends the progress line (a newline when one was drawn).
  void finish() {
    if (active_ && shown_) std::cerr << '\n' << std::flush;
    shown_ = false;
    active_ = false;
  }

 private:
  std::string what_;
  std::size_t total_;
  bool active_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
};

/// "4G", "500M", "64k", "1.5G", "1000" (bytes); K M G T are decimal (10³ …), KiB MiB GiB TiB binary (2¹⁰ …), a
/// trailing "B" optional. Throws invalid_input for anything else or a size of 0.
inline std::size_t parse_bytes(const std::string& text) {
  std::string_view t = text;
  std::size_t digits = 0;
  while (digits < t.size() && ((t[digits] >= '0' && t[digits] <= '9') || t[digits] == '.')) ++digits;
  std::string_view unit = t.substr(digits);
  double multiplier = 1;
  const auto is = [&](std::initializer_list<std::string_view> names) {
    return std::any_of(names.begin(), names.end(), [&](std::string_view n) {
      return unit.size() == n.size() && std::equal(unit.begin(), unit.end(), n.begin(), [](char a, char b) {
               return (a >= 'a' && a <= 'z' ? static_cast<char>(a - 'a' + 'A') : a) == b;
             });
    });
  };
  if (unit.empty() || is({"B"}))
    multiplier = 1;
  else if (is({"K", "KB"}))
    multiplier = 1e3;
  else if (is({"M", "MB"}))
    multiplier = 1e6;
  else if (is({"G", "GB"}))
    multiplier = 1e9;
  else if (is({"T", "TB"}))
    multiplier = 1e12;
  else if (is({"KIB"}))
    multiplier = 1024.0;
  else if (is({"MIB"}))
    multiplier = 1024.0 * 1024.0;
  else if (is({"GIB"}))
    multiplier = 1024.0 * 1024.0 * 1024.0;
  else if (is({"TIB"}))
    multiplier = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else
    multiplier = -1;
  double number = -1;
  if (digits > 0 && multiplier > 0) {
    const std::string head(t.substr(0, digits));
    char* stop = nullptr;
    number = std::strtod(head.c_str(), &stop);
    if (stop != head.c_str() + head.size()) number = -1;
  }
  const double bytes = number * multiplier;
  if (number < 0 || multiplier < 0 || !(bytes >= 1.0) || bytes >= 1.8e19) {
    throw_invalid_input(command(), "--max-memory", "\"" + escape_for_message(text) + "\"",
                        "must be a size such as 4G, 500M or 1000000 (bytes; K M G T = 10^3 ... 10^12, KiB MiB GiB = "
                        "2^10 ...)");
  }
  return static_cast<std::size_t>(bytes);
}

/// Adds to every subcommand under `app` what the grammar gives all of them: --quiet, --delimiter where a CSV
/// input is read (an --input, --features, --counts or --cue option), and strict whole-number parsing for every
/// integer option (CLI11 alone would wrap "-1" into 2⁶⁴ − 1 and read "010" as octal).
inline void apply_common_grammar(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    for (CLI::Option* option : sub->get_options()) {
      const std::string type = option->get_type_name();
      const std::string name = option->get_name(false, true);
      if (type == "UINT") option->check(count_in(name, 0));
      if (type == "INT") option->check(decimal_integer(name));
    }
    if (sub->get_option_no_throw("--max-memory") == nullptr) {
      sub->add_option_function<std::string>(
             "--max-memory",
             [sub](const std::string& text) {
               run_state().command = command_name(sub);
               cairn::set_memory_limit(parse_bytes(text));
             },
             "Largest buffer the input may need, e.g. 4G or 500M (default: the machine's memory); past it, an error "
             "naming the size")
          ->type_name("BYTES");
    }
    if (sub->get_option_no_throw("--quiet") == nullptr) {
      sub->add_flag("--quiet", run_state().quiet, "No notes, warnings or progress on stderr");
    }
    const bool reads_csv = sub->get_option_no_throw("--input") != nullptr ||
                           sub->get_option_no_throw("--counts") != nullptr ||
                           sub->get_option_no_throw("--cue") != nullptr;
    if (reads_csv && sub->get_option_no_throw("--delimiter") == nullptr) add_delimiter(sub);
    apply_common_grammar(*sub);
  }
}

}  // namespace cairn::cli
