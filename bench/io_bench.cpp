// CSV reading and writing throughput on 10^6 x 16 random doubles held in memory, against references measured
// in the same run: a plain strtod loop and a raw std::from_chars loop over the same buffer (no checks, writing
// into an output allocated once outside the timing, so they pay no page faults while parse_csv allocates its
// table every time), one memchr pass over the buffer (the memory floor), and snprintf("%.17g") for writing.
// The ratios are printed after the table.
#include <benchmark/benchmark.h>

#include <cairn/core/random.hpp>
#include <cairn/io/csv.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace {

constexpr std::size_t bench_rows = 1'000'000;
constexpr std::size_t bench_cols = 16;

/// Doubles of both signs over a few orders of magnitude, written in the shortest exact form (~19 bytes each).
struct Data {
  std::vector<double> values;
  std::vector<std::string> names;
  std::string full;    // shortest round-trip digits (up to 17 significant)
  std::string short_;  // 6 significant digits, like typical sensor logs
};

const Data& data() {
  static const Data d = [] {
    Data out;
    cairn::Rng rng(12345);
    out.values.resize(bench_rows * bench_cols);
    for (double& v : out.values) v = cairn::standard_normal(rng) * std::pow(10.0, cairn::uniform01(rng) * 6 - 3);
    for (std::size_t c = 0; c < bench_cols; ++c) out.names.push_back(std::string("f").append(std::to_string(c)));
    std::ostringstream full;
    cairn::io::write_csv(full, out.names, out.values);
    out.full = full.str();
    std::string s;
    s.reserve(out.values.size() * 12);
    for (std::size_t c = 0; c < bench_cols; ++c) {
      if (c > 0) s.push_back(',');
      s.append(out.names[c]);
    }
    s.push_back('\n');
    char text[64];
    for (std::size_t i = 0; i < out.values.size(); ++i) {
      const int n = std::snprintf(text, sizeof text, "%.6g", out.values[i]);
      s.append(text, static_cast<std::size_t>(n)).push_back((i + 1) % bench_cols == 0 ? '\n' : ',');
    }
    out.short_ = std::move(s);
    return out;
  }();
  return d;
}

void set_counters(benchmark::State& state, std::size_t bytes) {
  const auto values = static_cast<double>(bench_rows * bench_cols);
  state.counters["values/s"] = benchmark::Counter(values, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB/s"] =
      benchmark::Counter(static_cast<double>(bytes) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

const std::string& text_for(benchmark::State& state) { return state.range(0) == 0 ? data().full : data().short_; }

void BM_parse_csv(benchmark::State& state) {
  const std::string& text = text_for(state);
  for (auto _ : state) {
    cairn::io::CsvTable table = cairn::io::parse_csv(text);
    benchmark::DoNotOptimize(table.values.data());
    if (table.rows != bench_rows || table.cols != bench_cols) state.SkipWithError("wrong shape");
  }
  set_counters(state, text.size());
}

/// Reference: strtod over the same text, no validation (skips one byte after each number).
void BM_strtod_reference(benchmark::State& state) {
  const std::string& text = text_for(state);
  const char* body = text.c_str() + text.find('\n') + 1;
  std::vector<double> values(bench_rows * bench_cols);  // allocated and touched once, outside the timing
  for (auto _ : state) {
    const char* p = body;
    const char* end = text.c_str() + text.size();
    std::size_t i = 0;
    while (p < end && i < values.size()) {
      char* stop = nullptr;
      values[i++] = std::strtod(p, &stop);
      p = stop + 1;
    }
    benchmark::DoNotOptimize(values.data());
    if (i != values.size()) state.SkipWithError("wrong count");
  }
  set_counters(state, text.size());
}

/// Reference: raw std::from_chars over the same text, no validation.
void BM_from_chars_reference(benchmark::State& state) {
  const std::string& text = text_for(state);
  const char* body = text.c_str() + text.find('\n') + 1;
  std::vector<double> values(bench_rows * bench_cols);  // allocated and touched once, outside the timing
  for (auto _ : state) {
    const char* p = body;
    const char* end = text.c_str() + text.size();
    std::size_t i = 0;
    while (p < end && i < values.size()) p = std::from_chars(p, end, values[i++]).ptr + 1;
    benchmark::DoNotOptimize(values.data());
    if (i != values.size()) state.SkipWithError("wrong count");
  }
  set_counters(state, text.size());
}

/// Reference: one memchr pass over the buffer counting lines (what touching every byte costs).
void BM_memchr_pass(benchmark::State& state) {
  const std::string& text = text_for(state);
  for (auto _ : state) {
    std::size_t lines = 0;
    const char* p = text.data();
    const char* end = p + text.size();
    while ((p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)))) != nullptr) {
      ++lines;
      ++p;
    }
    benchmark::DoNotOptimize(lines);
  }
  set_counters(state, text.size());
}

