// `cairn sdm store|recall|follow|info|theory`: Kanerva's (1988) sparse distributed memory on CSV rows, as
// Mendes, Crisóstomo & Coimbra (2008) use it for view-sequence robot navigation: store rows (or a route, row t →
// row t+1), recall from noisy cues, follow a route from any view; the theory of the activation; a `cairn demo` step.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <cairn/io.hpp>
#include <cairn/sdm.hpp>

#include "cli_support.hpp"
#include "registry.hpp"

namespace {

using nlohmann::json;

// ---- encodings: CSV rows <-> bit vectors ------------------------------------------------------------------

using AnyEncoder = std::variant<cairn::NaturalBinaryCode, cairn::SortedBinaryCode, cairn::SumCode, cairn::GrayCode>;

struct Encoding {
  std::string name = "binary";  // binary | nbc | sorted | sum | gray | arithmetic
  int bits_per_value = 0;       // 0: the encoding's default (8; 255 for sum)
  std::size_t columns = 0;

  [[nodiscard]] int width() const {
    if (bits_per_value != 0) return bits_per_value;
    return name == "sum" ? 255 : 8;
  }
  [[nodiscard]] AnyEncoder encoder() const {
    if (name == "nbc") return cairn::NaturalBinaryCode(width());
    if (name == "sorted") return cairn::SortedBinaryCode(width());
    if (name == "sum") return cairn::SumCode(255, width());
    if (name == "gray") return cairn::GrayCode(width());
    cairn::throw_invalid_input("cairn sdm", "--encoding", name, "must be binary, nbc, sorted, sum, gray or arithmetic");
  }
  [[nodiscard]] std::size_t bits() const {
    return name == "binary" ? columns : columns * static_cast<std::size_t>(width());
  }
  [[nodiscard]] json to_json() const {
    return {{"encoding", name}, {"bits_per_value", name == "binary" ? 1 : width()}, {"columns", columns}};
  }
  static Encoding from_json(const json& j) {
    Encoding e;
    e.name = j.at("encoding").get<std::string>();
    e.bits_per_value = e.name == "binary" ? 0 : j.at("bits_per_value").get<int>();
    e.columns = j.at("columns").get<std::size_t>();
    return e;
  }

  [[nodiscard]] cairn::BitVector encode(const cairn::io::CsvTable& table, std::size_t row) const {
    if (table.cols != columns) {
      cairn::throw_invalid_input("cairn sdm", table.source + " columns", table.cols,
                                 "must equal the memory's " + std::to_string(columns) + " columns");
    }
    std::vector<int> values(columns);
    for (std::size_t c = 0; c < columns; ++c) {
      const double v = table(row, c);
      const double top = name == "binary" ? 1 : 255;
      if (v != std::round(v) || v < 0 || v > top) {
        cairn::throw_invalid_input(
            "cairn sdm", table.source + " row " + std::to_string(row + 1) + " column " + std::to_string(c + 1), v,
            name == "binary" ? "must be 0 or 1" : "must be an integer in [0, 255]");
      }
      values[c] = static_cast<int>(v);
    }
    if (name == "binary") return cairn::BitVector::from_bits(values);
    return std::visit([&](const auto& e) { return cairn::encode_values(e, values); }, encoder());
  }
  [[nodiscard]] std::vector<double> decode(const cairn::BitVector& bits) const {
    std::vector<double> out;
    if (name == "binary") {
      for (std::size_t i = 0; i < bits.size(); ++i) out.push_back(bits[i] ? 1 : 0);
      return out;
    }
    const std::vector<int> v = std::visit([&](const auto& e) { return cairn::decode_values(e, bits); }, encoder());
    return {v.begin(), v.end()};
  }
};

cairn::io::CsvTable read_rows(const std::string& path) {
  cairn::io::CsvOptions options;
  options.header = cairn::io::CsvHeader::absent;
  auto table = cairn::cli::load_table(path, options);
  if (table.rows == 0) cairn::throw_invalid_input("cairn sdm", "input", "\"" + path + "\"", "has no rows");
  return table;
}

std::vector<double> table_row(const cairn::io::CsvTable& table, std::size_t r) {
  return {table.values.begin() + static_cast<std::ptrdiff_t>(r * table.cols),
          table.values.begin() + static_cast<std::ptrdiff_t>((r + 1) * table.cols)};
}

void write_rows(const std::string& path, const std::vector<std::vector<double>>& rows) {
  auto out = cairn::cli::open_output(path);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << row[c];
    out << '\n';
  }
  out.commit();
}

