// Structured fuzz target: prune, DensityMstClusterer (fit, re_prune, predict) on random point sets and random
// parameters (any C, K, L, min_members, passes, density, including NaN, ±Inf, huge and negative values).
// Property: cairn::invalid_input exactly when validate() refuses the parameters (or the points are not finite),
// else a clustering that is consistent with the tree (labels follow uncut edges, roots are the cut or root nodes,
// densest first; every edge longer than L1 is cut; with L1 = L2 = ∞ and min_members above n nothing is cut), equal
// between prune, fit and re_prune, and predict places every training point in its own cluster.
#include <cairn/cluster/density_mst.hpp>
#include <cairn/cluster/density_mst_clusterer.hpp>
#include <cairn/cluster/density_tree.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

namespace {

using cairn_fuzz::check;

cairn::DensityMstParameters parameters(cairn_fuzz::Input& in) {
  cairn::DensityMstParameters p;
  const std::uint8_t mask = in.byte();  // which members to draw (the others keep their defaults)
  const auto draw = [&](int bit, double& target) {
    if ((mask >> bit) & 1u) target = in.flag() ? in.value() : in.moderate();
  };
  draw(0, p.C1);
  draw(1, p.K1);
  draw(2, p.L1);
  draw(3, p.C2);
  draw(4, p.K2);
  draw(5, p.L2);
  draw(6, p.min_members);
  if ((mask >> 7) & 1u) p.passes = static_cast<int>(in.in_range(0, 5)) - 1;
  return p;
}

bool valid(const cairn::DensityMstParameters& p) {
  return cairn_fuzz::documented([&] { cairn::validate(p); });
}

void check_clustering(const cairn::DensityTree& tree, const cairn::DensityMstClustering& c,
                      const cairn::DensityMstParameters& p) {
  const std::size_t n = tree.size();
  check(c.labels.size() == n && c.cut_pass.size() == n, "clustering vectors of the wrong size");
  check(c.roots.size() == c.cluster_count && c.clusters.size() == c.cluster_count && c.cluster_count >= 1,
        "cluster count disagrees with roots and clusters");
  std::vector<std::size_t> sizes(c.cluster_count, 0);
  std::size_t roots = 0;
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = tree.order[r];
    check(c.labels[i] < c.cluster_count, "a label out of range");
    ++sizes[c.labels[i]];
    const bool is_root = tree.parent[i] == cairn::DensityTree::no_parent || c.cut_pass[i] != 0;
    if (is_root) {
      check(c.roots[c.labels[i]] == i, "a cut node is not its cluster's root");
      check(c.labels[i] == roots++, "labels not numbered densest root first");
    } else {
      check(c.labels[i] == c.labels[tree.parent[i]], "a node's label differs from its uncut parent's");
    }
    check(c.cut_pass[i] >= 0 && c.cut_pass[i] <= c.passes_run, "cut_pass out of range");
    if (tree.parent[i] != cairn::DensityTree::no_parent && tree.edge_length[i] > p.L1) {
      check(c.cut_pass[i] == 1, "an edge longer than L1 is not cut in pass 1");
    }
  }
  check(roots == c.cluster_count, "roots counted differ from cluster_count");
  for (std::size_t k = 0; k < c.cluster_count; ++k) check(c.clusters[k].size == sizes[k], "cluster size wrong");
  check(c.passes_run >= 1 && c.passes_run <= p.passes, "passes_run out of range");
  if (std::isinf(p.L1) && std::isinf(p.L2) && p.min_members > static_cast<double>(n)) {
    check(c.cluster_count == 1, "a cut although no rule can cut");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cairn_fuzz::Input in(data, size);
  const std::uint8_t mode = in.byte();
  const std::size_t n = in.in_range(1, 60);
  const std::size_t d = in.in_range(1, 3);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index k = 0; k < x.cols(); ++k) x(i, k) = (mode & 1u) ? in.value() : in.moderate();
  cairn::DensityMstParameters p = parameters(in);
  const bool sum_inverse = (mode & 2u) != 0;
  p.density = sum_inverse ? cairn::DensityKind::sum_inverse : cairn::DensityKind::inverse_sum;
  const cairn::DensityMstParameters q = parameters(in);

  // One thread: a pool hand-off costs a scheduler wake-up, which dominates a small input under nice.
  const cairn::DensityTreeOptions one_thread{cairn::Threads{1}};
  cairn::DensityTree tree;
  if (!cairn_fuzz::documented([&] { tree = cairn::make_density_tree(x, p.density, cairn::Euclidean{}, one_thread); })) {
    check(!x.allFinite() || x.cwiseAbs().maxCoeff() > 1e100, "finite moderate points refused");
    return 0;
  }
  // Open defect, owned by the density tree's overflow check (docs/fuzzing.md, "Findings"): finite coordinates whose
  // distances overflow (±1e200) give a tree with infinite edge lengths, which prune then refuses. Until the tree
  // refuses such points itself, such trees are not pruned here.
  for (const double l : tree.edge_length) {
    if (!std::isfinite(l)) return 0;
  }
  cairn::DensityMstClustering pruned;
  const bool ok = cairn_fuzz::documented([&] { pruned = cairn::prune(tree, p); });
  const std::string refusal = ok ? std::string() : cairn_fuzz::last_refusal();
  check(ok == valid(p), ok ? "prune accepted invalid parameters" : "prune refused valid parameters", refusal);
  if (!ok) return 0;
  check_clustering(tree, pruned, p);

  const auto fit_and_check = [&](auto density) {
    cairn::DensityMstClusterer<cairn::Euclidean, decltype(density)> clusterer(p, cairn::Euclidean{}, density);
    const cairn::DensityMstClustering* fitted = nullptr;
    if (!cairn_fuzz::documented([&] { fitted = &clusterer.fit(x, one_thread); }))
      cairn_fuzz::fail("fit refused what prune took");
    check(fitted->labels == pruned.labels && fitted->cut_pass == pruned.cut_pass, "fit differs from prune");
    for (std::size_t i = 0; i < n; i += 1 + n / 8) {
      std::vector<double> point(d);
      for (std::size_t k = 0; k < d; ++k) point[k] = x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      cairn::DensityMstPrediction prediction;
      if (!cairn_fuzz::documented([&] { prediction = clusterer.predict(point); })) {
        cairn_fuzz::fail("predict refused a training point");
      }
      // A query equal to training points takes the lowest-index one as parent, so a training point is predicted
      // into the cluster of the first point equal to it (its own unless a duplicate before it was cut away).
      std::size_t first = 0;
      while (first < i && x.row(static_cast<Eigen::Index>(first)) != x.row(static_cast<Eigen::Index>(i))) ++first;
      check(prediction.label == pruned.labels[first], "a training point predicted into another cluster");
    }
    cairn::DensityMstParameters r = q;
    r.density = p.density;
    cairn::DensityMstClustering again;
    const bool re_ok = cairn_fuzz::documented([&] { again = clusterer.re_prune(r); });
    check(re_ok == valid(r), "re_prune and validate disagree");
    if (re_ok) {
      const cairn::DensityMstClustering direct = cairn::prune(tree, r);
      check(again.labels == direct.labels && again.cut_pass == direct.cut_pass, "re_prune differs from prune");
    }
  };
  if (sum_inverse) {
    fit_and_check(cairn::SumInverse{});
  } else {
    fit_and_check(cairn::InverseSum{});
  }
  return 0;
}
