// Density-MST pruning against a brute-force oracle on random trees (explicit recursion over children lists, a
// member list per component), re-prune = fresh prune, label order and summaries, and rejected input.
#include <cairn/cluster.hpp>
#include <cairn/core.hpp>
#include <cairn/measure/pair_counting.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::size_t none = cairn::DensityTree::no_parent;

/// A random tree: a random density order, each node's parent uniform among the denser nodes, integer lengths in
/// [0, 12] (ties and zeros on purpose) with a few long ones.
cairn::DensityTree random_tree(cairn::Rng& rng, std::size_t n) {
  cairn::DensityTree tree;
  tree.order.resize(n);
  for (std::size_t i = 0; i < n; ++i) tree.order[i] = i;
  cairn::shuffle(tree.order.begin(), tree.order.end(), rng);
  tree.rank.resize(n);
  tree.density.resize(n);
  tree.parent.assign(n, none);
  tree.edge_length.assign(n, 0.0);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = tree.order[r];
    tree.rank[i] = r;
    tree.density[i] = static_cast<double>(n - r);
    if (r == 0) continue;
    tree.parent[i] = tree.order[cairn::uniform_index(rng, r)];
    double l = static_cast<double>(cairn::uniform_index(rng, 13));
    if (cairn::uniform01(rng) < 0.05) l *= 10;
    tree.edge_length[i] = l;
  }
  tree.subtree_size.assign(n, 1);
  for (std::size_t r = n; r-- > 1;) tree.subtree_size[tree.parent[tree.order[r]]] += tree.subtree_size[tree.order[r]];
  return tree;
}

cairn::DensityMstParameters random_parameters(cairn::Rng& rng) {
  cairn::DensityMstParameters p;
  p.selection = cairn::DensityMstSelection::rules;
  p.C1 = cairn::uniform_real(rng, -0.5, 3.0);
  p.K1 = cairn::uniform_real(rng, -1.0, 2.0);
  p.L1 = cairn::uniform01(rng) < 0.5 ? inf : cairn::uniform_real(rng, 5.0, 100.0);
  p.C2 = cairn::uniform_real(rng, -0.5, 3.0);
  p.K2 = cairn::uniform_real(rng, -1.0, 2.0);
  p.L2 = cairn::uniform01(rng) < 0.5 ? inf : cairn::uniform_real(rng, 5.0, 100.0);
  p.min_members = cairn::uniform_real(rng, 0.0, 8.0);
  p.passes = 1 + static_cast<int>(cairn::uniform_index(rng, 4));
  return p;
}

struct OracleResult {
  std::vector<std::size_t> labels;
  std::vector<int> cut_pass;
};

/// The pruning rules of Mundhenk et al. 2004 (§2.2) as literally as possible: recursive post-order over explicit
/// children lists
/// (children in index order), component member lists, statistics from the member lists.
OracleResult oracle_prune(const cairn::DensityTree& tree, const cairn::DensityMstParameters& p) {
  const std::size_t n = tree.parent.size();
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t i = 0; i < n; ++i)
    if (tree.parent[i] != none) children[tree.parent[i]].push_back(i);
  std::vector<int> cut(n, 0);
  const auto is_root = [&](std::size_t i) { return tree.parent[i] == none || cut[i] != 0; };
  for (int pass = 1; pass <= p.passes; ++pass) {
    const double C = pass == 1 ? p.C1 : p.C2, K = pass == 1 ? p.K1 : p.K2, L = pass == 1 ? p.L1 : p.L2;
    std::vector<std::size_t> roots;
    for (std::size_t i = 0; i < n; ++i)
      if (is_root(i)) roots.push_back(i);
    const std::vector<int> cut_before = cut;
    for (const std::size_t root : roots) {
      std::vector<std::size_t> members;
      std::vector<double> inner(n, 0.0);
      std::function<double(std::size_t)> collect = [&](std::size_t i) {
        members.push_back(i);
        double size = 1;
        for (const std::size_t k : children[i])
          if (cut_before[k] == 0) size += collect(k);
        inner[i] = size;
        return size;
      };
      collect(root);
      double sl = 0, sd = 0, edges = 0;
      for (const std::size_t i : members) {
        sd += inner[i];
        if (i != root) {
          sl += tree.edge_length[i];
          edges += 1;
        }
      }
      const double count = static_cast<double>(members.size());
      const double mean_l = edges > 0 ? sl / edges : 0.0, mean_d = sd / count;
      double vl = 0, vd = 0;
      for (const std::size_t i : members) {
        vd += (inner[i] - mean_d) * (inner[i] - mean_d);
        if (i != root) vl += (tree.edge_length[i] - mean_l) * (tree.edge_length[i] - mean_l);
      }
      const double sigma_l = edges > 0 ? std::sqrt(vl / edges) : 0.0, sigma_d = std::sqrt(vd / count);
      const double threshold = std::max(p.min_members, mean_d + K * sigma_d);
      std::function<double(std::size_t)> visit = [&](std::size_t i) {
        double s = 1;
        for (const std::size_t k : children[i]) {
          if (cut_before[k] != 0) continue;
          const double sk = visit(k);
          const double l = tree.edge_length[k];
          if (l > L || (l - mean_l > C * sigma_l && sk >= threshold)) {
            cut[k] = pass;
          } else {
            s += sk;
          }
        }
        return s;
      };
      visit(root);
    }
  }
  // Labels: components by root, roots ranked by density.
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < n; ++i)
    if (is_root(i)) roots.push_back(i);
  std::sort(roots.begin(), roots.end(), [&](std::size_t a, std::size_t b) { return tree.rank[a] < tree.rank[b]; });
  OracleResult result{std::vector<std::size_t>(n), cut};
  for (std::size_t label = 0; label < roots.size(); ++label) {
    std::function<void(std::size_t)> paint = [&](std::size_t i) {
      result.labels[i] = label;
      for (const std::size_t k : children[i])
        if (cut[k] == 0) paint(k);
    };
    paint(roots[label]);
  }
  return result;
}