/// Prints "stored i/T rows" to stderr about once a second during long stores.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), last_(std::chrono::steady_clock::now()) {}
  void step(std::size_t done) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ > std::chrono::seconds(1)) {
      std::cerr << "cairn sdm store: " << done << "/" << total_ << " rows stored\n";
      last_ = now;
    }
  }

 private:
  std::size_t total_;
  std::chrono::steady_clock::time_point last_;
};

// ---- the arithmetic memory: saved with save_arithmetic_sdm; the metadata records the tool's settings (and, for
// a route stored with --sequence, the stored views, so that `follow` can recognise where it is) --------------------

struct ArithmeticFile {
  cairn::ArithmeticSequenceMemory route;  // memory + the stored views (empty views for a memory of items)
  bool sequence = false;
};

bool is_arithmetic_file(const std::string& path) {
  return cairn::sdm_file_kind(path) == cairn::SdmFileKind::arithmetic;
}

ArithmeticFile load_arithmetic(const std::string& path) {
  std::string text;
  auto memory = cairn::load_arithmetic_sdm(path, &text);
  json meta = json::parse(text, nullptr, false);
  if (!meta.is_object() || meta.value("encoding", "") != "arithmetic") {
    cairn::throw_invalid_input("cairn sdm", "--memory", "\"" + path + "\"",
                               "was not written by cairn sdm store (no encoding recorded)");
  }
  const bool sequence = meta.value("sequence", false);
  std::vector<std::vector<int>> views;
  std::vector<unsigned char> ends;
  try {
    views = meta.value("views", std::vector<std::vector<int>>{});
    ends = meta.value("ends", std::vector<unsigned char>{});
  } catch (const json::exception& e) {
    cairn::throw_invalid_input("cairn sdm", "--memory", "\"" + path + "\"",
                               std::string("has unreadable stored views: ") + e.what());
  }
  return {cairn::ArithmeticSequenceMemory(std::move(memory), std::move(views), std::move(ends)), sequence};
}

std::vector<double> as_doubles(const std::vector<int>& v) { return {v.begin(), v.end()}; }

// ---- store -------------------------------------------------------------------------------------------------

struct StoreOptions {
  std::string input, encoding = "binary", counter = "int8", output;
  std::size_t locations = 10000, radius = 0, folds = 1;
  int bits_per_value = 0;
  bool sequence = false;
  std::uint64_t seed = 0;
  double rate = 0.1;
};

template <class Counter>
void store_binary(const StoreOptions& o, const cairn::io::CsvTable& table, const Encoding& encoding) {
  cairn::SdmParameters p;
  p.address_bits = encoding.bits();
  p.locations = o.locations;
  p.radius = o.radius;
  p.seed = o.seed;
  p.averaging_rate = o.rate;
  std::vector<cairn::BitVector> rows;
  rows.reserve(table.rows);
  for (std::size_t r = 0; r < table.rows; ++r) rows.push_back(encoding.encode(table, r));
  json metadata = encoding.to_json();
  metadata["sequence"] = o.sequence;
  double active = 0;
  if (o.sequence) {
    cairn::SequenceMemory<Counter> memory(p, o.folds);
    Progress progress(rows.size());
    memory.store(rows, cairn::Threads{}, [&](std::size_t done) { progress.step(done); });
    for (const auto& row : rows) active += static_cast<double>(memory.memory().activate(row).size());
    cairn::cli::write_output(o.output, [&](std::ostream& out) { cairn::save_sdm(out, memory, metadata.dump()); });
  } else {
    cairn::SparseDistributedMemory<Counter> memory(p);
    Progress progress(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      active += static_cast<double>(memory.write(rows[r], rows[r]).size());
      progress.step(r + 1);
    }
    cairn::cli::write_output(o.output, [&](std::ostream& out) { cairn::save_sdm(out, memory, metadata.dump()); });
  }
  cairn::cli::print_json({{"rows", rows.size()},
                          {"bits", p.address_bits},
                          {"locations", p.locations},
                          {"radius", p.radius},
                          {"mean_active", active / static_cast<double>(rows.size())},
                          {"output", o.output}});
}

