// The density-MST side of bench/peers/hdbscan_compare.sh: clusters CSV files with cairn::prune (Mundhenk et al.
// 2004) and writes one label per line. Independent of the `cairn` tool.
//   hdbscan_driver [--paper] [--set NAME=VALUE]... OUT_DIR TAG FILE.csv...
// For each FILE.csv (a header row, numeric columns, every column a feature) writes OUT_DIR/<name>.<TAG>: the labels
// of cairn::prune(DensityTree of the rows, parameters) — cairn::DensityMstParameters{} (the library's defaults), or
// DensityMstParameters::paper() with --paper, or DensityMstParameters::stability_selection() with --stability — after
// the overrides --set C1=2.5 (members: C1 K1 L1 C2 K2 L2 min_members passes density=inverse_sum|sum_inverse). Double
// precision, Euclidean distance, one thread.
#include <cairn/cluster/density_mst.hpp>
#include <cairn/io/csv_reader.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

void set(cairn::DensityMstParameters& p, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--set " + assignment + ": expected NAME=VALUE");
  const std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  if (name == "density") {
    p.density = cairn::parse_density_kind(value, "hdbscan_driver");
    return;
  }
  const double v = std::stod(value);
  if (name == "C1")
    p.C1 = v;
  else if (name == "K1")
    p.K1 = v;
  else if (name == "L1")
    p.L1 = v;
  else if (name == "C2")
    p.C2 = v;
  else if (name == "K2")
    p.K2 = v;
  else if (name == "L2")
    p.L2 = v;
  else if (name == "min_members")
    p.min_members = v;
  else if (name == "passes")
    p.passes = static_cast<int>(v);
  else
    throw std::invalid_argument("--set " + assignment + ": unknown parameter");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    cairn::DensityMstParameters p{};
    std::vector<std::string> sets, positional;
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--paper")
        p = cairn::DensityMstParameters::paper();
      else if (arg == "--stability")
        p = cairn::DensityMstParameters::stability_selection();
      else if (arg == "--set" && a + 1 < argc)
        sets.emplace_back(argv[++a]);
      else
        positional.push_back(arg);
    }
    for (const auto& s : sets) set(p, s);
    cairn::validate(p, "hdbscan_driver");
    if (positional.size() < 3) {
      std::fprintf(stderr,
                   "usage: hdbscan_driver [--paper|--stability] [--set NAME=VALUE]... OUT_DIR TAG FILE.csv...\n");
      return 2;
    }
    const std::filesystem::path out = positional[0];
    const std::string tag = positional[1];
    for (std::size_t f = 2; f < positional.size(); ++f) {
      const std::filesystem::path file = positional[f];
      const cairn::io::CsvTable table = cairn::io::read_csv(file);
      const auto x = table.matrix();
      const cairn::DensityTree tree = cairn::make_density_tree(x, p.density, cairn::Euclidean{}, {cairn::Threads{1}});
      const cairn::DensityMstClustering c = cairn::prune(tree, p);
      std::ofstream o(out / (file.stem().string() + "." + tag));
      for (const std::size_t label : c.labels) o << label << '\n';
      if (!o) throw std::runtime_error("cannot write " + (out / (file.stem().string() + "." + tag)).string());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hdbscan_driver: %s\n", e.what());
    return 2;
  }
  return 0;
}