void check_same(const cairn::DensityMstClustering& a, const cairn::DensityMstClustering& b) {
  CHECK(a.labels == b.labels);
  CHECK(a.cut_pass == b.cut_pass);
  CHECK(a.roots == b.roots);
  CHECK(a.cluster_count == b.cluster_count);
  REQUIRE(a.clusters.size() == b.clusters.size());
  for (std::size_t k = 0; k < a.clusters.size(); ++k) {
    CHECK(a.clusters[k].size == b.clusters[k].size);
    CHECK(a.clusters[k].centroid == b.clusters[k].centroid);
    CHECK(a.clusters[k].size_threshold == b.clusters[k].size_threshold);
  }
}

Eigen::MatrixXd blobs(std::uint64_t seed, std::size_t n, Eigen::Index d, int objects) {
  cairn::Rng rng(seed);
  Eigen::MatrixXd centres(objects, d);
  for (Eigen::Index o = 0; o < objects; ++o)
    for (Eigen::Index k = 0; k < d; ++k) centres(o, k) = 10.0 * cairn::uniform01(rng);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(n), d);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const auto o = static_cast<Eigen::Index>(cairn::uniform_index(rng, static_cast<std::uint64_t>(objects)));
    for (Eigen::Index k = 0; k < d; ++k) x(i, k) = centres(o, k) + 0.5 * cairn::standard_normal(rng);
  }
  return x;
}

}  // namespace

TEST_CASE("prune equals the brute-force oracle on random trees", "[density_mst][prune][oracle]") {
  const std::uint64_t seed = 20240611;
  cairn::Rng rng(seed);
  std::size_t with_cuts = 0, with_second_pass_cuts = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + cairn::uniform_index(rng, trial < 50 ? 8 : 200);
    const auto tree = random_tree(rng, n);
    const auto p = random_parameters(rng);
    INFO("seed " << seed << " trial " << trial << " n " << n << " passes " << p.passes);
    const auto fast = cairn::prune(tree, p);
    const auto slow = oracle_prune(tree, p);
    REQUIRE(fast.labels == slow.labels);
    REQUIRE(fast.cut_pass == slow.cut_pass);
    // Structural properties: labels 0..k−1, roots densest first, root of each cluster is its densest member.
    std::vector<std::size_t> sizes(fast.cluster_count, 0);
    for (std::size_t i = 0; i < n; ++i) {
      REQUIRE(fast.labels[i] < fast.cluster_count);
      ++sizes[fast.labels[i]];
      CHECK(tree.rank[fast.roots[fast.labels[i]]] <= tree.rank[i]);
    }
    for (std::size_t k = 0; k < fast.cluster_count; ++k) {
      CHECK(fast.clusters[k].size == sizes[k]);
      CHECK(fast.labels[fast.roots[k]] == k);
      if (k > 0) CHECK(tree.rank[fast.roots[k - 1]] < tree.rank[fast.roots[k]]);
    }
    with_cuts += fast.cluster_count > 1;
    with_second_pass_cuts += std::count(fast.cut_pass.begin(), fast.cut_pass.end(), 2) > 0;
  }
  // The random parameters exercise the rules (otherwise the comparison would be vacuous).
  CHECK(with_cuts > 100);
  CHECK(with_second_pass_cuts > 30);
}