void run_store(const StoreOptions& o) {
  if (o.input.empty()) cairn::throw_invalid_input("cairn sdm store", "--input", "is required");
  if (o.output.empty()) cairn::throw_invalid_input("cairn sdm store", "--output", "is required");
  const auto table = read_rows(o.input);
  cairn::cli::check_output_path(o.output, "--output");
  Encoding encoding;
  encoding.name = o.encoding;
  encoding.bits_per_value = o.bits_per_value;
  encoding.columns = table.cols;
  if (o.encoding == "arithmetic") {
    cairn::ArithmeticSdmParameters p;
    p.address_values = table.cols;
    p.locations = o.locations;
    p.radius = o.radius;
    p.learning_rate = o.rate;
    p.seed = o.seed;
    std::vector<std::vector<double>> rows;
    for (std::size_t r = 0; r < table.rows; ++r) rows.push_back(table_row(table, r));
    json metadata{{"encoding", "arithmetic"}, {"columns", table.cols}, {"sequence", o.sequence}};
    double active = 0;
    std::uint64_t writes = 0;
    if (o.sequence) {
      cairn::ArithmeticSequenceMemory route(p);
      route.store(rows);  // validates every row before anything is written
      for (const auto& row : rows) active += static_cast<double>(route.memory().activate(row).size());
      metadata["views"] = route.views();
      metadata["ends"] = route.ends();
      writes = route.memory().writes();
      cairn::cli::write_output(
          o.output, [&](std::ostream& out) { cairn::save_arithmetic_sdm(out, route.memory(), metadata.dump()); });
    } else {
      cairn::ArithmeticSparseDistributedMemory memory(p);
      Progress progress(rows.size());
      for (std::size_t r = 0; r < rows.size(); ++r) {
        active += static_cast<double>(memory.write(rows[r], rows[r]).size());
        progress.step(r + 1);
      }
      writes = memory.writes();
      cairn::cli::write_output(o.output,
                               [&](std::ostream& out) { cairn::save_arithmetic_sdm(out, memory, metadata.dump()); });
    }
    cairn::cli::print_json({{"rows", table.rows},
                            {"values", table.cols},
                            {"locations", o.locations},
                            {"radius", o.radius},
                            {"writes", writes},
                            {"mean_active", active / static_cast<double>(rows.size())},
                            {"output", o.output}});
    return;
  }
  (void)encoding.bits();
  if (o.encoding != "binary") (void)encoding.encoder();  // rejects an unknown name first
  if (o.counter == "int8") return store_binary<std::int8_t>(o, table, encoding);
  if (o.counter == "int16") return store_binary<std::int16_t>(o, table, encoding);
  if (o.counter == "int32") return store_binary<std::int32_t>(o, table, encoding);
  if (o.counter == "float") return store_binary<float>(o, table, encoding);
  cairn::throw_invalid_input("cairn sdm store", "--counter", o.counter, "must be int8, int16, int32 or float");
}

// ---- loading a binary memory of any counter type --------------------------------------------------------------

template <class Run>
void with_counter(cairn::SdmCounterType type, Run&& run) {
  switch (type) {
    case cairn::SdmCounterType::int8:
      return run(std::int8_t{});
    case cairn::SdmCounterType::int16:
      return run(std::int16_t{});
    case cairn::SdmCounterType::int32:
      return run(std::int32_t{});
    case cairn::SdmCounterType::float32:
      return run(float{});
  }
}

