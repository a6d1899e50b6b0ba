// The evaluation of Rituerto, Andreasson, Murillo, Lilienthal & Guerrero ("Building an enhanced vocabulary of the
// robot environment with a ceiling pointing camera", Sensors 2016, §4) reproduced on synthetic ceiling-camera
// sequences: Table 1 (normalized entropy of the objects over classes and words, for the vocabulary with DBSCAN, with
// agglomerative clustering, and plain k-means), Fig. 6 (total and average accuracy and S′ against th_S, ε and K, with
// the clustering results of Fig. 5) and Fig. 9 (object precision and recall through representative classes against
// th_M, with and without the altitude penalty). Writes Markdown and SVG plots (scripts/evaluate_vocab.sh).
//
//   example_vocab_evaluation [--quick] [--output FILE.md] [--plots DIR] [--threads T]
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // false positive inside Eigen's packet code at -O2
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <cairn/core/random.hpp>
#include <cairn/datasets/ceiling_camera.hpp>
#include <cairn/io/svg_plot.hpp>
#include <cairn/vocab.hpp>

namespace {

struct Settings {
  bool quick = false;
  std::string output, plots;
  int threads = 0;
};

std::string fixed(double v, int digits = 3) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

using Store = cairn::FeatureStore<float>;

/// The store of the given sets of a sequence (all when `sets` is empty), in the order given.
Store make_store(const cairn::CeilingCameraSequence& s, const std::vector<std::size_t>& sets) {
  Store store(static_cast<std::size_t>(s.descriptors.cols()));
  const auto add = [&](std::size_t set) {
    const std::size_t begin = s.set_offsets[set], end = s.set_offsets[set + 1];
    const Eigen::MatrixXf block =
        s.descriptors.middleRows(static_cast<Eigen::Index>(begin), static_cast<Eigen::Index>(end - begin));
    store.add_set(block, std::span<const double>(s.theta).subspan(begin, end - begin));
  };
  if (sets.empty()) {
    for (std::size_t set = 0; set < s.sets(); ++set) add(set);
  } else {
    for (const std::size_t set : sets) add(set);
  }
  return store;
}

/// The features of the given sets, in store order: their index in the sequence.
std::vector<std::size_t> features_of(const cairn::CeilingCameraSequence& s, const std::vector<std::size_t>& sets) {
  std::vector<std::size_t> out;
  for (const std::size_t set : sets) {
    for (std::size_t f = s.set_offsets[set]; f < s.set_offsets[set + 1]; ++f) out.push_back(f);
  }
  return out;
}

std::vector<std::size_t> all_sets(const cairn::CeilingCameraSequence& s) {
  std::vector<std::size_t> out(s.sets());
  std::iota(out.begin(), out.end(), std::size_t{0});
  return out;
}

/// The class of every feature of a store from the classes of its sets.
std::vector<cairn::cluster_label> feature_classes(const Store& store, const cairn::SetClasses& classes) {
  std::vector<cairn::cluster_label> out(store.size());
  const auto offsets = store.offsets();
  for (std::size_t set = 0; set < store.set_count(); ++set) {
    for (std::size_t f = offsets[set]; f < offsets[set + 1]; ++f) out[f] = classes.class_of_set[set];
  }
  return out;
}

/// The class (or word) each assignment lands in at threshold th_M: noise_label when the nearest word is not nearer.
std::vector<cairn::cluster_label> classes_at(const cairn::Vocabulary<float>& vocabulary,
                                             const std::vector<cairn::WordAssignment>& assignments, double th_m,
                                             bool words) {
  std::vector<cairn::cluster_label> out(assignments.size(), cairn::noise_label);
  for (std::size_t i = 0; i < assignments.size(); ++i) {
    const auto& a = assignments[i];
    if (a.nearest == cairn::no_word || !(a.distance < th_m)) continue;
    out[i] = words ? a.nearest : vocabulary.word_class[a.nearest];
  }
  return out;
}

struct Method {
  std::string name;
  cairn::SetClustering clustering;
  double parameter;  // ε or th_S
  bool altitude = true;
};

cairn::SetClassOptions class_options(cairn::SetClustering clustering, double parameter, int threads) {
  cairn::SetClassOptions o;
  o.clustering = clustering;
  o.epsilon = parameter;
  o.threshold = parameter;
  o.min_points = 2;
  o.threads.count = threads;
  return o;
}

cairn::VocabularyOptions vocabulary_options(std::size_t K, bool altitude, int threads) {
  cairn::VocabularyOptions o;
  o.words = K;
  o.kmeans.seed = 7;
  o.kmeans.threads.count = threads;
  o.penalty.enabled = altitude;
  return o;
}

std::vector<cairn::WordAssignment> assign(const cairn::Vocabulary<float>& vocabulary,
                                          const cairn::CeilingCameraSequence& s, const std::vector<std::size_t>& rows,
                                          int threads) {
  Eigen::MatrixXf descriptors(static_cast<Eigen::Index>(rows.size()), s.descriptors.cols());
  std::vector<double> theta(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    descriptors.row(static_cast<Eigen::Index>(i)) = s.descriptors.row(static_cast<Eigen::Index>(rows[i]));
    theta[i] = s.theta[rows[i]];
  }
  cairn::AssignmentOptions o;
  o.threads.count = threads;
  return cairn::assign_words(vocabulary, descriptors, theta, o);
}

constexpr const char* introduction =
    R"(Rituerto, Andreasson, Murillo, Lilienthal & Guerrero ("Building an enhanced vocabulary of the robot
environment with a ceiling pointing camera", Sensors 2016, §4) evaluate their vocabulary on two sequences of a robot
whose camera looks at the ceiling of offices (SURF key-points tracked with Lucas–Kanade, four kinds of objects labelled
by hand in 10 % of the images). That data is not bundled here, so this page runs the same experiments — Table 1,
Fig. 6 (with the clustering results of Fig. 5) and Fig. 9 — on synthetic ceiling-camera sequences, and puts the
paper's numbers next to ours where it reports them. Synthetic data tests that the pipeline behaves as the method
intends; it cannot confirm the paper's numbers, and where ours differ the reasons are given below.

**The data** (`cairn::make_ceiling_world`, `cairn::make_ceiling_camera_sequence`,
include/cairn/datasets/ceiling_camera.hpp). A 24 m × 12 m floor with 10 round ceiling lamps, 12 halogen spots,
8 wall lights and 4 windows (the four annotated objects of the paper's Fig. 3), plus 14 unannotated lamp look-alikes
and 8 signs, at random positions; lamps, spots, look-alikes and signs 2 m above the camera, wall lights and windows
1.2 m. Every object has 2 key-points (a window 4), each of one of 3 appearance variants of its kind; a key-point's
32-value descriptor is base + (π/2 − θ) · change plus noise, normalised to unit length like SURF, so it changes with
the altitude angle θ at which it is seen. A look-alike seen at θ looks like a round lamp seen 0.5 rad lower — built
in to model the paper's explanation of Fig. 9b (round-lamp descriptors resemble those of other things, and only the
altitude tells them apart). The camera drives straight legs between random waypoints, one frame every 0.3 m, and
sees key-points at θ ≥ 0.6 rad; a visible key-point is detected with probability 0.9, a track is lost with
probability 0.1 per frame (a later detection starts a new set), and on average 0.5 clutter key-points (unique
ceiling points, each its own appearance) appear per frame for about 3 frames. Patches for S′ are 8 × 8 gray levels, a
fixed random linear image of the descriptor plus pixel noise. Training and test sequences drive different routes
through the same world (seeds 11 and 12).

**The measures** (include/cairn/vocab/measures.hpp). A_Total = correct / test features and A_Average = the mean over
the true classes of each class's own accuracy (eqs. 7–8, as fractions; a feature whose nearest word is not nearer
than th_M counts as wrong, or — `count_unassigned = false` — is left out). S_i = the mean over the pixels of the
standard deviation of the class's patches there, S′_i = 1 − S_i / S_max (eqs. 9–10); the paper does not say what
S_max is: by default the largest S_i, here 127.5 (the largest deviation 8-bit gray levels allow) so that S′ compares
across parameter values; the page reports the mean of S′_i over the classes. The intra-class distance is, per class,
the mean of eq. 4's set distance over its pairs of sets, averaged over the classes (the pooled mean over all pairs
is also returned). The normalized entropy of an object (eq. 11) is taken over the n classes (or words) of the
vocabulary, unused ones included, and averaged over the four objects (each counts once; the feature-weighted mean is
also returned) — the paper does not say how Table 1 combines objects. A class represents an object when ≥ th_R of
all its key-points lie on the object (eq. 12; key-points on no object count in the denominator, an option leaves
them out); precision and recall of object labelling (Fig. 9) score each object separately, a key-point classified
into a class that represents several objects being labelled with all of them. The non-paired class (DBSCAN's noise
sets, or the sets agglomerative clustering leaves alone) is left out of S′ and the intra-class distance.

)";