TEST_CASE("re_prune equals a fresh fit and the free prune on random data", "[density_mst][clusterer]") {
  const std::uint64_t seed = 77;
  const Eigen::MatrixXd x = blobs(seed, 240, 3, 4);
  cairn::Rng rng(seed);
  cairn::DensityMstClusterer clusterer;
  clusterer.fit(x);
  for (int trial = 0; trial < 12; ++trial) {
    auto p = random_parameters(rng);
    INFO("seed " << seed << " trial " << trial);
    const auto& again = clusterer.re_prune(p);
    cairn::DensityMstClusterer fresh(p);
    check_same(again, fresh.fit(x));
    auto free = cairn::prune(clusterer.tree(), p);
    cairn::summarize(free, x);
    check_same(again, free);
    CHECK(clusterer.parameters().C1 == p.C1);
  }
}

TEST_CASE("summarize computes each cluster's centroid", "[density_mst][summary]") {
  const Eigen::MatrixXd x = blobs(5, 90, 2, 3);
  cairn::DensityMstClusterer clusterer(
      {.C1 = 1.0, .K1 = 0.0, .C2 = 1.5, .K2 = 0.0, .min_members = 5, .selection = cairn::DensityMstSelection::rules});
  const auto& c = clusterer.fit(x);
  REQUIRE(c.cluster_count >= 2);
  for (std::size_t k = 0; k < c.cluster_count; ++k) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    std::size_t count = 0;
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      if (c.labels[static_cast<std::size_t>(i)] == k) {
        sum += x.row(i).transpose();
        ++count;
      }
    }
    CHECK(count == c.clusters[k].size);
    CHECK(c.clusters[k].centroid[0] == Approx(sum[0] / static_cast<double>(count)));
    CHECK(c.clusters[k].centroid[1] == Approx(sum[1] / static_cast<double>(count)));
    CHECK(c.clusters[k].root == c.roots[k]);
  }
  auto plain = cairn::prune(clusterer.tree(), clusterer.parameters());
  CHECK(plain.clusters[0].centroid.empty());
  CHECK_THROWS_WITH(cairn::summarize(plain, blobs(5, 10, 2, 3)),
                    Catch::Contains("cairn::summarize") && Catch::Contains("points.size() = 10"));
}

TEST_CASE("make_density_tree dispatches the density policy", "[density_mst][tree]") {
  const Eigen::MatrixXd x = blobs(9, 40, 2, 2);
  const auto a = cairn::make_density_tree(x, cairn::DensityKind::inverse_sum);
  const auto b = cairn::make_density_tree(x, cairn::DensityKind::sum_inverse);
  const cairn::DensityTree ra(x, cairn::Euclidean{}, cairn::InverseSum{});
  const cairn::DensityTree rb(x, cairn::Euclidean{}, cairn::SumInverse{});
  CHECK(a.parent == ra.parent);
  CHECK(a.density == ra.density);
  CHECK(b.parent == rb.parent);
  CHECK(b.density == rb.density);
  CHECK(cairn::parse_density_kind("sum_inverse") == cairn::DensityKind::sum_inverse);
  CHECK(std::string(cairn::to_string(cairn::DensityKind::inverse_sum)) == "inverse_sum");
  CHECK_THROWS_WITH(cairn::parse_density_kind("gauss"),
                    Catch::Contains("density = gauss") && Catch::Contains("inverse_sum or sum_inverse"));
}

TEST_CASE("visit_density hands f the policy a DensityKind names", "[density_mst][tree]") {
  const auto name = [](auto density) { return std::string(decltype(density)::name); };
  CHECK(cairn::visit_density(cairn::DensityKind::inverse_sum, name) == "inverse_sum");
  CHECK(cairn::visit_density(cairn::DensityKind::sum_inverse, name) == "sum_inverse");
  CHECK_THROWS_WITH(cairn::visit_density(static_cast<cairn::DensityKind>(5), name),
                    Catch::Contains("cairn::visit_density: kind = 5: is not a DensityKind"));
  CHECK_THROWS_WITH(cairn::make_density_tree(blobs(9, 10, 2, 2), static_cast<cairn::DensityKind>(5)),
                    Catch::Contains("cairn::make_density_tree: kind = 5: is not a DensityKind"));
}