Encoding encoding_of(const cairn::SdmFileInfo& info) {
  try {
    return Encoding::from_json(json::parse(info.metadata));
  } catch (const json::exception&) {
    cairn::throw_invalid_input("cairn sdm", "--memory", "was not written by cairn sdm store (no encoding recorded)");
  }
}

// ---- recall ------------------------------------------------------------------------------------------------

struct RecallOptions {
  std::string memory, input, output;
  std::size_t iterate = 1;
};

void run_recall(const RecallOptions& o) {
  if (o.memory.empty() || o.input.empty() || o.output.empty()) {
    cairn::throw_invalid_input("cairn sdm recall", "--memory, --input and --output", "are required");
  }
  if (o.iterate == 0) cairn::throw_invalid_input("cairn sdm recall", "--iterate", 0, "must be >= 1");
  const auto cues = read_rows(o.input);
  std::vector<std::vector<double>> rows;
  double active_total = 0;
  std::size_t min_active = std::numeric_limits<std::size_t>::max();
  std::size_t not_converged = 0;
  if (is_arithmetic_file(o.memory)) {
    const auto f = load_arithmetic(o.memory);
    const auto& memory = f.route.memory();
    std::size_t reads = 0;
    for (std::size_t r = 0; r < cues.rows; ++r) {
      const std::vector<double> cue = table_row(cues, r);
      if (f.sequence) {  // a route: each cue's successor (one read; a successor is not a fixed point)
        const auto read = memory.read(cue);
        ++reads;
        active_total += static_cast<double>(read.active);
        min_active = std::min(min_active, read.active);
        ++not_converged;
        rows.push_back(as_doubles(read.values));
        continue;
      }
      const auto result = memory.recall(cue, {.max_steps = o.iterate});
      reads += result.steps;
      active_total += result.mean_active * static_cast<double>(result.steps);
      min_active = std::min(min_active, result.min_active);
      if (!result.converged()) ++not_converged;
      rows.push_back(as_doubles(result.values));
    }
    active_total /= static_cast<double>(reads);
  } else {
    const auto info = cairn::read_sdm_info(o.memory);
    const Encoding encoding = encoding_of(info);
    std::size_t reads = 0;
    with_counter(info.counter_type, [&](auto counter) {
      using Counter = decltype(counter);
      if (info.folds != 0) {  // a sequence memory: each cue's successor
        const auto memory = cairn::load_sequence_sdm<Counter>(o.memory);
        for (std::size_t r = 0; r < cues.rows; ++r) {
          const std::vector<cairn::BitVector> history{encoding.encode(cues, r)};
          const auto read = memory.predict(history);
          ++reads;
          active_total += static_cast<double>(read.active);
          min_active = std::min(min_active, read.active);
          ++not_converged;  // a successor is not a fixed point
          rows.push_back(encoding.decode(read.bits));
        }
        return;
      }
      const auto memory = cairn::load_sdm<Counter>(o.memory);
      for (std::size_t r = 0; r < cues.rows; ++r) {
        const auto result = memory.recall(encoding.encode(cues, r), {.max_steps = o.iterate});
        reads += result.steps;
        active_total += result.mean_active * static_cast<double>(result.steps);
        min_active = std::min(min_active, result.min_active);
        if (!result.converged()) ++not_converged;
        rows.push_back(encoding.decode(result.bits));
      }
    });
    active_total /= static_cast<double>(reads);
  }
  write_rows(o.output, rows);
  cairn::cli::print_json({{"cues", cues.rows},
                          {"mean_active", active_total},
                          {"min_active", min_active},
                          {"not_converged", not_converged},
                          {"output", o.output}});
}

// ---- follow ------------------------------------------------------------------------------------------------

struct FollowCliOptions {
  std::string memory, cue, output;
  std::size_t max_steps = 1000, lost_distance = 0;
};

