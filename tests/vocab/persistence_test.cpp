// Vocabulary files: save → load gives the same vocabulary and the same assignments; the bytes are those of the
// documented layout; every truncation and every corrupted byte is rejected with a clear message; files of another
// scalar type, a newer version, or with bytes after the end are rejected.
#include <cairn/vocab.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using cairn::testing::invalid_input_message;
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

cairn::FeatureStore<float> small_store(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  cairn::FeatureStore<float> store(6);
  for (std::size_t s = 0; s < 12; ++s) {
    Matrix x(8, 6);
    std::vector<double> theta(8);
    for (Eigen::Index i = 0; i < 8; ++i) {
      for (Eigen::Index k = 0; k < 6; ++k) x(i, k) = static_cast<float>(s % 3) + noise(rng);
      theta[static_cast<std::size_t>(i)] = 0.3 * static_cast<double>(s % 3) + static_cast<double>(noise(rng));
    }
    store.add_set(x, theta);
  }
  return store;
}

cairn::Vocabulary<float> small_vocabulary() {
  const auto store = small_store(4);
  cairn::SetClassOptions classes;
  classes.epsilon = 0.5;
  classes.clustering = cairn::SetClustering::agglomerative;
  classes.threshold = 0.6;
  classes.linkage = cairn::Linkage::average;
  const auto c = cairn::classify_sets(cairn::set_distance_matrix(store), classes);
  cairn::VocabularyOptions options;
  options.words = 9;
  options.kmeans.seed = 77;
  options.penalty.a = 3.0;
  return cairn::build_vocabulary(store, c, options);
}

std::string saved(const cairn::Vocabulary<float>& v) {
  std::ostringstream out;
  cairn::save_vocabulary(out, v);
  return out.str();
}

std::string load_message(const std::string& bytes) {
  return invalid_input_message([&] {
    std::istringstream in(bytes);
    (void)cairn::load_vocabulary<float>(in);
  });
}

}  // namespace

TEST_CASE("vocabulary file: save, load, the same vocabulary and assignments", "[vocab][persistence]") {
  const auto v = small_vocabulary();
  REQUIRE(v.size() >= 9);
  const std::string bytes = saved(v);
  const std::size_t W = v.size(), d = v.dimension();
  CHECK(bytes.size() == 64 + 76 + (W * d * 4 + 4) + (W * 8 + 4) + (W * 8 + 4));
  CHECK(bytes.substr(0, 8) == "CAIRNVOC");
  std::istringstream in(bytes);
  const auto loaded = cairn::load_vocabulary<float>(in);
  CHECK((loaded.words.array() == v.words.array()).all());
  CHECK(loaded.theta == v.theta);
  CHECK(loaded.word_class == v.word_class);
  CHECK(loaded.class_count == v.class_count);
  CHECK(loaded.non_paired_class == v.non_paired_class);
  CHECK(loaded.penalty.a == 3.0);
  CHECK(loaded.penalty.b == v.penalty.b);
  CHECK(loaded.penalty.enabled);
  CHECK(loaded.parameters.words == 9);
  CHECK(loaded.parameters.seed == 77);
  CHECK(loaded.parameters.enhanced);
  CHECK(loaded.parameters.classes.clustering == cairn::SetClustering::agglomerative);
  CHECK(loaded.parameters.classes.linkage == cairn::Linkage::average);
  CHECK(loaded.parameters.classes.threshold == 0.6);
  CHECK(saved(loaded) == bytes);  // byte-identical round trip
  const auto test = small_store(5);
  cairn::AssignmentOptions options;
  options.match_threshold = 0.3;
  const auto a = cairn::assign_words(v, test, options);
  const auto b = cairn::assign_words(loaded, test, options);
  std::size_t assigned = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a[i].word == b[i].word);
    REQUIRE(a[i].distance == b[i].distance);
    assigned += a[i].word != cairn::no_word;
  }
  CHECK(assigned > 0);
  CHECK(assigned < a.size());
  // the info without the arrays
  std::istringstream info_in(bytes);
  const auto info = cairn::read_vocabulary_info(info_in);
  CHECK(info.version == cairn::vocabulary_format_version);
  CHECK(info.scalar == cairn::VocabularyScalar::float32);
  CHECK(info.words == W);
  CHECK(info.dimension == d);
  CHECK(info.class_count == v.class_count);
  // and through a file
  const std::string path = "vocab_persistence_test.bin";
  cairn::save_vocabulary(path, v);
  CHECK(cairn::load_vocabulary<float>(path).word_class == v.word_class);
  std::remove(path.c_str());
  CHECK(invalid_input_message([] { (void)cairn::load_vocabulary<float>("no/such/file.bin"); }) ==
        "cairn::load_vocabulary: path = no/such/file.bin: cannot be opened for reading");
}