TEST_CASE("invalid parameters are rejected with the parameter and its value", "[density_mst][errors]") {
  cairn::Rng rng(1);
  const auto tree = random_tree(rng, 10);
  const auto rejects = [&](cairn::DensityMstParameters p, const std::string& what) {
    CHECK_THROWS_AS(cairn::prune(tree, p), cairn::invalid_input);
    CHECK_THROWS_WITH(cairn::prune(tree, p), Catch::Contains("cairn::prune") && Catch::Contains(what));
    CHECK_THROWS_WITH(cairn::DensityMstClusterer(p),
                      Catch::Contains("cairn::DensityMstClusterer") && Catch::Contains(what));
    // The public check, with its default name and with a caller's name (a tool validating a parameters file).
    CHECK_THROWS_WITH(cairn::validate(p), Catch::StartsWith("cairn::validate: ") && Catch::Contains(what));
    CHECK_THROWS_WITH(cairn::validate(p, "mytool"), Catch::StartsWith("mytool: " + what));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  rejects({.C1 = nan}, "parameters.C1 = nan: must be finite");
  rejects({.K1 = inf}, "parameters.K1 = inf: must be finite");
  rejects({.C2 = -inf}, "parameters.C2 = -inf");
  rejects({.K2 = nan}, "parameters.K2 = nan");
  rejects({.L1 = nan}, "parameters.L1 = nan: must be >= 0");
  rejects({.L2 = -1.0}, "parameters.L2 = -1: must be >= 0 (+inf disables the hard cut)");
  rejects({.min_members = -0.5}, "parameters.min_members = -0.5: must be finite and >= 0");
  rejects({.min_members = inf}, "parameters.min_members = inf");
  rejects({.passes = 0}, "parameters.passes = 0: must be >= 1");
  rejects({.density = static_cast<cairn::DensityKind>(7)}, "parameters.density = 7");
  CHECK_NOTHROW(cairn::validate(cairn::DensityMstParameters{}));
  // Allowed: negative C and K (the rules stay well defined), L = 0 and L = +inf, min_members = 0.
  CHECK_NOTHROW(cairn::prune(tree, {.C1 = -1,
                                    .K1 = -2,
                                    .L1 = 0,
                                    .C2 = -1,
                                    .K2 = -2,
                                    .L2 = inf,
                                    .min_members = 0,
                                    .selection = cairn::DensityMstSelection::rules}));
}

TEST_CASE("inconsistent trees are rejected", "[density_mst][errors]") {
  cairn::Rng rng(3);
  const auto good = random_tree(rng, 6);
  const auto rejects = [](const cairn::DensityTree& t, const std::string& what) {
    CHECK_THROWS_WITH(cairn::prune(t, {}), Catch::Contains("cairn::prune") && Catch::Contains(what));
  };
  rejects(cairn::DensityTree{}, "tree: is empty");
  auto t = good;
  t.edge_length.pop_back();
  rejects(t, "tree.edge_length.size() = 5: must equal tree.parent.size() = 6");
  t = good;
  t.order[1] = t.order[2];
  rejects(t, "appears twice in tree.order");
  t = good;
  t.order[0] = 6;
  rejects(t, "tree.order[0] = 6: is not a node index");
  t = good;
  t.parent[t.order[0]] = t.order[1];
  rejects(t, "must have no parent");
  t = good;
  t.parent[t.order[1]] = t.order[3];
  rejects(t, "must come before the node in tree.order");
  t = good;
  t.parent[t.order[2]] = none;
  rejects(t, "only tree.order[0] may be a root");
  t = good;
  t.edge_length[t.order[4]] = std::numeric_limits<double>::quiet_NaN();
  rejects(t, "= nan: must be finite and >= 0");
  t = good;
  t.edge_length[t.order[4]] = -1;
  rejects(t, "= -1: must be finite and >= 0");
}

TEST_CASE("re_prune is rejected before fit and for another density", "[density_mst][errors]") {
  cairn::DensityMstClusterer clusterer;
  CHECK_THROWS_WITH(clusterer.re_prune({}),
                    Catch::Contains("re_prune") && Catch::Contains("fit() has not been called"));
  CHECK_THROWS_WITH(clusterer.predict(std::array<double, 2>{0, 0}), Catch::Contains("fit() has not been called"));
  clusterer.fit(blobs(1, 20, 2, 2));
  // The density is the clusterer's policy (InverseSum, the default, here): parameters naming another one are
  // rejected.
  CHECK_THROWS_WITH(clusterer.re_prune(cairn::DensityMstParameters::stability_selection()),
                    Catch::Contains("parameters.density = sum_inverse") &&
                        Catch::Contains("differs from the clusterer's density policy inverse_sum"));
  CHECK_THROWS_WITH(clusterer.re_prune({.passes = -1}), Catch::Contains("parameters.passes = -1"));
  CHECK_THROWS_WITH(clusterer.fit(Eigen::MatrixXd(0, 2)), Catch::Contains("points.size() = 0"));
  Eigen::MatrixXd bad = blobs(1, 5, 2, 1);
  bad(3, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(clusterer.fit(bad), Catch::Contains("points[3][1] = nan"));
}

namespace {

/// The stability selection by explicit recursion over node sets (Campello, Moulavi & Sander 2013, §3.2–3.3): a
/// group's longest edge (ties: the later node in the density order) splits it; sides of at least `min_size` nodes
/// are clusters, smaller ones fall out; stability Σ (λ_leave − λ_birth) with λ = −log max(l, smallest/2); excess
/// of mass from the leaves up, the whole tree included. Returns the cut flag of every node's edge. O(n²).
std::vector<int> oracle_stability_cuts(const cairn::DensityTree& tree, double min_size) {
  const std::size_t n = tree.size();
  std::vector<int> cut(n, 0);
  double smallest = inf;
  for (std::size_t i = 0; i < n; ++i) {
    if (tree.parent[i] != none && tree.edge_length[i] > 0) smallest = std::min(smallest, tree.edge_length[i]);
  }
  if (smallest == inf) return cut;
  const auto level = [&](double l) { return -std::log(std::max(l, 0.5 * smallest)); };
  struct Cluster {
    double stability = 0;
    std::vector<std::size_t> children;
    std::size_t split = 0;
    bool selected = false;
  };
  std::vector<Cluster> clusters(1);
  // The longest edge inside a group: a member whose parent is also a member.
  const auto longest = [&](const std::vector<std::size_t>& group, const std::vector<char>& in) {
    std::size_t best = none;
    for (const std::size_t i : group) {
      if (tree.parent[i] == none || !in[tree.parent[i]]) continue;
      if (best == none || tree.edge_length[i] > tree.edge_length[best] ||
          (tree.edge_length[i] == tree.edge_length[best] && tree.rank[i] > tree.rank[best])) {
        best = i;
      }
    }
    return best;
  };
  std::function<void(std::vector<std::size_t>, std::size_t, double)> condense = [&](std::vector<std::size_t> group,
                                                                                    std::size_t c, double birth) {
    while (true) {
      std::vector<char> in(n, 0);
      for (const std::size_t i : group) in[i] = 1;
      const std::size_t e = longest(group, in);
      if (e == none) {  // a single node kept as a cluster-sized side
        clusters[c].stability += level(0.0) - birth;
        return;
      }
      // The side of e: members whose path of members up the tree reaches e.
      std::vector<std::size_t> below, above;
      for (const std::size_t i : group) {
        std::size_t v = i;
        while (v != e && tree.parent[v] != none && in[tree.parent[v]]) v = tree.parent[v];
        (v == e ? below : above).push_back(i);
      }
      const double lambda = level(tree.edge_length[e]);
      const bool big_below = static_cast<double>(below.size()) >= min_size;
      const bool big_above = static_cast<double>(above.size()) >= min_size;
      if (big_below && big_above) {
        clusters[c].stability += (lambda - birth) * static_cast<double>(group.size());
        for (auto* side : {&below, &above}) {
          clusters.push_back({});
          const std::size_t k = clusters.size() - 1;
          clusters[k].split = e;
          clusters[c].children.push_back(k);
          condense(*side, k, lambda);
        }
        return;
      }
      if (!big_below) clusters[c].stability += (lambda - birth) * static_cast<double>(below.size());
      if (!big_above) clusters[c].stability += (lambda - birth) * static_cast<double>(above.size());
      if (big_below) {
        group = below;
      } else if (big_above) {
        group = above;
      } else {
        return;
      }
    }
  };
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  std::size_t top = none;
  {
    std::vector<char> in(n, 1);
    top = longest(all, in);
  }
  condense(all, 0, level(tree.edge_length[top]));
  std::function<double(std::size_t)> excess = [&](std::size_t c) {
    if (clusters[c].children.empty()) {
      clusters[c].selected = true;
      return clusters[c].stability;
    }
    double below = 0;
    for (const std::size_t k : clusters[c].children) below += excess(k);
    clusters[c].selected = clusters[c].stability >= below;
    return clusters[c].selected ? clusters[c].stability : below;
  };
  excess(0);
  std::function<void(std::size_t)> mark = [&](std::size_t c) {
    if (clusters[c].selected) return;
    for (const std::size_t k : clusters[c].children) {
      cut[clusters[k].split] = 1;
      mark(k);
    }
  };
  mark(0);
  return cut;
}

}  // namespace

TEST_CASE("prune, stability selection, equals the recursive oracle on random trees",
          "[density_mst][prune][stability][oracle]") {
  const std::uint64_t seed = 20261218;
  cairn::Rng rng(seed);
  std::size_t with_cuts = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + cairn::uniform_index(rng, trial < 40 ? 10 : 120);
    const auto tree = random_tree(rng, n);
    cairn::DensityMstParameters p;
    p.selection = cairn::DensityMstSelection::stability;
    p.min_members = cairn::uniform_real(rng, 0.0, 12.0);
    INFO("seed " << seed << " trial " << trial << " n " << n << " min_members " << p.min_members);
    const auto fast = cairn::prune(tree, p);
    const auto cuts = oracle_stability_cuts(tree, p.min_members);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(fast.cut_pass[i] == cuts[i]);
    // Labels: components of the cut tree, numbered in the density order of their roots.
    std::vector<std::size_t> labels(n);
    std::size_t k = 0;
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t i = tree.order[r];
      labels[i] = (r == 0 || cuts[i] != 0) ? k++ : labels[tree.parent[i]];
    }
    REQUIRE(fast.labels == labels);
    CHECK(fast.cluster_count == k);
    with_cuts += k > 1;
  }
  CHECK(with_cuts > 50);  // the comparison is not vacuous
}