std::string stop_name(cairn::FollowStop stop) {
  switch (stop) {
    case cairn::FollowStop::end_of_sequence:
      return "end_of_sequence";
    case cairn::FollowStop::no_active:
      return "lost_no_active_location";
    case cairn::FollowStop::too_far:
      return "lost_too_far_from_every_view";
    case cairn::FollowStop::step_limit:
      return "step_limit";
    case cairn::FollowStop::cycle:
      return "cycle";
  }
  return "unknown";
}

// The followed route as JSON (and its views as CSV when asked): FollowResult or ArithmeticFollowResult.
template <class Result>
void print_path(const Result& result, const std::vector<std::vector<double>>& rows, const std::string& output) {
  json path = json::array();
  for (std::size_t s = 0; s < result.views.size(); ++s) {
    path.push_back(
        {{"step", s},
         {"matched_view",
          result.matched[s] == std::numeric_limits<std::size_t>::max() ? json(nullptr) : json(result.matched[s])},
         {"distance", result.distance[s]},
         {"active", result.active[s]}});
  }
  if (!output.empty()) write_rows(output, rows);
  cairn::cli::print_json({{"steps", result.steps()}, {"stop", stop_name(result.stop)}, {"path", path}});
}

void run_follow(const FollowCliOptions& o) {
  if (o.memory.empty() || o.cue.empty()) {
    cairn::throw_invalid_input("cairn sdm follow", "--memory and --cue", "are required");
  }
  if (is_arithmetic_file(o.memory)) {
    const auto f = load_arithmetic(o.memory);
    if (!f.sequence) {
      cairn::throw_invalid_input("cairn sdm follow", "--memory", "\"" + o.memory + "\"",
                                 "was not stored with --sequence");
    }
    const auto cue = read_rows(o.cue);
    if (cue.cols != f.route.values()) {
      cairn::throw_invalid_input("cairn sdm", cue.source + " columns", cue.cols,
                                 "must equal the memory's " + std::to_string(f.route.values()) + " columns");
    }
    const auto result = f.route.follow(table_row(cue, 0), {.max_steps = o.max_steps, .lost_distance = o.lost_distance});
    std::vector<std::vector<double>> rows;
    for (const auto& v : result.views) rows.push_back(as_doubles(v));
    print_path(result, rows, o.output);
    return;
  }
  const auto info = cairn::read_sdm_info(o.memory);
  if (info.folds == 0) {
    cairn::throw_invalid_input("cairn sdm follow", "--memory", "\"" + o.memory + "\"",
                               "was not stored with --sequence");
  }
  const Encoding encoding = encoding_of(info);
  const auto cue = read_rows(o.cue);
  with_counter(info.counter_type, [&](auto counter) {
    using Counter = decltype(counter);
    const auto memory = cairn::load_sequence_sdm<Counter>(o.memory);
    const auto result =
        memory.follow(encoding.encode(cue, 0), {.max_steps = o.max_steps, .lost_distance = o.lost_distance});
    std::vector<std::vector<double>> rows;
    for (const auto& v : result.views) rows.push_back(encoding.decode(v));
    print_path(result, rows, o.output);
  });
}

// ---- info and theory -------------------------------------------------------------------------------------------