TEST_CASE("vocabulary file: double words, and the other scalar type rejected", "[vocab][persistence]") {
  cairn::Vocabulary<double> v;
  v.words = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>::Constant(2, 3, 0.125);
  v.theta = {0.1, 0.2};
  v.word_class = {0, 0};
  v.class_count = 1;
  std::ostringstream out;
  cairn::save_vocabulary(out, v);
  std::istringstream in(out.str());
  CHECK(cairn::load_vocabulary<double>(in).words(1, 2) == 0.125);
  CHECK(load_message(out.str()) ==
        "cairn::load_vocabulary: file scalar type = float64: load it with load_vocabulary<double>");
}

TEST_CASE("vocabulary file: every truncation and every corrupted byte is rejected", "[vocab][persistence]") {
  const std::string bytes = saved(small_vocabulary());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string message = load_message(bytes.substr(0, n));
    INFO("truncated to " << n << " bytes: " << message);
    REQUIRE(message.find("cairn::load_vocabulary: stream: truncated") == 0);
  }
  CHECK(load_message(bytes.substr(0, 100)) ==
        "cairn::load_vocabulary: stream: truncated: the parameters section ends after 36 of 72 bytes (at byte 100)");
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    const std::string message = load_message(bad);
    INFO("byte " << i << " flipped: " << message);
    REQUIRE(message != "no exception");
  }
  std::string magic = bytes;
  magic[3] = 'X';
  CHECK(load_message(magic) ==
        "cairn::load_vocabulary: stream: not a cairn vocabulary file (the first 8 bytes are not \"CAIRNVOC\")");
  std::string header = bytes;
  header[30] = static_cast<char>(header[30] ^ 1);
  CHECK(load_message(header) == "cairn::load_vocabulary: stream: corrupted: the header fails its CRC-32 check");
  std::string words = bytes;
  words[64 + 76 + 5] = static_cast<char>(words[64 + 76 + 5] ^ 1);
  CHECK(load_message(words) == "cairn::load_vocabulary: stream: corrupted: the words section fails its CRC-32 check");
  CHECK(load_message(bytes + "x") ==
        "cairn::load_vocabulary: stream: corrupted: unexpected bytes after the classes section (at byte " +
            std::to_string(bytes.size()) + ")");
  // a newer version (with a header CRC that passes)
  std::string newer = bytes;
  newer[8] = 2;
  cairn::detail::binary_format::Crc32 crc;
  crc.update(reinterpret_cast<const unsigned char*>(newer.data()), 60);
  cairn::detail::binary_format::put_le(reinterpret_cast<unsigned char*>(newer.data()) + 60, crc.value());
  CHECK(load_message(newer) ==
        "cairn::load_vocabulary: file version = 2: this build reads vocabulary files up to version 1");
}

TEST_CASE("vocabulary file: an inconsistent vocabulary is not saved", "[vocab][persistence]") {
  cairn::Vocabulary<float> v;
  std::ostringstream out;
  CHECK(invalid_input_message([&] { cairn::save_vocabulary(out, v); }) ==
        "cairn::save_vocabulary: vocabulary: has no words");
  v.words = Matrix::Zero(2, 3);
  v.theta = {0.1, 0.2};
  v.word_class = {0, 1};
  v.class_count = 1;
  CHECK(invalid_input_message([&] { cairn::save_vocabulary(out, v); }) ==
        "cairn::save_vocabulary: vocabulary.word_class[1] = 1: must be < class_count = 1");
}