const char* object_names[] = {"round ceiling lamp", "halogen lamp", "wall light", "window"};

void write_plot(const Settings& settings, const std::string& file, cairn::io::SvgPlot& plot) {
  if (settings.plots.empty()) return;
  plot.write(settings.plots + "/" + file);
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "example_vocab_evaluation: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick") {
      settings.quick = true;
    } else if (a == "--output") {
      settings.output = next();
    } else if (a == "--plots") {
      settings.plots = next();
    } else if (a == "--threads") {
      settings.threads = std::stoi(next());
    } else {
      std::cerr << "usage: example_vocab_evaluation [--quick] [--output FILE.md] [--plots DIR] [--threads T]\n";
      return 2;
    }
  }
  const auto started = std::chrono::steady_clock::now();
  const int threads = settings.threads;

  // The world and two sequences through it along different routes: one to build the vocabulary, one to test it.
  const cairn::CeilingWorldOptions world_options{.patch_size = 8, .seed = 1};
  const cairn::CeilingWorld world = cairn::make_ceiling_world(world_options);
  const std::size_t waypoints = settings.quick ? 6 : 30;
  const auto train = cairn::make_ceiling_camera_sequence(world, {.waypoints = waypoints, .seed = 11});
  const auto test = cairn::make_ceiling_camera_sequence(world, {.waypoints = waypoints, .seed = 12});
  const std::size_t K = settings.quick ? 100 : 300;
  const double epsilon = 0.15, th_s = 0.15;

  std::ostringstream md;
  md << "# Enhanced vocabulary: the evaluation of Rituerto et al. (2016) on synthetic ceiling-camera sequences\n\n";
  md << "<!-- Generated by scripts/evaluate_vocab.sh (examples/vocab_evaluation); edit the program, not this file. "
        "-->\n\n";
  md << introduction;

  const Store train_store = make_store(train, {});
  const std::vector<std::size_t> train_rows = features_of(train, all_sets(train));
  const std::vector<std::size_t> test_rows = features_of(test, all_sets(test));
  cairn::SetDistanceOptions distance_options;
  distance_options.threads.count = threads;
  const Eigen::MatrixXd train_distances = cairn::set_distance_matrix(train_store, distance_options);
  distance_options.penalty.enabled = false;
  const Eigen::MatrixXd train_distances_flat = cairn::set_distance_matrix(train_store, distance_options);

  std::size_t train_annotated = 0, test_annotated = 0;
  for (const auto o : train.object) train_annotated += cairn::is_noise(o) ? 0 : 1;
  for (const auto o : test.object) test_annotated += cairn::is_noise(o) ? 0 : 1;
  md << "## Data\n\n";
  md << "| sequence | frames | tracked sets | features | on an annotated object |\n|---|---|---|---|---|\n";
  md << "| training | " << train.frames() << " | " << train.sets() << " | " << train.descriptors.rows() << " | "
     << train_annotated << " |\n";
  md << "| test | " << test.frames() << " | " << test.sets() << " | " << test.descriptors.rows() << " | "
     << test_annotated << " |\n\n";

  // ---- Table 1: normalized entropy of the objects over classes and words.
  const std::vector<cairn::cluster_label> test_objects(test.object.begin(), test.object.end());
  const std::vector<Method> methods{
      {"DBSCAN (ε = " + fixed(epsilon, 2) + ")", cairn::SetClustering::dbscan, epsilon},
      {"agglomerative (th_S = " + fixed(th_s, 2) + ")", cairn::SetClustering::agglomerative, th_s},
      {"DBSCAN (ε = " + fixed(epsilon, 2) + "), no altitude (f = 1)", cairn::SetClustering::dbscan, epsilon, false}};
  std::vector<double> table_classes, table_words;  // mean entropies per method, then k-means over words
  md << "## Table 1: normalized entropy of the objects over classes and words\n\n";
  md << "| vocabulary | classes | words | over classes | over words | per object over words (lamp, halogen, wall "
        "light, window) | effective classes / words per object |\n|---|---|---|---|---|---|---|\n";
  // 2^(H · log2 n): the number of equally used classes (words) with the same entropy, averaged over the objects.
  const auto effective = [](const cairn::ObjectEntropy& e) {
    double sum = 0;
    for (const double h : e.entropy) sum += std::exp2(h * std::log2(static_cast<double>(e.categories)));
    return sum / static_cast<double>(e.entropy.size());
  };
  std::size_t enhanced_words = K;
  for (const Method& m : methods) {
    const auto classes = cairn::classify_sets(m.altitude ? train_distances : train_distances_flat,
                                              class_options(m.clustering, m.parameter, threads));
    const auto vocabulary = cairn::build_vocabulary(train_store, classes, vocabulary_options(K, m.altitude, threads));
    if (&m == &methods.front()) enhanced_words = vocabulary.size();
    const auto assignments = assign(vocabulary, test, test_rows, threads);
    const auto over_classes = cairn::object_entropy(
        test_objects, classes_at(vocabulary, assignments, std::numeric_limits<double>::infinity(), false),
        {.categories = vocabulary.class_count});
    const auto over_words = cairn::object_entropy(
        test_objects, classes_at(vocabulary, assignments, std::numeric_limits<double>::infinity(), true),
        {.categories = vocabulary.size()});
    md << "| " << m.name << " | " << vocabulary.class_count << " | " << vocabulary.size() << " | "
       << fixed(over_classes.mean) << " | " << fixed(over_words.mean) << " |";
    table_classes.push_back(over_classes.mean);
    table_words.push_back(over_words.mean);
    for (std::size_t o = 0; o < over_words.entropy.size(); ++o)
      md << (o ? ", " : " ") << fixed(over_words.entropy[o], 2);
    md << " | " << fixed(effective(over_classes), 1) << " / " << fixed(effective(over_words), 1) << " |\n";
  }
  {
    const auto vocabulary =
        cairn::build_kmeans_vocabulary(train_store, vocabulary_options(enhanced_words, true, threads));
    const auto assignments = assign(vocabulary, test, test_rows, threads);
    const auto over_words = cairn::object_entropy(
        test_objects, classes_at(vocabulary, assignments, std::numeric_limits<double>::infinity(), true),
        {.categories = vocabulary.size()});
    md << "| plain k-means | — | " << vocabulary.size() << " | — | " << fixed(over_words.mean) << " |";
    table_words.push_back(over_words.mean);
    for (std::size_t o = 0; o < over_words.entropy.size(); ++o)
      md << (o ? ", " : " ") << fixed(over_words.entropy[o], 2);
    md << " | — / " << fixed(effective(over_words), 1) << " |\n";
  }
  md << "| Rituerto et al., Table 1 (DBSCAN / agglomerative / k-means) | | | 0.275 / 0.394 / — | ≈ 0.48 for all three "
        "| | |\n\n";
  md << "Over words the plain k-means vocabulary gives " << fixed(table_words.back())
     << ", close to the paper's ≈ 0.48; "
     << "the enhanced vocabularies give " << fixed(table_words[0]) << " (DBSCAN) and " << fixed(table_words[1])
     << " (agglomerative), higher, where the paper found all three alike. Over classes ours are "
     << fixed(table_classes[0]) << " and " << fixed(table_classes[1])
     << " against the paper's 0.275 and 0.394: each "
        "object spreads over many more of the classes than in the paper (the last column: the number of equally used "
        "classes or words with the same entropy). Two properties of the synthetic data cause it. Every object kind "
        "has 3 appearance variants × 2 key-points (4 on windows), so it needs at least 6 classes; and tracks are "
        "short (a track is lost with probability 0.1 per frame, frames 0.3 m apart, where the paper tracks at "
        "30 frames per second), so one key-point's sets often cover disjoint altitude ranges and the penalty f (up to "
        "5× beyond a 0.3 rad difference) keeps them apart. Without the penalty (third row) the same DBSCAN makes "
        "fewer classes and the entropy over classes is "
     << fixed(table_classes[2])
     << ". The enhanced vocabulary's many classes each get at least one word (k_i ≥ 1), which spreads an object "
        "over more words than k-means does.\n\n";

  // ---- Fig. 6: accuracy against th_S, ε and K (70 % of the training sets build the vocabulary, 30 % test it; the
  // true class of a test feature is its set's class from clustering all the sets).
  std::vector<std::size_t> order = all_sets(train);
  cairn::Rng rng(3);
  cairn::shuffle(order.begin(), order.end(), rng);
  const std::size_t cut = order.size() * 7 / 10;
  std::vector<std::size_t> fit_sets(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(cut));
  std::vector<std::size_t> held_sets(order.begin() + static_cast<std::ptrdiff_t>(cut), order.end());
  std::sort(fit_sets.begin(), fit_sets.end());
  std::sort(held_sets.begin(), held_sets.end());
  const Store fit_store = make_store(train, fit_sets);
  const std::vector<std::size_t> held_rows = features_of(train, held_sets);
  std::vector<std::size_t> set_of_row(static_cast<std::size_t>(train.descriptors.rows()));
  for (std::size_t set = 0; set < train.sets(); ++set) {
    for (std::size_t f = train.set_offsets[set]; f < train.set_offsets[set + 1]; ++f) set_of_row[f] = set;
  }

  struct Point {
    double x, total, average, s_prime, intra;
    std::size_t classes, non_paired;
  };
  const auto evaluate = [&](cairn::SetClustering clustering, double parameter, std::size_t k) {
    const auto classes = cairn::classify_sets(train_distances, class_options(clustering, parameter, threads));
    cairn::SetClasses fit;
    fit.class_count = classes.class_count;
    fit.non_paired_class = classes.non_paired_class;
    fit.sets_per_class.assign(classes.class_count, 0);
    for (const std::size_t set : fit_sets) {
      fit.class_of_set.push_back(classes.class_of_set[set]);
      ++fit.sets_per_class[classes.class_of_set[set]];
    }
    const auto vocabulary = cairn::build_vocabulary(fit_store, fit, vocabulary_options(k, true, threads));
    const auto assignments = assign(vocabulary, train, held_rows, threads);
    std::vector<cairn::cluster_label> truth(held_rows.size());
    for (std::size_t i = 0; i < held_rows.size(); ++i) truth[i] = classes.class_of_set[set_of_row[held_rows[i]]];
    const auto accuracy = cairn::class_accuracy(
        truth, classes_at(vocabulary, assignments, std::numeric_limits<double>::infinity(), false));
    std::optional<cairn::cluster_label> excluded;
    if (classes.non_paired_class != cairn::SetClasses::no_class) excluded = classes.non_paired_class;
    const auto all_classes = feature_classes(train_store, classes);
    Point p{parameter, accuracy.total, accuracy.average, 0, 0, classes.class_count, 0};
    if (excluded) p.non_paired = classes.sets_per_class[*excluded];
    try {
      p.s_prime = cairn::normalized_inverse_pixel_deviation(train.patches, all_classes,
                                                            {.max_deviation = 127.5, .excluded_class = excluded})
                      .mean;
    } catch (const cairn::invalid_input&) {
      p.s_prime = std::nan("");  // every set non-paired: no class to measure
    }
    p.intra = cairn::intra_class_distance(train_distances, classes.class_of_set, {.excluded_class = excluded}).mean;
    return p;
  };

  md << "## Fig. 6: accuracy and S′ against th_S, ε and K\n\n";
  md << "70 % of the training sequence's tracked sets (" << fit_sets.size() << " sets, " << fit_store.size()
     << " features) build the vocabulary; the other 30 % (" << held_sets.size() << " sets, " << held_rows.size()
     << " features) are classified. A feature is correct when the class of its nearest word is the class its set "
        "got when all the sets were clustered. S′ uses S_max = 127.5 (8-bit gray levels) and leaves the non-paired "
        "class out, as does the intra-class distance.\n\n";
  std::vector<double> grid;
  for (int i = 1; i <= 10; ++i) {
    if (!settings.quick || i % 3 == 0) grid.push_back(0.05 * i);  // quick: 0.15, 0.3, 0.45
  }
  const std::vector<std::size_t> k_grid =
      settings.quick ? std::vector<std::size_t>{50, 100} : std::vector<std::size_t>{50, 100, 200, 300, 500, 800};
  struct Panel {
    std::string file, title, x_label;
    cairn::SetClustering clustering;
    bool sweep_k;
  };
  const std::vector<Panel> panels{{"vocab_evaluation_fig6a.svg", "(a) agglomerative, K = " + std::to_string(K), "th_S",
                                   cairn::SetClustering::agglomerative, false},
                                  {"vocab_evaluation_fig6b.svg", "(b) DBSCAN, K = " + std::to_string(K), "epsilon",
                                   cairn::SetClustering::dbscan, false},
                                  {"vocab_evaluation_fig6c.svg", "(c) agglomerative, th_S = " + fixed(th_s, 2), "K",
                                   cairn::SetClustering::agglomerative, true},
                                  {"vocab_evaluation_fig6d.svg", "(d) DBSCAN, epsilon = " + fixed(epsilon, 2), "K",
                                   cairn::SetClustering::dbscan, true}};
  std::vector<std::vector<Point>> panel_points;
  for (const Panel& panel : panels) {
    std::vector<Point> points;
    if (panel.sweep_k) {
      for (const std::size_t k : k_grid) {
        Point p = evaluate(panel.clustering, panel.clustering == cairn::SetClustering::dbscan ? epsilon : th_s, k);
        p.x = static_cast<double>(k);
        points.push_back(p);
      }
    } else {
      for (const double g : grid) points.push_back(evaluate(panel.clustering, g, K));
    }
    md << "**Fig. 6" << panel.title << "**\n\n| " << panel.x_label
       << " | A_Total | A_Average | S′ | intra-class distance | classes | non-paired sets "
          "|\n|---|---|---|---|---|---|---|\n";
    std::vector<double> x, total, average, s_prime;
    for (const Point& p : points) {
      md << "| " << (panel.sweep_k ? fixed(p.x, 0) : fixed(p.x, 2)) << " | " << fixed(p.total) << " | "
         << fixed(p.average) << " | " << fixed(p.s_prime) << " | " << fixed(p.intra) << " | " << p.classes << " | "
         << p.non_paired << " |\n";
      x.push_back(p.x);
      total.push_back(p.total);
      average.push_back(p.average);
      s_prime.push_back(std::isfinite(p.s_prime) ? p.s_prime : 0.0);
    }
    md << "\n![Fig. 6" << panel.title << "](" << panel.file << ")\n\n";
    cairn::io::SvgPlot plot({.title = "Fig. 6" + panel.title,
                             .x_label = panel.x_label,
                             .y_label = "accuracy, S'",
                             .y_range = std::pair{0.0, 1.0},
                             .legend_position = cairn::io::LegendPosition::bottom_right});
    plot.line(x, total, {.label = "A_Total", .color = "#D55E00"});
    plot.line(x, average, {.label = "A_Average", .color = "#0072B2"});
    plot.line(x, s_prime, {.label = "S'", .color = "#009E73"});
    write_plot(settings, panel.file, plot);
    panel_points.push_back(points);
  }
  {
    // Describe the curves from the parameter with the most classes on: below it nearly every set is non-paired.
    const auto from_most_classes = [](const std::vector<Point>& points) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < points.size(); ++i) {
        if (points[i].classes > points[best].classes) best = i;
      }
      return best;
    };
    const auto& a = panel_points[0];
    const auto& b = panel_points[1];
    const std::size_t a0 = from_most_classes(a), b0 = from_most_classes(b);
    double lo = 1, hi = 0;
    for (std::size_t i = a0; i < a.size(); ++i) lo = std::min(lo, a[i].average), hi = std::max(hi, a[i].average);
    md << "Compared with the paper's Fig. 6 (it plots these curves without tabulating them). From th_S = "
       << fixed(a[a0].x, 2) << " (the most classes) up, the agglomerative vocabulary's A_Total grows with th_S (from "
       << fixed(a[a0].total) << " to " << fixed(a.back().total) << " at th_S = " << fixed(a.back().x, 2)
       << ") while A_Average stays between " << fixed(lo, 2) << " and " << fixed(hi, 2) << ", and S′ falls (from "
       << fixed(a[a0].s_prime) << " to " << fixed(a.back().s_prime)
       << "), as in the paper: larger classes take in less alike sets. DBSCAN reaches higher accuracies than "
          "agglomerative clustering, as in the paper, because it makes fewer, larger classes (from ε = "
       << fixed(b[b0].x, 2) << ": " << b[b0].classes << " classes and A_Total " << fixed(b[b0].total)
       << "; at ε = " << fixed(b.back().x, 2) << ": " << b.back().classes << " classes and " << fixed(b.back().total)
       << "). Neither accuracy changes much with K (panels c, d), as the paper found. Our S′ moves little because "
          "S_max is fixed at 127.5 and the synthetic patches' noise dominates their deviation. Below those "
          "parameters almost no set is close enough to another to pair (at 0.05 none), nearly every set lands in the "
          "non-paired class, and that one big class makes the accuracy high for nothing (the first rows of panels a "
          "and b): accuracy alone does not measure a vocabulary, which is why the paper reports S′ and the classes "
          "next to it.\n\n";
  }

  // ---- Fig. 9: object labelling through representative classes against th_M, with and without the altitude.
  md << "## Fig. 9: object precision and recall against th_M\n\n";
  md << "The vocabulary is built from the whole training sequence (DBSCAN, ε = " << fixed(epsilon, 2) << ", K = " << K
     << "); a class represents an object when ≥ 50 % of its training key-points lie on it (th_R = 50 %). Test "
        "key-points "
        "classified into a representative class of an object (nearest word at distance < th_M) are labelled with "
        "that object.\n\n";
  std::vector<double> th_m_grid;
  for (int i = 1; i <= 16; ++i) th_m_grid.push_back(0.05 * i);
  const std::vector<cairn::cluster_label> train_objects(train.object.begin(), train.object.end());
  const std::size_t th_m_report = 5;                                     // th_M = 0.3
  std::vector<std::vector<double>> reported_precision, reported_recall;  // [altitude ? 0 : 1][object]
  for (const bool altitude : {true, false}) {
    const Eigen::MatrixXd& distances = altitude ? train_distances : train_distances_flat;
    const auto classes = cairn::classify_sets(distances, class_options(cairn::SetClustering::dbscan, epsilon, threads));
    const auto vocabulary = cairn::build_vocabulary(train_store, classes, vocabulary_options(K, altitude, threads));
    const auto representatives =
        cairn::representative_classes(train_objects, feature_classes(train_store, classes), {.threshold = 0.5});
    const auto assignments = assign(vocabulary, test, test_rows, threads);
    const std::string label = altitude ? "(a) with the altitude penalty" : "(b) without the altitude (f = 1)";
    md << "**Fig. 9" << label << "**: " << classes.class_count << " classes, " << representatives.representative
       << " representative (per object:";
    for (std::size_t o = 0; o < representatives.objects.size(); ++o) {
      md << (o ? ", " : " ") << representatives.of_object[o].size();
    }
    md << ")\n\n| th_M |";
    for (std::size_t o = 0; o < representatives.objects.size(); ++o) {
      md << " " << object_names[representatives.objects[o]] << " P / R |";
    }
    md << "\n|---|";
    for (std::size_t o = 0; o < representatives.objects.size(); ++o) md << "---|";
    md << "\n";
    std::vector<std::vector<double>> precision(representatives.objects.size()), recall(representatives.objects.size());
    for (const double th_m : th_m_grid) {
      const auto labelling =
          cairn::object_labelling(representatives, test_objects, classes_at(vocabulary, assignments, th_m, false));
      md << "| " << fixed(th_m, 2) << " |";
      for (std::size_t o = 0; o < labelling.objects.size(); ++o) {
        md << " " << fixed(labelling.objects[o].precision, 2) << " / " << fixed(labelling.objects[o].recall, 2) << " |";
        precision[o].push_back(labelling.objects[o].precision);
        recall[o].push_back(labelling.objects[o].recall);
      }
      md << "\n";
    }
    reported_precision.emplace_back();
    reported_recall.emplace_back();
    for (std::size_t o = 0; o < precision.size(); ++o) {
      reported_precision.back().push_back(precision[o][th_m_report]);
      reported_recall.back().push_back(recall[o][th_m_report]);
    }
    const std::string file = altitude ? "vocab_evaluation_fig9a.svg" : "vocab_evaluation_fig9b.svg";
    md << "\n![Fig. 9" << label << "](" << file << ")\n\n";
    cairn::io::SvgPlot plot({.title = "Fig. 9" + label,
                             .x_label = "th_M",
                             .y_label = "precision (solid), recall (dashed)",
                             .y_range = std::pair{0.0, 1.0},
                             .legend_position = cairn::io::LegendPosition::outside_right});
    for (std::size_t o = 0; o < representatives.objects.size(); ++o) {
      const std::string color = cairn::io::okabe_ito_palette[o];
      plot.line(th_m_grid, precision[o], {.label = object_names[representatives.objects[o]], .color = color});
      plot.line(th_m_grid, recall[o], {.color = color, .dashed = true});
    }
    write_plot(settings, file, plot);
  }

  if (reported_recall.size() == 2 && reported_recall[0].size() == 4 && reported_recall[1].size() == 4) {
    const auto pr = [&](std::size_t a, std::size_t o) {
      return fixed(reported_precision[a][o], 2) + " / " + fixed(reported_recall[a][o], 2);
    };
    md << "At th_M = " << fixed(th_m_grid[th_m_report], 2) << " (precision / recall): round ceiling lamps " << pr(0, 0)
       << " with the altitude and " << pr(1, 0) << " without; halogen lamps " << pr(0, 1) << " and " << pr(1, 1)
       << "; wall lights " << pr(0, 2) << " and " << pr(1, 2) << "; windows " << pr(0, 3) << " and " << pr(1, 3)
       << ". The paper (Fig. 9) reports round-lamp recall above 90 % with precision below 50 %, the other objects "
          "precise with recall of about 20 % (wall lights) and 30 %, and without the altitude wall-light accuracy "
          "falling from about 20 % to 2 % and no round lamp detected at all. What carries over is the mechanism: "
          "without the altitude, the look-alikes' key-points join the round lamps' classes, most of those classes are "
          "then no longer ≥ 50 % round lamp, and the round lamps lose most of their recall. What does not: our "
          "precision is near 1 for every object, because nothing but the look-alikes resembles an object here and "
          "they are unannotated clutter the altitude removes, whereas the paper's offices hold many unlabelled lamps "
          "and signs like the labelled ones; and our other objects keep (or, without the penalty, gain) recall, since "
          "their variants are distinct and the flat distance only merges their classes into fewer, larger ones.\n\n";
  }
  md << R"(## Differences from the paper's setting