void run_info(const std::string& path) {
  if (path.empty()) cairn::throw_invalid_input("cairn sdm info", "--memory", "is required");
  if (is_arithmetic_file(path)) {
    const auto f = load_arithmetic(path);
    const auto& p = f.route.memory().parameters();
    cairn::cli::print_json({{"format_version", cairn::arithmetic_sdm_format_version},
                            {"encoding", "arithmetic"},
                            {"address_values", p.address_values},
                            {"data_values", p.data_values},
                            {"locations", p.locations},
                            {"radius", p.radius},
                            {"learning_rate", p.learning_rate},
                            {"seed", p.seed},
                            {"sequence", f.sequence},
                            {"items_stored", f.sequence ? f.route.views().size() : f.route.memory().writes()},
                            {"writes", f.route.memory().writes()},
                            {"saturated_counters", 0}});
    return;
  }
  const auto info = cairn::read_sdm_info(path);
  json meta = json::parse(info.metadata, nullptr, false);
  std::size_t saturated = 0;
  with_counter(info.counter_type, [&](auto counter) {
    using Counter = decltype(counter);
    saturated = info.folds != 0 ? cairn::load_sequence_sdm<Counter>(path).memory().saturated_counters()
                                : cairn::load_sdm<Counter>(path).saturated_counters();
  });
  const char* activation[] = {"radius", "nearest", "selected_coordinates"};
  cairn::cli::print_json({{"format_version", info.version},
                          {"counter", std::string(cairn::sdm_counter_type_name(info.counter_type))},
                          {"encoding", meta.is_object() ? meta.value("encoding", "") : ""},
                          {"address_bits", info.parameters.address_bits},
                          {"data_bits", info.parameters.data_bits},
                          {"locations", info.parameters.locations},
                          {"activation", activation[static_cast<int>(info.parameters.activation)]},
                          {"radius", info.parameters.radius},
                          {"seed", info.parameters.seed},
                          {"sequence_folds", info.folds},
                          {"items_stored", info.folds != 0 ? info.views : info.writes},
                          {"saturated_counters", saturated}});
}

void run_theory(int bits, int radius, std::size_t locations) {
  const auto stats = cairn::activation_statistics(bits, radius, locations);
  json overlap = json::array();
  for (int d = 0; d <= std::min(2 * radius, bits); d += 10) {
    overlap.push_back(
        {{"distance", d}, {"expected_shared", cairn::expected_shared_locations(bits, radius, locations, d)}});
  }
  cairn::cli::print_json({{"bits", bits},
                          {"radius", radius},
                          {"locations", locations},
                          {"activation_probability", stats.probability},
                          {"expected_active", stats.expected_active},
                          {"active_sd", stats.active_sd},
                          {"overlap", overlap}});
}

const cairn::cli::RegisterCommand registration{
    60, [](CLI::App& app) {
      auto* sdm = app.add_subcommand("sdm", "Sparse distributed memory (Kanerva 1988): store, recall, follow a route");
      sdm->require_subcommand(1);

      auto s = std::make_shared<StoreOptions>();
      auto* store = sdm->add_subcommand("store", "Store CSV rows (one item per row, no header) in a new memory");
      store->add_option("--input", s->input, "ROWS.csv: 0/1 bits (binary) or byte values 0-255 (other encodings)");
      store->add_option("--encoding", s->encoding, "binary|nbc|sorted|sum|gray|arithmetic (binary)");
      store->add_option("--locations", s->locations, "Hard locations M (10000)");
      store->add_option("--radius", s->radius, "Activation radius: Hamming bits, or L1 for arithmetic (0)");
      store->add_option("--bits-per-value", s->bits_per_value, "Bits per byte value (8; 255 for sum)");
      store->add_option("--counter", s->counter, "int8|int16|int32|float (int8; float = averaging write)");
      store->add_option("--rate", s->rate, "Averaging rate of float counters / learning rate of arithmetic (0.1)");
      store->add_flag("--sequence", s->sequence, "Store row t -> row t+1 (a route) instead of each row at itself");
      store->add_option("--folds", s->folds, "Folds k of a sequence memory (Kanerva's k-fold memory; 1)");
      cairn::cli::add_seed(store, s->seed, "Seed of the hard-location addresses");
      cairn::cli::add_output(store, s->output, "MEM.sdm to write");
      store->callback([s] { run_store(*s); });

      auto r = std::make_shared<RecallOptions>();
      auto* recall =
          sdm->add_subcommand("recall", "Read the memory at each cue row (iterated: auto-associative recall)");
      recall->add_option("--memory", r->memory, "MEM.sdm");
      recall->add_option("--input", r->input, "CUES.csv, in the stored rows' format");
      recall->add_option("--iterate", r->iterate, "Reads per cue, stopping early at a fixed point (1)");
      cairn::cli::add_output(recall, r->output, "OUT.csv: the recalled rows");
      recall->callback([r] { run_recall(*r); });

      auto f = std::make_shared<FollowCliOptions>();
      auto* follow = sdm->add_subcommand("follow", "Follow a stored route from a cue view until its end or lost");
      follow->add_option("--memory", f->memory, "MEM.sdm stored with --sequence");
      follow->add_option("--input,--cue", f->cue, "ROW.csv: one row, the starting view (--cue is the older spelling)");
      follow->add_option("--max-steps", f->max_steps, "Most steps (1000)");
      follow->add_option("--lost-distance", f->lost_distance,
                         "Lost beyond this distance: Hamming bits, or L1 for arithmetic (0 = bits / 4; 255 n / 6)");
      cairn::cli::add_output(follow, f->output, "Write the followed views as CSV");
      follow->callback([f] { run_follow(*f); });

      auto info_path = std::make_shared<std::string>();
      auto* info = sdm->add_subcommand("info", "Parameters, items stored and saturated counters of a memory (JSON)");
      info->add_option("--memory", *info_path, "MEM.sdm");
      info->callback([info_path] { run_info(*info_path); });

      struct TheoryOptions {
        int bits = 1000, radius = 451;
        std::size_t locations = 1000000;
      };
      auto t = std::make_shared<TheoryOptions>();
      auto* theory = sdm->add_subcommand("theory", "Activation probability, expected active count and sphere overlap");
      theory->add_option("--bits", t->bits, "N (1000)");
      theory->add_option("--radius", t->radius, "r (451)");
      theory->add_option("--locations", t->locations, "M (1000000)");
      theory->callback([t] { run_theory(t->bits, t->radius, t->locations); });
    }};

