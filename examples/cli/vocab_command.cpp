// `cairn vocab`: the enhanced visual vocabulary of Rituerto et al. (2016) on CSV feature tables — set distances,
// building a vocabulary file (classes of tracked sets by DBSCAN or agglomerative clustering, words by k-means per
// class), assigning features to words with bag-of-words histograms, a file's summary, a synthetic ceiling-camera
// feature table — and the vocabulary step of `cairn demo`.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <cairn/datasets/ceiling_camera.hpp>
#include <cairn/io.hpp>
#include <cairn/vocab.hpp>

#include "cli_support.hpp"
#include "histogram_csv.hpp"
#include "registry.hpp"

namespace {

using cairn::cli::json_number;
using nlohmann::json;

/// A feature table `set,theta,d0,d1,…`: the columns named set and theta when the file has a header (else the first
/// two), an optional column named image, every other column a descriptor coordinate.
struct FeatureTable {
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> descriptors;
  std::vector<double> theta;
  std::vector<std::size_t> set;    // the set label of each row (whole numbers >= 0)
  std::vector<std::size_t> image;  // the image column when present, else the set labels
  bool has_image = false;
};

FeatureTable read_features(const std::string& path, const char* command) {
  if (path.empty()) cairn::throw_invalid_input(command, "--input", "is required");
  const cairn::io::CsvTable table = cairn::cli::load_table(path);
  const auto named = [&](std::string_view name, std::size_t position) -> std::size_t {
    if (table.has_header) {
      for (std::size_t c = 0; c < table.names.size(); ++c) {
        if (table.names[c] == name) return c;
      }
    }
    return position;
  };
  const std::size_t set_column = named("set", 0), theta_column = named("theta", 1);
  std::size_t image_column = table.cols;
  if (table.has_header) {
    for (std::size_t c = 0; c < table.names.size(); ++c) {
      if (table.names[c] == "image") image_column = c;
    }
  }
  const std::size_t fixed_columns = image_column < table.cols ? 3 : 2;
  if (table.cols <= fixed_columns || set_column == theta_column) {
    cairn::throw_invalid_input(command, "--input", "\"" + path + "\"",
                               "needs the columns set,theta and at least one descriptor column d0,d1,...");
  }
  if (table.rows == 0) cairn::throw_invalid_input(command, "--input", "\"" + path + "\"", "holds no features");
  FeatureTable f;
  std::vector<std::size_t> excluded{set_column, theta_column};
  if (image_column < table.cols) excluded.push_back(image_column), f.has_image = true;
  f.descriptors = table.columns_except(excluded).cast<float>();
  f.theta = table.column_values(theta_column);
  const std::string source = path == "-" ? "<stdin>" : path;
  for (std::size_t r = 0; r < table.rows; ++r) {
    f.set.push_back(cairn::cli::detail::whole_number(table(r, set_column), source, r, table.names[set_column], "set"));
    if (f.has_image) {
      f.image.push_back(
          cairn::cli::detail::whole_number(table(r, image_column), source, r, table.names[image_column], "image"));
    }
  }
  if (!f.has_image) f.image = f.set;
  return f;
}

cairn::FeatureStore<float> grouped_store(const FeatureTable& f) {
  return cairn::FeatureStore<float>::grouped(f.descriptors, f.theta, f.set);
}

struct PenaltyCliOptions {
  bool no_altitude = false;
  double a = 4.0, b = -7.5, c = -10.0;
  [[nodiscard]] cairn::AltitudePenalty penalty() const { return {.a = a, .b = b, .c = c, .enabled = !no_altitude}; }
};

void add_penalty_options(CLI::App* cmd, PenaltyCliOptions& p) {
  cmd->add_flag("--no-altitude", p.no_altitude, "Descriptor distance alone (f = 1): no altitude penalty");
  cmd->add_option("--penalty-a", p.a, "a of f(x) = 1 + a exp(b exp(c x)) (4)");
  cmd->add_option("--penalty-b", p.b, "b (-7.5)");
  cmd->add_option("--penalty-c", p.c, "c (-10)");
}

json penalty_json(const cairn::AltitudePenalty& p) {
  return {{"enabled", p.enabled}, {"a", json_number(p.a)}, {"b", json_number(p.b)}, {"c", json_number(p.c)}};
}

// ---- cairn vocab distances

struct DistancesCliOptions {
  std::string features, output, symmetrise = "max";
  PenaltyCliOptions penalty;
  int threads = 0;
};

void run_distances(const DistancesCliOptions& o) {
  constexpr const char* command = "cairn vocab distances";
  if (o.output.empty()) cairn::throw_invalid_input(command, "--output", "is required");
  const auto symmetrisation = cairn::parse_symmetrisation(o.symmetrise);
  const FeatureTable table = read_features(o.features, command);
  const auto store = grouped_store(table);
  cairn::SetDistanceOptions options;
  options.penalty = o.penalty.penalty();
  options.symmetrisation = symmetrisation;
  options.threads.count = o.threads;
  const Eigen::MatrixXd d = cairn::set_distance_matrix(store, options);
  {
    auto out = cairn::cli::open_output(o.output);
    cairn::io::CsvWriter writer(out);
    std::vector<double> row(static_cast<std::size_t>(d.cols()));
    for (Eigen::Index i = 0; i < d.rows(); ++i) {
      for (Eigen::Index j = 0; j < d.cols(); ++j) row[static_cast<std::size_t>(j)] = d(i, j);
      writer.row_values(row);
    }
    writer.flush();
    out.commit();
  }
  double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0;
  std::size_t pairs = 0;
  for (Eigen::Index i = 0; i < d.rows(); ++i) {
    for (Eigen::Index j = 0; j < d.cols(); ++j) {
      if (i == j) continue;
      lo = std::min(lo, d(i, j));
      hi = std::max(hi, d(i, j));
      sum += d(i, j);
      ++pairs;
    }
  }
  std::vector<std::size_t> labels;
  for (std::size_t s = 0; s < store.set_count(); ++s) labels.push_back(table.set[store.source_row(store.offsets()[s])]);
  cairn::cli::print_json({{"features", store.size()},
                          {"sets", store.set_count()},
                          {"dimension", store.dimension()},
                          {"set_labels", labels},
                          {"symmetrise", o.symmetrise},
                          {"penalty", penalty_json(options.penalty)},
                          {"min_distance", json_number(pairs ? lo : 0.0)},
                          {"max_distance", json_number(hi)},
                          {"mean_distance", json_number(pairs ? sum / static_cast<double>(pairs) : 0.0)},
                          {"output", o.output}});
}

// ---- cairn vocab build

struct BuildCliOptions {
  std::string features, output, clustering = "dbscan", symmetrise = "max", linkage = "complete";
  double epsilon = 0.1, threshold = 0.1;
  std::size_t min_points = 2, words = 1000;
  bool kmeans = false;
  std::uint64_t seed = 0;
  PenaltyCliOptions penalty;
  int threads = 0;
};

json vocabulary_json(const cairn::Vocabulary<float>& v) {
  std::vector<std::size_t> per_class(v.class_count, 0);
  for (const std::size_t c : v.word_class) ++per_class[c];
  const auto& p = v.parameters;
  json out{{"words", v.size()},
           {"dimension", v.dimension()},
           {"classes", v.class_count},
           {"non_paired_class",
            v.non_paired_class == cairn::SetClasses::no_class ? json(nullptr) : json(v.non_paired_class)},
           {"words_per_class", per_class},
           {"penalty", penalty_json(v.penalty)},
           {"words_asked", p.words},
           {"kind", p.enhanced ? "enhanced" : "kmeans"},
           {"kmeans_seed", p.seed}};
  if (p.enhanced) {
    out["clustering"] = std::string(cairn::set_clustering_name(p.classes.clustering));
    if (p.classes.clustering == cairn::SetClustering::dbscan) {
      out["epsilon"] = json_number(p.classes.epsilon);
      out["min_points"] = p.classes.min_points;
    } else {
      out["threshold"] = json_number(p.classes.threshold);
      out["linkage"] = std::string(cairn::linkage_name(p.classes.linkage));
    }
    out["symmetrise"] = std::string(cairn::symmetrisation_name(p.classes.symmetrisation));
  }
  return out;
}

void run_build(const BuildCliOptions& o) {
  constexpr const char* command = "cairn vocab build";
  if (o.output.empty()) cairn::throw_invalid_input(command, "--output", "is required");
  const FeatureTable table = read_features(o.features, command);
  const auto store = grouped_store(table);
  cairn::VocabularyOptions options;
  options.words = o.words;
  options.kmeans.seed = o.seed;
  options.kmeans.threads.count = o.threads;
  options.penalty = o.penalty.penalty();
  cairn::Vocabulary<float> vocabulary;
  json summary;
  if (o.kmeans) {
    vocabulary = cairn::build_kmeans_vocabulary(store, options);
  } else {
    cairn::SetClassOptions classes_options;
    classes_options.clustering = cairn::parse_set_clustering(o.clustering);
    classes_options.epsilon = o.epsilon;
    classes_options.min_points = o.min_points;
    classes_options.threshold = o.threshold;
    classes_options.linkage = cairn::parse_linkage(o.linkage);
    classes_options.symmetrisation = cairn::parse_symmetrisation(o.symmetrise);
    classes_options.threads.count = o.threads;
    cairn::SetDistanceOptions distance_options;
    distance_options.penalty = options.penalty;
    distance_options.symmetrisation = classes_options.symmetrisation;
    distance_options.threads.count = o.threads;
    const Eigen::MatrixXd d = cairn::set_distance_matrix(store, distance_options);
    const cairn::SetClasses classes = cairn::classify_sets(d, classes_options);
    vocabulary = cairn::build_vocabulary(store, classes, options);
    summary["non_paired_sets"] = classes.non_paired_class == cairn::SetClasses::no_class
                                     ? std::size_t{0}
                                     : classes.sets_per_class[classes.non_paired_class];
  }
  cairn::cli::write_output(o.output, [&](std::ostream& out) { cairn::save_vocabulary(out, vocabulary); });
  summary.update(vocabulary_json(vocabulary));
  summary["features"] = store.size();
  summary["sets"] = store.set_count();
  summary["output"] = o.output;
  cairn::cli::print_json(summary);
}

// ---- cairn vocab assign

struct AssignCliOptions {
  std::string vocabulary, features, output, histograms, match_threshold = "inf";
  bool sparse = false;
  int threads = 0;
};

cairn::Vocabulary<float> load(const std::string& path, const char* command) {
  if (path.empty()) cairn::throw_invalid_input(command, "--vocabulary", "is required");
  return cairn::load_vocabulary<float>(path);
}

void run_assign(const AssignCliOptions& o) {
  constexpr const char* command = "cairn vocab assign";
  const double th_m = cairn::cli::parse_double_or_inf(o.match_threshold, "--match-threshold");
  const auto vocabulary = load(o.vocabulary, command);
  const FeatureTable table = read_features(o.features, command);
  cairn::AssignmentOptions options;
  options.match_threshold = th_m;
  options.threads.count = o.threads;
  const auto assignments = cairn::assign_words(vocabulary, table.descriptors, table.theta, options);
  std::size_t assigned = 0;
  for (const auto& a : assignments) assigned += a.word == cairn::no_word ? 0 : 1;
  // Images in order of first appearance.
  std::unordered_map<std::size_t, std::size_t> image_index;
  std::vector<std::size_t> image_of_feature, image_labels;
  for (const std::size_t label : table.image) {
    auto [it, inserted] = image_index.try_emplace(label, image_labels.size());
    if (inserted) image_labels.push_back(label);
    image_of_feature.push_back(it->second);
  }
  if (!o.output.empty()) {
    auto out = cairn::cli::open_output(o.output);
    cairn::io::CsvWriter writer(out);
    writer.header({"row", "word", "class", "nearest", "distance"});
    for (std::size_t i = 0; i < assignments.size(); ++i) {
      const auto& a = assignments[i];
      const bool ok = a.word != cairn::no_word;
      writer.field(static_cast<long long>(i));
      writer.field(ok ? static_cast<long long>(a.word) : -1LL);
      writer.field(ok ? static_cast<long long>(vocabulary.word_class[a.word]) : -1LL);
      writer.field(static_cast<long long>(a.nearest));
      writer.field(a.distance);
      writer.end_row();
    }
    writer.flush();
    out.commit();
  }
  if (!o.histograms.empty()) {
    auto out = cairn::cli::open_output(o.histograms, "--histograms");
    cairn::io::CsvWriter writer(out);
    if (o.sparse) {
      writer.header({"row", "word", "count"});
      const auto dense = cairn::bag_of_words(assignments, image_of_feature, image_labels.size(), vocabulary.size());
      for (Eigen::Index r = 0; r < dense.rows(); ++r) {
        for (Eigen::Index w = 0; w < dense.cols(); ++w) {
          if (dense(r, w) != 0) {
            writer.row(static_cast<long long>(r), static_cast<long long>(w), static_cast<long long>(dense(r, w)));
          }
        }
      }
    } else {
      const auto dense = cairn::bag_of_words(assignments, image_of_feature, image_labels.size(), vocabulary.size());
      std::vector<double> row(vocabulary.size());
      for (Eigen::Index r = 0; r < dense.rows(); ++r) {
        for (Eigen::Index w = 0; w < dense.cols(); ++w) row[static_cast<std::size_t>(w)] = dense(r, w);
        writer.row_values(row);
      }
    }
    writer.flush();
    out.commit();
  }
  json summary{{"features", assignments.size()},
               {"assigned", assigned},
               {"unassigned", assignments.size() - assigned},
               {"match_threshold", json_number(th_m)},
               {"words", vocabulary.size()},
               {"classes", vocabulary.class_count},
               {"images", image_labels.size()},
               {"image_column", table.has_image ? "image" : "set"}};
  if (!o.output.empty()) summary["output"] = o.output;
  if (!o.histograms.empty()) summary["histograms"] = o.histograms;
  cairn::cli::print_json(summary);
}

// ---- cairn vocab info

void run_info(const std::string& path) {
  constexpr const char* command = "cairn vocab info";
  const auto info = cairn::read_vocabulary_info(path);
  const auto vocabulary = load(path, command);  // checks every section's checksum
  json out = vocabulary_json(vocabulary);
  out["format_version"] = info.version;
  out["scalar"] = info.scalar == cairn::VocabularyScalar::float32 ? "float32" : "float64";
  out["file"] = path;
  cairn::cli::print_json(out);
}

// ---- cairn vocab generate

struct GenerateCliOptions {
  std::string output, truth;
  std::size_t waypoints = 8, descriptor_size = 32;
  std::uint64_t world_seed = 1, seed = 2;
  bool image_column = false;
};

/// set,theta,d0,… (with `image`: set,image,theta,d0,…, the frame as the image).
void write_feature_table(const std::string& path, const cairn::CeilingCameraSequence& s, bool image = false) {
  auto out = cairn::cli::open_output(path);
  cairn::io::CsvWriter writer(out);
  std::vector<std::string> names{"set", "theta"};
  if (image) names.insert(names.begin() + 1, "image");
  for (Eigen::Index k = 0; k < s.descriptors.cols(); ++k) names.push_back("d" + std::to_string(k));
  writer.header(names);
  for (std::size_t i = 0; i < s.theta.size(); ++i) {
    writer.field(static_cast<long long>(s.set[i]));
    if (image) writer.field(static_cast<long long>(s.frame[i]));
    writer.field(s.theta[i]);
    for (Eigen::Index k = 0; k < s.descriptors.cols(); ++k) {
      writer.field(static_cast<double>(s.descriptors(static_cast<Eigen::Index>(i), k)));
    }
    writer.end_row();
  }
  writer.flush();
  out.commit();
}

void run_generate(const GenerateCliOptions& o) {
  const auto world = cairn::make_ceiling_world({.descriptor_size = o.descriptor_size, .seed = o.world_seed});
  const auto s = cairn::make_ceiling_camera_sequence(world, {.waypoints = o.waypoints, .seed = o.seed});
  write_feature_table(o.output, s, o.image_column);
  if (!o.truth.empty()) {
    auto out = cairn::cli::open_output(o.truth, "--truth");
    cairn::io::CsvWriter writer(out);
    writer.header({"row", "frame", "object", "instance", "kind"});
    for (std::size_t i = 0; i < s.theta.size(); ++i) {
      const bool clutter = s.instance[i] == cairn::noise_label;
      writer.field(static_cast<long long>(i));
      writer.field(static_cast<long long>(s.frame[i]));
      writer.field(cairn::is_noise(s.object[i]) ? -1LL : static_cast<long long>(s.object[i]));
      writer.field(clutter ? -1LL : static_cast<long long>(s.instance[i]));
      writer.field(clutter ? std::string_view("clutter")
                           : cairn::ceiling_object_name(world.objects[s.instance[i]].kind));
      writer.end_row();
    }
    writer.flush();
    out.commit();
  }
  cairn::cli::print_json({{"frames", s.frames()},
                          {"sets", s.sets()},
                          {"features", s.theta.size()},
                          {"dimension", o.descriptor_size},
                          {"objects", world.objects.size()},
                          {"output", o.output}});
}

const cairn::cli::RegisterCommand registration{
    46, [](CLI::App& app) {
      auto* cmd = app.add_subcommand("vocab",
                                     "Enhanced visual vocabulary (Rituerto et al. 2016): tracked key-point sets, the "
                                     "altitude-aware set distance, classes of sets, words per class");
      cmd->require_subcommand(1);

      auto d = std::make_shared<DistancesCliOptions>();
      auto* distances = cmd->add_subcommand("distances", "Write the set-distance matrix of a feature table");
      distances->add_option("--input,--features", d->features,
                            "CSV set,theta,d0,d1,... (one row per feature; \"-\" = standard input; --features is the "
                            "older spelling)");
      cairn::cli::add_output(distances, d->output,
                             "CSV of the set distances, one row per set (first-appearance order)");
      distances->add_option("--symmetrise", d->symmetrise, "none, max, mean or min (max)");
      add_penalty_options(distances, d->penalty);
      cairn::cli::add_threads(distances, d->threads);
      distances->callback([d] { run_distances(*d); });

      auto b = std::make_shared<BuildCliOptions>();
      auto* build = cmd->add_subcommand("build", "Build a vocabulary from a feature table and save it");
      build->add_option("--input,--features", b->features,
                        "CSV set,theta,d0,d1,... (\"-\" = standard input; --features is the older spelling)");
      build->add_option("--output", b->output, "The vocabulary file to write");
      build->add_option("--clustering", b->clustering, "dbscan or agglomerative (dbscan)");
      build->add_option("--epsilon", b->epsilon, "DBSCAN's epsilon on the set distances (0.1)");
      build->add_option("--min-points", b->min_points, "DBSCAN's minPts, the set itself included (2)");
      build->add_option("--threshold", b->threshold, "Agglomerative clustering's th_S (0.1)");
      build->add_option("--linkage", b->linkage, "Agglomerative linkage: single, complete, average, ... (complete)");
      build->add_option("--symmetrise", b->symmetrise, "How the set distances are made symmetric: max, mean, min");
      build->add_option("--words", b->words, "K, the total number of words (1000)");
      build->add_flag("--kmeans", b->kmeans, "The plain k-means baseline of K words instead (no classes)");
      cairn::cli::add_seed(build, b->seed, "Seed of k-means");
      add_penalty_options(build, b->penalty);
      cairn::cli::add_threads(build, b->threads);
      build->callback([b] { run_build(*b); });

      auto a = std::make_shared<AssignCliOptions>();
      auto* assign = cmd->add_subcommand("assign", "Assign features to the words of a vocabulary");
      assign->add_option("--vocabulary", a->vocabulary, "The vocabulary file");
      assign->add_option("--input,--features", a->features,
                         "CSV set,theta,d0,d1,... (an optional column named image groups the histograms; \"-\" = "
                         "standard input; --features is the older spelling)");
      assign->add_option("--match-threshold", a->match_threshold, "th_M: assigned when d < th_M (inf)");
      cairn::cli::add_output(assign, a->output, "CSV row,word,class,nearest,distance (word and class -1: none)");
      assign->add_option("--histograms", a->histograms,
                         "CSV of bag-of-words histograms, one row per image (the image column, else the set column)");
      assign->add_flag("--sparse", a->sparse, "Write the histograms as row,word,count triples");
      cairn::cli::add_threads(assign, a->threads);
      assign->callback([a] { run_assign(*a); });

      auto path = std::make_shared<std::string>();
      auto* info = cmd->add_subcommand("info", "Summarise a vocabulary file (every checksum is verified)");
      info->add_option("--vocabulary", *path, "The vocabulary file")->required();
      info->callback([path] { run_info(*path); });

      auto g = std::make_shared<GenerateCliOptions>();
      auto* generate =
          cmd->add_subcommand("generate", "Write a synthetic ceiling-camera feature table (set,theta,d0,...)");
      cairn::cli::add_output(generate, g->output, "CSV set,theta,d0,d1,...")->required();
      generate->add_option("--truth", g->truth, "CSV row,frame,object,instance,kind (object -1: unannotated)");
      generate->add_option("--waypoints", g->waypoints, "Route waypoints (8)");
      generate->add_option("--descriptor-size", g->descriptor_size, "Descriptor length (32)");
      generate->add_option("--world-seed", g->world_seed, "Seed of the world (1)");
      cairn::cli::add_seed(generate, g->seed, "Seed of the route and tracking");
      generate->add_flag("--image-column", g->image_column,
                         "Add a column image (the frame), which cairn vocab assign groups histograms by");
      generate->callback([g] { run_generate(*g); });
    }};

const cairn::cli::RegisterDemo demo{
    46, "Vocabulary: classes and words of tracked key-points from a ceiling camera (Rituerto et al.)",
    [](cairn::cli::DemoContext& ctx) {
      const auto fmt = [](double v) {
        std::ostringstream out;
        out << std::fixed << std::setprecision(2) << v;
        return out.str();
      };
      const auto world = cairn::make_ceiling_world({.seed = 1});
      const auto train = cairn::make_ceiling_camera_sequence(world, {.waypoints = 8, .seed = 2});
      const auto test = cairn::make_ceiling_camera_sequence(world, {.waypoints = 8, .seed = 3});
      const auto store = cairn::FeatureStore<float>::grouped(train.descriptors, train.theta, train.set);
      ctx.out << "training sequence: " << train.frames() << " frames, " << store.set_count() << " tracked sets, "
              << store.size() << " features; test sequence: " << test.theta.size() << " features\n";
      const Eigen::MatrixXd d = cairn::set_distance_matrix(store);
      cairn::SetClassOptions class_options;
      class_options.epsilon = 0.15;
      const auto classes = cairn::classify_sets(d, class_options);
      cairn::VocabularyOptions options;
      options.words = 150;
      const auto vocabulary = cairn::build_vocabulary(store, classes, options);
      const auto baseline = cairn::build_kmeans_vocabulary(store, [&] {
        auto o = options;
        o.words = vocabulary.size();
        return o;
      }());
      ctx.out << "DBSCAN (epsilon 0.15): " << classes.class_count << " classes ("
              << (classes.non_paired_class == cairn::SetClasses::no_class
                      ? std::size_t{0}
                      : classes.sets_per_class[classes.non_paired_class])
              << " non-paired sets), " << vocabulary.size() << " words\n";
      const auto assignments = cairn::assign_words(vocabulary, test.descriptors, test.theta);
      const auto baseline_assignments = cairn::assign_words(baseline, test.descriptors, test.theta);
      std::vector<cairn::cluster_label> words, word_classes, baseline_words;
      for (const auto& a : assignments) words.push_back(a.word), word_classes.push_back(vocabulary.word_class[a.word]);
      for (const auto& a : baseline_assignments) baseline_words.push_back(a.word);
      const auto over_classes =
          cairn::object_entropy(test.object, word_classes, {.categories = vocabulary.class_count});
      const auto over_words = cairn::object_entropy(test.object, words, {.categories = vocabulary.size()});
      const auto over_baseline = cairn::object_entropy(test.object, baseline_words, {.categories = baseline.size()});
      ctx.out << "normalized entropy of the objects (0 = each object in one class or word): over classes "
              << fmt(over_classes.mean) << ", over words " << fmt(over_words.mean) << "; plain k-means of "
              << baseline.size() << " words: " << fmt(over_baseline.mean) << "\n";
      std::vector<cairn::cluster_label> train_classes(store.size());
      for (std::size_t s = 0; s < store.set_count(); ++s) {
        for (std::size_t f = store.offsets()[s]; f < store.offsets()[s + 1]; ++f) {
          train_classes[f] = classes.class_of_set[s];
        }
      }
      const auto representatives = cairn::representative_classes(train.object, train_classes, {.threshold = 0.5});
      std::vector<cairn::cluster_label> matched;
      for (const auto& a : assignments) {
        matched.push_back(a.distance < 0.2 ? vocabulary.word_class[a.nearest] : cairn::noise_label);
      }
      const auto labelling = cairn::object_labelling(representatives, test.object, matched);
      ctx.out << "objects through representative classes (th_R 50 %, th_M 0.2):";
      for (const auto& o : labelling.objects) {
        ctx.out << " " << cairn::ceiling_object_name(static_cast<cairn::CeilingObjectKind>(o.object)) << " P "
                << fmt(o.precision) << " R " << fmt(o.recall) << ";";
      }
      ctx.out << "\n";
      const std::string features = cairn::cli::output_path(ctx.output_dir, "vocab_features.csv");
      const std::string file = cairn::cli::output_path(ctx.output_dir, "vocab.bin");
      write_feature_table(features, train);
      cairn::save_vocabulary(file, vocabulary);
      ctx.out << "features: " << features << ", vocabulary: " << file << " (cairn vocab info --vocabulary " << file
              << "; cairn vocab build --features " << features << " --epsilon 0.15 --words 150 --output V.bin)\n";
    }};

}  // namespace
