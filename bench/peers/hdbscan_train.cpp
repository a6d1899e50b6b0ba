// How the density-MST defaults were chosen: cairn::train_density_mst (adjusted Rand objective) on the generated
// family of bench/peers/hdbscan_family.py, for each density policy and several seeds; scored on a second family
// drawn with another seed. Independent of the `cairn` tool.
//   hdbscan_train DIR TRAINING_LIST VALIDATION_LIST [SEEDS] [EVALUATIONS] [DENSITY]
// DIR holds NAME.csv (features) and NAME.truth (labels, one per line) for every name in the two list files.
// Prints, per density: the mean ARI on both families of DensityMstParameters::paper() and DensityMstParameters{}
// (the library's defaults) with that density; of the stability selection with min_members = 5, 10, 15, 20, 30
// (how the default min_members was chosen); and, per seed, of the rules' parameters found by training (hard lengths
// L1 = L2 = +inf: absolute lengths are not scale-free, so they are not trained). DENSITY: inverse_sum,
// sum_inverse or both (default).
#include <cairn/cluster/density_mst_training.hpp>
#include <cairn/io/csv_reader.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct Family {
  std::vector<Eigen::MatrixXd> points;
  std::vector<std::vector<std::size_t>> labels;
};

Family read_family(const std::string& dir, const std::string& list) {
  Family f;
  std::ifstream names(list);
  for (std::string name; names >> name;) {
    const auto table = cairn::io::read_csv(dir + "/" + name + ".csv");
    f.points.emplace_back(table.matrix());
    std::ifstream truth(dir + "/" + name + ".truth");
    std::vector<std::size_t> y;
    for (long v; truth >> v;) y.push_back(static_cast<std::size_t>(v));
    f.labels.push_back(std::move(y));
  }
  return f;
}

void print(const char* what, const cairn::DensityMstParameters& p, double train_ari, double validation_ari) {
  std::printf(
      "%-22s selection=%s density=%s C1=%.4g K1=%.4g C2=%.4g K2=%.4g min_members=%.4g passes=%d | ARI %.4f / %.4f\n",
      what, cairn::to_string(p.selection), cairn::to_string(p.density), p.C1, p.K1, p.C2, p.K2, p.min_members, p.passes,
      train_ari, validation_ari);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: hdbscan_train DIR TRAINING_LIST VALIDATION_LIST [SEEDS] [EVALUATIONS]\n");
    return 2;
  }
  const Family training = read_family(argv[1], argv[2]), validation = read_family(argv[1], argv[3]);
  const int seeds = argc > 4 ? std::atoi(argv[4]) : 3;
  const std::size_t evaluations = argc > 5 ? static_cast<std::size_t>(std::atol(argv[5])) : 1500;
  const std::string which = argc > 6 ? argv[6] : "both";
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  for (const auto density : {cairn::DensityKind::inverse_sum, cairn::DensityKind::sum_inverse}) {
    if (which != "both" && which != cairn::to_string(density)) continue;
    const auto train = cairn::make_labelled_density_mst_training_scenes(training.points, training.labels, density);
    const auto valid = cairn::make_labelled_density_mst_training_scenes(validation.points, validation.labels, density);
    for (const auto& [name, preset] : {std::pair{"paper()", cairn::DensityMstParameters::paper()},
                                       std::pair{"DensityMstParameters{}", cairn::DensityMstParameters{}}}) {
      auto p = preset;
      p.density = density;
      print(name, p, cairn::evaluate_density_mst_parameters(train, p).mean_adjusted_rand,
            cairn::evaluate_density_mst_parameters(valid, p).mean_adjusted_rand);
    }
    for (const double members : {5.0, 10.0, 15.0, 20.0, 30.0}) {
      cairn::DensityMstParameters p;
      p.selection = cairn::DensityMstSelection::stability;
      p.min_members = members;
      p.density = density;
      print("stability", p, cairn::evaluate_density_mst_parameters(train, p).mean_adjusted_rand,
            cairn::evaluate_density_mst_parameters(valid, p).mean_adjusted_rand);
    }
    for (int seed = 1; seed <= seeds; ++seed) {
      cairn::DensityMstTrainingOptions options;
      options.seed = static_cast<std::uint64_t>(seed);
      options.objective = cairn::DensityMstTrainingObjective::adjusted_rand;
      options.max_evaluations = evaluations;
      options.bounds.inverse_length_max = 1e-12;  // L1, L2 effectively +inf
      const auto r = cairn::train_density_mst(train, valid, options);
      auto p = r.parameters;
      p.L1 = p.L2 = cairn::DensityMstParameters::no_limit;
      char what[32];
      std::snprintf(what, sizeof what, "trained, seed %d", seed);
      print(what, p, cairn::evaluate_density_mst_parameters(train, p).mean_adjusted_rand,
            cairn::evaluate_density_mst_parameters(valid, p).mean_adjusted_rand);
    }
  }
  return 0;
}
