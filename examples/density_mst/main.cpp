// Group salient-point features into objects with the density-MST clusterer (Mundhenk et al. 2004, §2.2):
// build the density tree once, prune it, re-prune it with other parameters in O(n), place new features, and
// cluster again with another density policy (a Gaussian kernel).
// The scene is synthetic: 3 objects in view, 300 features of 14 dimensions (2 image coordinates + 12
// appearance values), so the program runs as it is. Replace make_scene() with your own features.
#include <cairn/cluster.hpp>
#include <cairn/core.hpp>

#include <Eigen/Core>

#include <cstdio>
#include <vector>

namespace {

struct Scene {
  Eigen::MatrixXf features;         // one row per feature
  std::vector<std::size_t> object;  // which object produced it (unknown to the clusterer)
};

/// Three objects at different places in the image, each with its own appearance; 100 features each.
Scene make_scene(std::uint64_t seed) {
  constexpr int objects = 3, per_object = 100, dims = 14;
  cairn::Rng rng(seed);
  Eigen::MatrixXf centre(objects, dims);
  for (int o = 0; o < objects; ++o) {
    centre(o, 0) = static_cast<float>(cairn::uniform_real(rng, 0.0, 10.0));  // image x
    centre(o, 1) = static_cast<float>(cairn::uniform_real(rng, 0.0, 7.5));   // image y
    for (int k = 2; k < dims; ++k) centre(o, k) = static_cast<float>(cairn::normal(rng, 0.0, 1.2));
  }
  Scene scene{Eigen::MatrixXf(objects * per_object, dims), {}};
  for (int i = 0; i < objects * per_object; ++i) {
    const int o = i / per_object;
    for (int k = 0; k < dims; ++k) {
      const double spread = k < 2 ? 0.6 : 0.35;
      scene.features(i, k) = centre(o, k) + static_cast<float>(cairn::normal(rng, 0.0, spread));
    }
    scene.object.push_back(static_cast<std::size_t>(o));
  }
  return scene;
}

void print_clusters(const char* title, const cairn::DensityMstClustering& c, const Scene& scene) {
  std::printf("%s: %zu clusters\n", title, c.cluster_count);
  for (std::size_t k = 0; k < c.cluster_count; ++k) {
    std::vector<std::size_t> votes(3, 0);  // how many features of each object fell into cluster k
    for (std::size_t i = 0; i < c.labels.size(); ++i)
      if (c.labels[i] == k) ++votes[scene.object[i]];
    std::printf("  cluster %zu: %3zu features (objects 0/1/2: %zu/%zu/%zu)", k, c.clusters[k].size, votes[0], votes[1],
                votes[2]);
    if (!c.clusters[k].centroid.empty()) {
      std::printf(", centre in the image (%.2f, %.2f)", c.clusters[k].centroid[0], c.clusters[k].centroid[1]);
    }
    std::printf("\n");
  }
}

}  // namespace

int main() {
  const Scene scene = make_scene(42);

  // Default parameters: the rules of Mundhenk et al. 2004 with the values of DensityMstParameters::paper().
  cairn::DensityMstClusterer clusterer;
  const auto& clustering = clusterer.fit(scene.features);  // O(d n²) tree, then O(n) pruning
  print_clusters("default parameters", clustering, scene);

  // Re-prune the same tree with the paper's rules (Mundhenk et al. 2004, eq. 1.3): a strict soft length rule in
  // pass 1, a single pass. No distances are recomputed.
  cairn::DensityMstParameters strict = clusterer.parameters();
  strict.selection = cairn::DensityMstSelection::rules;
  strict.C1 = 3.0;
  strict.passes = 1;
  print_clusters("C1 = 3, one pass", clusterer.re_prune(strict), scene);

  // Or prune any tree with the free function (the same result as re_prune).
  cairn::DensityMstParameters loose{
      .C1 = 0.5, .K1 = 0.0, .C2 = 4.0, .K2 = 0.5, .min_members = 5, .selection = cairn::DensityMstSelection::rules};
  print_clusters("C1 = 0.5, K1 = 0", cairn::prune(clusterer.tree(), loose), scene);

  // Back to the defaults, then place new features: one near object 0's first feature, one far from everything.
  clusterer.re_prune(cairn::DensityMstParameters{});
  Eigen::VectorXf near = scene.features.row(0).transpose();
  near[0] += 0.1f;
  Eigen::VectorXf far = Eigen::VectorXf::Constant(14, 25.0f);
  for (const auto* query : {&near, &far}) {
    const auto p = clusterer.predict(*query);
    std::printf("new feature -> cluster %zu (parent %zu at distance %.3f)%s\n", p.label, p.parent, p.edge_length,
                p.long_edge ? ", an unusually long edge" : "");
  }
  // With the rules, a far feature starts a new cluster only when the hard length rule says so (a single point is
  // smaller than any minimum size): give the last pass a maximum edge length.
  cairn::DensityMstParameters hard = cairn::DensityMstParameters{};
  hard.selection = cairn::DensityMstSelection::rules;
  hard.L2 = 10.0;
  clusterer.re_prune(hard);
  std::printf("with L2 = 10 the far feature %s\n",
              clusterer.predict(far).new_cluster ? "starts a new cluster" : "joins a cluster");

  // The clusterer is a template on its metric and its density policy, deduced from the objects it is given: here
  // a Gaussian kernel density (ρ_i = Σ_j exp(−(δ/h)²), as in density-peaks clustering) instead of the paper's
  // ρ = 1/Σδ. Any type with contribution(distance) and finish(sum) is a density policy (cairn::DensityPolicy).
  cairn::DensityMstClusterer gaussian(cairn::DensityMstParameters{}, cairn::Euclidean{},
                                      cairn::GaussianKernel{.bandwidth = 2.0});
  print_clusters("Gaussian kernel density, h = 2", gaussian.fit(scene.features), scene);
  const auto g = gaussian.predict(near);  // predict uses the same kernel for the new feature's density
  std::printf("near feature under the Gaussian density -> cluster %zu (density %.2f)\n", g.label, g.density);
  return 0;
}
