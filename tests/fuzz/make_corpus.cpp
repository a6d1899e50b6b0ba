// Writes the seed corpora of the fuzz targets: valid SDM, arithmetic SDM and vocabulary files saved by the library's
// own save functions (each once as is and once with the "repair CRCs" mode byte), the CSV rules of docs/cli.md as
// small files, numbers at the edges of the parser, parameter JSON files and tool command lines.
// Usage: cairn_fuzz_make_corpus tests/fuzz/corpus   (overwrites the seed_* files, leaves crash_* regression inputs)
#include <cairn/sdm/arithmetic_persistence.hpp>
#include <cairn/sdm/persistence.hpp>
#include <cairn/vocab/persistence.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

fs::path root;

void put(const std::string& target, const std::string& name, const std::string& bytes) {
  const fs::path dir = root / target;
  fs::create_directories(dir);
  std::ofstream out(dir / ("seed_" + name), std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// A binary file twice: mode byte 0 (as is) and mode byte 1 (the target rewrites the CRCs after mutating).
void put_binary(const std::string& target, const std::string& name, const std::string& file) {
  put(target, name, std::string(1, '\0') + file);
  put(target, name + "_repair", std::string(1, '\1') + file);
}

cairn::BitVector pattern(std::size_t bits, std::uint64_t seed) {
  cairn::BitVector v(bits);
  for (std::size_t i = 0; i < bits; ++i) {
    if (((seed >> (i % 61)) ^ (i * 7)) & 1U) v.set(i, true);
  }
  return v;
}

template <class Counter>
void sdm_files(const std::string& name, cairn::SdmParameters p) {
  cairn::SparseDistributedMemory<Counter> memory(p);
  for (std::uint64_t k = 0; k < 3; ++k) {
    (void)memory.write(pattern(p.address_bits, k + 1), pattern(memory.data_bits(), k + 11));
  }
  std::ostringstream out;
  cairn::save_sdm(out, memory, "encoding: fuzz seed " + name);
  put_binary("sdm_file", name, out.str());
}

void sdm_corpus() {
  cairn::SdmParameters p;
  p.address_bits = 64;
  p.locations = 8;
  p.radius = 30;
  sdm_files<std::int8_t>("radius_int8", p);
  sdm_files<std::int16_t>("radius_int16", p);
  sdm_files<std::int32_t>("radius_int32", p);
  cairn::SdmParameters f = p;
  f.address_bits = 70;  // a partial last word
  f.data_bits = 5;
  sdm_files<float>("radius_float_70bits", f);
  cairn::SdmParameters near = p;
  near.activation = cairn::SdmActivation::nearest;
  near.nearest = 3;
  sdm_files<std::int8_t>("nearest", near);
  cairn::SdmParameters sel = p;
  sel.activation = cairn::SdmActivation::selected_coordinates;
  sel.selected_coordinates = 2;
  sdm_files<std::int8_t>("selected", sel);

  cairn::SdmParameters s = p;
  s.address_bits = 40;
  cairn::SequenceMemory<std::int8_t> sequence(s, 2);
  std::vector<cairn::BitVector> route;
  for (std::uint64_t k = 0; k < 4; ++k) route.push_back(pattern(40, k + 3));
  sequence.store(route);
  std::ostringstream out;
  cairn::save_sdm(out, sequence, "a route of 4 views");
  put_binary("sdm_file", "sequence", out.str());
}

void arithmetic_corpus() {
  cairn::ArithmeticSdmParameters p;
  p.address_values = 4;
  p.locations = 6;
  p.radius = 300;
  p.learning_rate = 0.5;
  cairn::ArithmeticSparseDistributedMemory memory(p);
  (void)memory.write(std::vector<int>{10, 200, 30, 40}, std::vector<int>{1, 2, 3, 4});
  (void)memory.write(std::vector<int>{100, 100, 100, 100}, std::vector<int>{5, 6, 7, 8});
  std::ostringstream out;
  cairn::save_arithmetic_sdm(out, memory, "arithmetic seed");
  put_binary("arithmetic_sdm_file", "auto", out.str());
  cairn::ArithmeticSdmParameters q = p;
  q.data_values = 2;
  cairn::ArithmeticSparseDistributedMemory hetero(q);
  (void)hetero.write(std::vector<int>{1, 2, 3, 4}, std::vector<int>{250, 0});
  std::ostringstream out2;
  cairn::save_arithmetic_sdm(out2, hetero);
  put_binary("arithmetic_sdm_file", "hetero", out2.str());
  // A binary SDM file given to the arithmetic loader (a documented refusal).
  cairn::SdmParameters b;
  b.address_bits = 16;
  b.locations = 2;
  b.radius = 8;
  std::ostringstream out3;
  cairn::save_sdm(out3, cairn::SparseDistributedMemory<std::int8_t>(b));
  put_binary("arithmetic_sdm_file", "binary_sdm", out3.str());
}

template <class T>
void vocabulary_file(const std::string& name, std::size_t W, std::size_t d, std::size_t classes, bool non_paired) {
  cairn::Vocabulary<T> v;
  v.words.resize(static_cast<Eigen::Index>(W), static_cast<Eigen::Index>(d));
  for (std::size_t w = 0; w < W; ++w) {
    for (std::size_t k = 0; k < d; ++k) {
      v.words(static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(k)) =
          static_cast<T>(0.25 * double(w) - double(k));
    }
    v.theta.push_back(0.1 * static_cast<double>(w));
    v.word_class.push_back(w % classes);
  }
  v.class_count = classes;
  v.non_paired_class = non_paired ? classes - 1 : cairn::SetClasses::no_class;
  v.parameters.words = W;
  v.parameters.seed = 7;
  std::ostringstream out;
  cairn::save_vocabulary(out, v);
  put_binary("vocabulary_file", name, out.str());
}

void vocabulary_corpus() {
  vocabulary_file<float>("float", 4, 3, 2, false);
  vocabulary_file<double>("double_non_paired", 5, 2, 3, true);
  vocabulary_file<float>("one_word", 1, 1, 1, false);
}

void csv_corpus() {
  // First byte: options (bits 0-2 delimiter: , ; tab | space : or the next byte; bits 3-4 header mode
  // detect/present/absent; bit 5 allow_non_finite), then the text.
  const std::string detect(1, '\0'), absent(1, '\x10'), present(1, '\x08'), nonfinite(1, '\x20');
  put("csv_reader", "header", detect + "x,y,label\n1,2,0\n3.5,-4,1\n");
  put("csv_reader", "no_header", detect + "1,2\n3,4\n");
  put("csv_reader", "forced_header", present + "1,2\n3,4\n");
  put("csv_reader", "forbidden_header", absent + "1,2\n3,4\n");
  put("csv_reader", "bom",
      detect +
          "\xEF\xBB\xBF"
          "a,b\n1,2\n");
  put("csv_reader", "double_bom",
      detect +
          "\xEF\xBB\xBF\xEF\xBB\xBF"
          "2\n3\n");
  put("csv_reader", "crlf", detect + "a,b\r\n1,2\r\n3,4\r\n");
  put("csv_reader", "no_final_newline", detect + "a,b\n1,2");
  put("csv_reader", "blank_final_lines", detect + "a\n1\n\n \n\n");
  put("csv_reader", "blank_middle", detect + "a\n1\n\n2\n");
  put("csv_reader", "quoted_names", detect + "\"a,b\",\"say \"\"hi\"\"\",\"multi\nline\"\n1,2,3\n");
  put("csv_reader", "quoted_number", detect + "a,b\n\"4\",2\n");
  put("csv_reader", "quoted_garbage", detect + "a,b\n\"4x\",2\n");
  put("csv_reader", "trailing_garbage", absent + "1x,2\n3,4\n");
  put("csv_reader", "ragged_short", detect + "a,b,c\n1,2\n");
  put("csv_reader", "ragged_long", detect + "a,b\n1,2,3\n");
  put("csv_reader", "empty", detect);
  put("csv_reader", "header_only", detect + "a,b\n");
  put("csv_reader", "empty_field", detect + "a,b\n1,\n");
  put("csv_reader", "nan_rejected", detect + "a,b\n1,nan\n");
  put("csv_reader", "nan_allowed", nonfinite + "a,b\n1,nan\n-inf,Infinity\n");
  put("csv_reader", "whitespace", detect + "a , b\n 1.5 ,\t2\n");
  put("csv_reader", "inner_space", detect + "a\n1 5\n");
  put("csv_reader", "numbers", detect + "a,b,c,d\n.5,5.,1e-3,1E+5\n+1,-0,1e-400,1e400\n");
  put("csv_reader", "duplicate_names", detect + "a,a\n1,2\n");
  put("csv_reader", "empty_name", detect + "a,,c\n1,2,3\n");
  put("csv_reader", "semicolon", std::string(1, '\1') + "a;b\n1;2\n");
  put("csv_reader", "tab", std::string(1, '\2') + "a\tb\n1\t2\n");
  put("csv_reader", "space_delimiter", std::string(1, '\4') + "a b\n1 2\n");
  put("csv_reader", "bad_delimiter", std::string(1, '\6') + "x" + "a,b\n1,2\n");
  put("csv_reader", "lone_cr", detect + "a\n1\r2\n");
  put("csv_reader", "nul_byte", detect + std::string("a\n1\0\n", 5));
  put("csv_reader", "bom_name",
      detect +
          "\"\xEF\xBB\xBF"
          "2\",b\n3,4\n");
  std::string many = detect + "a,b,c\n";
  for (int i = 0; i < 500; ++i)
    many += std::to_string(i) + ".25," + std::to_string(i * 3) + ",1e" + std::to_string(i % 30) + "\n";
  put("csv_reader", "fast_path_probe", many);
}

void number_corpus() {
  const char* numbers[] = {"0",
                           "-0",
                           "+1",
                           "+-1",
                           "++1",
                           "1.5",
                           ".5",
                           "5.",
                           "1e5",
                           "1E+5",
                           "1e-5",
                           "1e",
                           "1e+",
                           "1x",
                           "nan",
                           "-nan",
                           "NaN(123)",
                           "inf",
                           "-Infinity",
                           "infinit",
                           "1e400",
                           "-1e400",
                           "1e-400",
                           "-1e-400",
                           "4.9e-324",
                           "2.2250738585072014e-308",
                           "1.7976931348623157e308",
                           "9007199254740993",
                           "12345678901234567890",
                           "0.1000000000000000055511151231257827",
                           "0x1p3",
                           "1,5",
                           " 1",
                           "1 ",
                           "",
                           "-",
                           "+",
                           ".",
                           "e5",
                           "1.e5",
                           "000000000000000000000000001"};
  int i = 0;
  for (const char* n : numbers) put("csv_number", std::to_string(i++), n);
}

void json_corpus() {
  put("density_mst_json", "full",
      R"({"C1": 1.5, "K1": 1.0, "L1": "inf", "C2": 4.0, "K2": 0.5, "L2": 2.5, "min_members": 10, "passes": 2,
 "density": "inverse_sum"})");
  put("density_mst_json", "partial", R"({"C1": -2, "density": "sum_inverse"})");
  put("density_mst_json", "empty_object", "{}");
  put("density_mst_json", "not_object", "[1, 2]");
  put("density_mst_json", "unknown_key", R"({"C3": 1})");
  put("density_mst_json", "huge", R"({"C1": 1e400})");
  put("density_mst_json", "passes_float", R"({"passes": 2.5})");
  put("density_mst_json", "passes_big", R"({"passes": 18446744073709551615})");
  put("density_mst_json", "negative_L", R"({"L1": -1})");
  put("density_mst_json", "bad_string", R"({"L2": "infinity", "density": 3})");
  put("density_mst_json", "invalid", R"({"C1": )");
  put("density_mst_json", "empty", "");
}

void cli_corpus() {
  // Lines are argv tokens; "@name" is a file of the scratch folder; "=== name" starts that file's contents.
  const std::string points = "=== p.csv\nx,y\n0,0\n0,1\n1,0\n5,5\n5,6\n6,5\n";
  const std::string scores = "=== s.csv\nscore,label\n0.9,1\n0.8,0\n0.7,1\n0.1,0\n0.4,1\n";
  put("cli", "tree", "tree\n--input\n@p.csv\n--output\n@t.csv\n" + points);
  put("cli", "cluster", "cluster\n--input\n@p.csv\n--output\n@c.csv\n" + points);
  put("cli", "cluster_params",
      "cluster\n--input\n@p.csv\n--params\n@q.json\n" + points + "=== q.json\n{\"min_members\": 1, \"C1\": 0}\n");
  put("cli", "roc", "roc\n--input\n@s.csv\n--score\nscore\n--label\nlabel\n" + scores);
  put("cli", "dbscan", "dbscan\n--input\n@p.csv\n--eps\n1.5\n--min-points\n2\n" + points);
  put("cli", "kmeans", "kmeans\n--input\n@p.csv\n--k\n2\n" + points);
  put("cli", "help", "--help\n");
  put("cli", "version", "--version\n");
  put("cli", "unknown", "frobnicate\n");
  put("cli", "missing_input", "tree\n--input\n@nothing.csv\n");
  put("cli", "bad_csv", "tree\n--input\n@p.csv\n=== p.csv\nx,y\n1,2x\n");
  put("cli", "sdm_theory", "sdm\ntheory\n");
  put("cli", "reduce", "reduce\n--input\n@p.csv\n" + points);
}

/// Structured targets decode their input into shapes, values and parameters: a few inputs of each mode, their
/// bytes from a fixed linear congruential sequence.
void structured_corpus(const std::string& target, int modes, std::size_t bytes) {
  std::uint64_t state = 12345;
  for (int mode = 0; mode < modes; ++mode) {
    std::string input(1, static_cast<char>(mode));
    for (std::size_t i = 0; i < bytes; ++i) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      input.push_back(static_cast<char>(state >> 56));
    }
    put(target, "mode_" + std::to_string(mode), input);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_ROOT (tests/fuzz/corpus)\n", argv[0]);
    return 2;
  }
  root = argv[1];
  sdm_corpus();
  arithmetic_corpus();
  vocabulary_corpus();
  csv_corpus();
  number_corpus();
  json_corpus();
  cli_corpus();
  structured_corpus("density_tree", 16, 600);
  structured_corpus("roc", 16, 400);
  structured_corpus("density_mst", 4, 400);
  std::printf("seed corpora written under %s\n", root.string().c_str());
  return 0;
}