- Data: synthetic sequences of about 1 000 frames each with 32-value descriptors, instead of 1 879 and 2 142 real
  768 × 768 frames with 64-value SURF descriptors; every feature's object is known (the paper labelled 10 % of the
  images), and the patches are a linear image of the descriptor rather than pixels around the key-point.
- Scale: K = 300 words and 100–250 classes here against K = 3 000 and 342 classes in the paper.
- Parameters the paper leaves open, chosen here: ε = th_S = 0.15 for Table 1 and Fig. 9, minPts = 2, complete linkage
  for the agglomerative clustering, the set distances symmetrised by their maximum, every test feature classified by
  its nearest word (th_M = ∞) for Table 1 and Fig. 6; S_max = 127.5.
- The look-alikes are built to be told apart by the altitude alone, so Fig. 9b shows that the implementation uses
  the altitude as the method intends, not that real scenes need it.

Reproduce with `scripts/evaluate_vocab.sh` (Release build with -march=native; the results do not depend on the
number of threads).

)";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  md << "Run time " << fixed(seconds, 1) << " s" << (settings.quick ? " (quick mode)" : "") << ".\n";
  if (settings.output.empty()) {
    std::cout << md.str();
  } else {
    std::ofstream(settings.output) << md.str();
    std::cout << "wrote " << settings.output << " (" << fixed(seconds, 1) << " s)\n";
  }
  return 0;
}