// The demo: a route of 40 views (16 byte values each, a drifting corridor), Gray-coded, stored as a sequence,
// followed from a noisy view.
const cairn::cli::RegisterDemo demo{
    60, "Sparse distributed memory", [](cairn::cli::DemoContext& ctx) {
      cairn::Rng rng(2008);
      const cairn::GrayCode gray(8);
      std::vector<std::vector<int>> views;
      std::vector<int> view(16);
      for (auto& v : view) v = static_cast<int>(cairn::uniform_index(rng, 256));
      for (int t = 0; t < 40; ++t) {
        for (auto& v : view) v = static_cast<int>((v + 7 + static_cast<int>(cairn::uniform_index(rng, 60))) % 256);
        views.push_back(view);
      }
      std::vector<cairn::BitVector> route;
      for (const auto& v : views) route.push_back(cairn::encode_values(gray, v));
      cairn::SdmParameters p;
      p.address_bits = route.front().size();  // 128 bits
      p.locations = 20000;
      p.radius = 48;
      p.seed = 1;
      cairn::SequenceMemory<> memory(p, 1);
      memory.store(route);
      cairn::BitVector cue = route[5];
      for (int i = 0; i < 10; ++i) cue.flip(static_cast<std::size_t>(cairn::uniform_index(rng, cue.size())));
      const auto result = memory.follow(cue);
      const auto stats = cairn::activation_statistics(128, 48, 20000);
      ctx.out << "route of 40 views (16 bytes, Gray code, N = 128), M = 20000, r = 48: theory " << stats.expected_active
              << " active per address\n";
      ctx.out << "followed from view 5 with 10 flipped bits: " << result.steps() << " steps, stopped at view "
              << result.matched.back() << " (" << stop_name(result.stop) << ")\n";
      const std::string path = cairn::cli::output_path(ctx.output_dir, "sdm_route.sdm");
      cairn::cli::write_output(path, [&](std::ostream& out) {
        cairn::save_sdm(out, memory, Encoding{"gray", 8, 16}.to_json().dump());
      });
      ctx.out << "memory saved to " << path << " (" << cairn::read_sdm_info(path).views << " views)\n";
    }};

}  // namespace