// Three clean Gaussian blobs from scikit-learn (tests/fixtures/density_mst/blobs3.csv,
// scripts/fixtures/blobs_sklearn.py: make_blobs(n_samples=300, centers=3, n_features=3, cluster_std=1.0,
// random_state=s), s = 0..19).
TEST_CASE("the stability preset finds the three blobs of make_blobs; the paper preset splits some",
          "[density_mst][defaults]") {
  std::ifstream in(std::string(CAIRN_SOURCE_DIR) + "/tests/fixtures/density_mst/blobs3.csv");
  REQUIRE(in);
  std::vector<std::vector<double>> rows(20);
  std::vector<std::vector<std::size_t>> truth(20);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 's') continue;  // the version line and the header
    std::stringstream fields(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(fields, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 5);
    const auto s = static_cast<std::size_t>(v[0]);
    truth[s].push_back(static_cast<std::size_t>(v[1]));
    rows[s].insert(rows[s].end(), v.begin() + 2, v.end());
  }
  const auto found = [&](const cairn::DensityMstParameters& p) {
    std::size_t good = 0;
    for (std::size_t s = 0; s < 20; ++s) {
      REQUIRE(truth[s].size() == 300);
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> x(rows[s].data(), 300, 3);
      const auto c = cairn::prune(cairn::make_density_tree(x, p.density), p);
      good += c.cluster_count == 3 && cairn::adjusted_rand_index(truth[s], c.labels) >= 0.95;
    }
    return good;
  };
  constexpr auto stability = cairn::DensityMstParameters::stability_selection();
  CHECK(found(stability) == 20);
  // The sum-inverse clusterer with the stability preset is the same as prune on the sum-inverse tree.
  cairn::DensityMstClusterer<cairn::Euclidean, cairn::SumInverse> clusterer(stability);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> x0(rows[0].data(), 300, 3);
  CHECK(clusterer.fit(x0).labels ==
        cairn::prune(cairn::DensityTree(x0, cairn::Euclidean{}, cairn::SumInverse{}), stability).labels);
  // The rules with the values this library shipped before (measured: 13 of these 20 seeds).
  CHECK(found(cairn::DensityMstParameters::paper()) == 13);
}