/// A stream that only counts what is written, so writing benchmarks measure formatting, not allocation.
class CountingBuffer : public std::streambuf {
 public:
  std::size_t count = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    count += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type ch) override {
    ++count;
    return ch;
  }
};

void BM_write_csv(benchmark::State& state) {
  const Data& d = data();
  std::size_t bytes = 0;
  for (auto _ : state) {
    CountingBuffer buffer;
    std::ostream out(&buffer);
    cairn::io::write_csv(out, d.names, d.values);
    bytes = buffer.count;
    benchmark::DoNotOptimize(bytes);
  }
  set_counters(state, bytes);
}

/// Reference: snprintf("%.17g") into a buffer (also round-trips, but longer text).
void BM_snprintf_reference(benchmark::State& state) {
  const Data& d = data();
  std::size_t bytes = 0;
  std::string buffer;
  for (auto _ : state) {
    CountingBuffer sink;
    buffer.clear();
    char text[64];
    for (std::size_t i = 0; i < d.values.size(); ++i) {
      const int n = std::snprintf(text, sizeof text, "%.17g", d.values[i]);
      buffer.append(text, static_cast<std::size_t>(n)).push_back((i + 1) % bench_cols == 0 ? '\n' : ',');
      if (buffer.size() >= (1 << 16)) {
        sink.sputn(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
      }
    }
    sink.sputn(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    bytes = sink.count;
    benchmark::DoNotOptimize(bytes);
  }
  set_counters(state, bytes);
}

// Arg 0: full-precision text; 1: 6 significant digits.
BENCHMARK(BM_parse_csv)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_strtod_reference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_from_chars_reference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_memchr_pass)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_write_csv)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_snprintf_reference)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The console table, plus each benchmark's real time (the median when run with repetitions) for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> milliseconds;      // real time
  std::map<std::string, double> cpu_milliseconds;  // CPU time: steadier when the machine is shared

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const std::string name = run.run_name.str();
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (median || (run.run_type == Run::RT_Iteration && run.repetitions <= 1)) {
        milliseconds[name] = run.GetAdjustedRealTime();
        cpu_milliseconds[name] = run.GetAdjustedCPUTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

void print_ratio(const RatioReporter& r, const std::string& what, const std::string& a, const std::string& b) {
  const auto ia = r.milliseconds.find(a), ib = r.milliseconds.find(b);
  if (ia == r.milliseconds.end() || ib == r.milliseconds.end()) return;
  const double ca = r.cpu_milliseconds.at(a), cb = r.cpu_milliseconds.at(b);
  std::printf("  %-48s real %6.3f (%7.1f vs %7.1f ms)  cpu %6.3f (%7.1f vs %7.1f ms)\n", what.c_str(),
              ia->second / ib->second, ia->second, ib->second, ca / cb, ca, cb);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("io_bench: %zu x %zu doubles; full-precision text %.1f MB, 6-digit text %.1f MB\n", bench_rows,
              bench_cols, static_cast<double>(data().full.size()) / 1e6,
              static_cast<double>(data().short_.size()) / 1e6);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nTime ratios (lower is better for cairn):\n");
  for (const char* arg : {"0", "1"}) {
    const std::string suffix = std::string("/") + arg + "/real_time";
    const std::string kind = arg[0] == '0' ? " [full precision]" : " [6 digits]";
    print_ratio(reporter, "parse_csv / strtod loop" + kind, "BM_parse_csv" + suffix, "BM_strtod_reference" + suffix);
    print_ratio(reporter, "parse_csv / raw from_chars loop" + kind, "BM_parse_csv" + suffix,
                "BM_from_chars_reference" + suffix);
    print_ratio(reporter, "parse_csv / one memchr pass" + kind, "BM_parse_csv" + suffix, "BM_memchr_pass" + suffix);
  }
  print_ratio(reporter, "write_csv / snprintf(%.17g)", "BM_write_csv/real_time", "BM_snprintf_reference/real_time");
  benchmark::Shutdown();
  return 0;
}
