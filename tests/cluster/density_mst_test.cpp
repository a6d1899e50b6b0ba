// Density-MST pruning (Mundhenk et al. 2004, §2.2, eq. 1.3 and the size rules): one hand-computed fixture per rule
// (soft length, soft size, hard length, minimum members, second pass), label order, and the 1-D tree end to end.
#include <cairn/cluster.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/catch.hpp"

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// A tree built by hand: node order[0] is the densest, then order[1], …; parent[] and edge_length[] as given.
cairn::DensityTree hand_tree(std::vector<std::size_t> parent, std::vector<double> length,
                             std::vector<std::size_t> order) {
  cairn::DensityTree tree;
  const std::size_t n = parent.size();
  tree.parent = std::move(parent);
  tree.edge_length = std::move(length);
  tree.order = std::move(order);
  tree.rank.resize(n);
  tree.density.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    tree.rank[tree.order[r]] = r;
    tree.density[tree.order[r]] = static_cast<double>(n - r);
  }
  tree.subtree_size.assign(n, 1);
  for (std::size_t r = n; r-- > 1;) tree.subtree_size[tree.parent[tree.order[r]]] += tree.subtree_size[tree.order[r]];
  return tree;
}

std::vector<std::size_t> identity_order(std::size_t n) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  return order;
}

constexpr std::size_t none = cairn::DensityTree::no_parent;

// Tree A (7 nodes, node index = density rank):
//        0
//   10 /   \ 1
//     1     4
//  1 / \ 1   \ 1
//   2   3     5
//              \ 10
//               6
// Edge lengths (non-root): 10,1,1,1,1,10: μ_l = 4, σ_l = √18 = 4.243. Long edges: l − μ_l = 6.
// Subtree sizes D: 7,3,1,1,3,2,1: μ_D = 18/7 = 2.571, σ_D = √(194/49) = 1.990.
// Children first: node 6 has s = 1; node 1 has s = 3.
cairn::DensityTree tree_a() { return hand_tree({none, 0, 1, 1, 0, 4, 5}, {0, 10, 1, 1, 1, 1, 10}, identity_order(7)); }

cairn::DensityMstParameters one_pass(double C, double K, double L, double min_members) {
  return {.C1 = C,
          .K1 = K,
          .L1 = L,
          .C2 = 0,
          .K2 = 0,
          .L2 = inf,
          .min_members = min_members,
          .passes = 1,
          .selection = cairn::DensityMstSelection::rules};
}

}  // namespace

TEST_CASE("prune: soft length rule cuts l - mu > C sigma, strictly", "[density_mst][prune]") {
  // A 6-node tree: 0 ← 1 ← 2, 0 ← 3 ← 4 ← 5; lengths 1,1,1,1,6: μ_l = 2, σ_l = 2; edge 5: l − μ_l = 4 = 2σ_l.
  const auto tree = hand_tree({none, 0, 1, 0, 3, 4}, {0, 1, 1, 1, 1, 6}, identity_order(6));
  // Size rule out of the way: K = −100 makes μ_D + Kσ_D negative, min_members = 0.
  auto cut = cairn::prune(tree, one_pass(1.5, -100, inf, 0));  // 4 > 3: cut
  CHECK(cut.cluster_count == 2);
  CHECK(cut.labels == std::vector<std::size_t>{0, 0, 0, 0, 0, 1});
  CHECK(cut.cut_pass == std::vector<int>{0, 0, 0, 0, 0, 1});
  CHECK(cut.roots == std::vector<std::size_t>{0, 5});
  auto boundary = cairn::prune(tree, one_pass(2.0, -100, inf, 0));  // 4 > 4 is false
  CHECK(boundary.cluster_count == 1);
  CHECK(boundary.cut_pass == std::vector<int>(6, 0));
  // The statistics the cluster remembers are those of its pass-1 component (the whole tree).
  CHECK(cut.clusters[0].length_mean == 2.0);
  CHECK(cut.clusters[0].length_sd == 2.0);
  CHECK(cut.clusters[0].last_pass == 1);
  CHECK(cut.clusters[1].size == 1);
  CHECK(cut.clusters[0].size == 5);
}

TEST_CASE("prune: soft size rule with running sizes, children first", "[density_mst][prune]") {
  const auto tree = tree_a();
  SECTION("K = 0: threshold μ_D = 2.571; node 6 (s = 1) stays, node 1 (s = 3) is cut") {
    const auto c = cairn::prune(tree, one_pass(1.0, 0.0, inf, 0));
    CHECK(c.labels == std::vector<std::size_t>{0, 1, 1, 1, 0, 0, 0});
    CHECK(c.clusters[0].size == 4);
    CHECK(c.clusters[1].size == 3);
    CHECK(c.clusters[0].size_threshold == Approx(18.0 / 7.0));
  }
  SECTION("K = 0.2: threshold 2.571 + 0.398 = 2.969 < 3: node 1 cut") {
    const auto c = cairn::prune(tree, one_pass(1.0, 0.2, inf, 0));
    CHECK(c.cluster_count == 2);
    CHECK(c.cut_pass[1] == 1);
  }
  SECTION("K = 0.3: threshold 2.571 + 0.597 = 3.168 > 3: nothing cut") {
    const auto c = cairn::prune(tree, one_pass(1.0, 0.3, inf, 0));
    CHECK(c.cluster_count == 1);
  }
  SECTION("K = -10: threshold max(0, negative) = 0: both long edges cut") {
    const auto c = cairn::prune(tree, one_pass(1.0, -10.0, inf, 0));
    CHECK(c.labels == std::vector<std::size_t>{0, 1, 1, 1, 0, 0, 2});
    CHECK(c.roots == std::vector<std::size_t>{0, 1, 6});
  }
  SECTION("C = 1.5: 6 > 1.5·4.243 = 6.36 is false: the length rule blocks the cut") {
    const auto c = cairn::prune(tree, one_pass(1.5, -10.0, inf, 0));
    CHECK(c.cluster_count == 1);
  }
}

TEST_CASE("prune: running size counts only children that were not cut", "[density_mst][prune]") {
  // 0 ← 1 (l 10) ← 2 (l 10) ← 3 (l 1): lengths 10,10,1 → μ_l = 7, σ_l = √18 = 4.243; C = 0.5 → 3 > 2.12 fires on
  // both long edges. min_members = 2 (K = −100). Node 2: s = 2 (2, 3) → cut. Node 1: s = 1 (2 was cut) → stays.
  const auto tree = hand_tree({none, 0, 1, 2}, {0, 10, 10, 1}, identity_order(4));
  const auto c = cairn::prune(tree, one_pass(0.5, -100, inf, 2));
  CHECK(c.cut_pass == std::vector<int>{0, 0, 1, 0});
  CHECK(c.labels == std::vector<std::size_t>{0, 0, 1, 1});
}

TEST_CASE("prune: minimum members, inclusive", "[density_mst][prune]") {
  const auto tree = tree_a();
  CHECK(cairn::prune(tree, one_pass(1.0, -10.0, inf, 3)).labels == std::vector<std::size_t>{0, 1, 1, 1, 0, 0, 0});
  CHECK(cairn::prune(tree, one_pass(1.0, -10.0, inf, 4)).cluster_count == 1);
  CHECK(cairn::prune(tree, one_pass(1.0, -10.0, inf, 2.5)).cluster_count == 2);  // continuous: 3 ≥ 2.5, 1 < 2.5
  CHECK(cairn::prune(tree, one_pass(1.0, -10.0, inf, 1.0)).cluster_count == 3);  // 1 ≥ 1
}

TEST_CASE("prune: hard length rule always cuts, strictly", "[density_mst][prune]") {
  const auto tree = tree_a();
  // C = 100 disables the soft rule; min_members = 100 would block any soft cut; L = 5 cuts both long edges anyway.
  const auto c = cairn::prune(tree, one_pass(100, 0, 5, 100));
  CHECK(c.labels == std::vector<std::size_t>{0, 1, 1, 1, 0, 0, 2});
  CHECK(c.clusters[2].size == 1);
  CHECK(c.clusters[2].hard_length == 5);
  CHECK(cairn::prune(tree, one_pass(100, 0, 10, 100)).cluster_count == 1);   // 10 > 10 is false
  CHECK(cairn::prune(tree, one_pass(100, 0, 0.5, 100)).cluster_count == 7);  // every edge
  CHECK(cairn::prune(tree, one_pass(100, 0, 0, 0)).cluster_count == 7);      // L = 0 cuts every positive edge
}

namespace {
// Tree B (10 nodes, node index = density rank): a coarse part A = {0,1,2,3} (lengths 10) and, 100 away, a
// fine part B rooted at 4 (lengths 1, one of 4):
//   1→0 10, 2→0 10, 3→1 10, 4→0 100, 5→4 1, 6→4 1, 7→5 1, 8→6 4, 9→8 1.
// Pass 1 (whole tree): lengths 10,10,10,100,1,1,1,4,1: μ_l = 15.33, σ_l = 30.19; C1 = 2: only 84.67 > 60.4 (edge 4).
//   D: 10,2,1,1,6,2,3,1,2,1 → μ_D = 2.9; s(4) = 6 ≥ 2.9 with K1 = 0. Edge 8: 4 − 15.33 < 0: kept.
// Pass 2, component {4..9}: lengths 1,1,1,4,1: μ_l = 1.6, σ_l = 1.2; C2 = 1.5: edge 8: 2.4 > 1.8 fires.
//   D inside: 6,2,3,1,2,1 → μ_D = 2.5, σ_D = 1.708; K2 = −0.5 → threshold 1.646; s(8) = 2 → cut.
//   Component {0..3}: lengths 10,10,10: σ_l = 0, nothing fires.
cairn::DensityTree tree_b() {
  return hand_tree({none, 0, 0, 1, 0, 4, 4, 5, 6, 8}, {0, 10, 10, 10, 100, 1, 1, 1, 4, 1}, identity_order(10));
}
}  // namespace

TEST_CASE("prune: the second pass uses each pass-1 component's own statistics", "[density_mst][prune]") {
  const auto tree = tree_b();
  cairn::DensityMstParameters p{.C1 = 2,
                                .K1 = 0,
                                .L1 = inf,
                                .C2 = 1.5,
                                .K2 = -0.5,
                                .L2 = inf,
                                .min_members = 0,
                                .passes = 1,
                                .selection = cairn::DensityMstSelection::rules};
  const auto first = cairn::prune(tree, p);
  CHECK(first.labels == std::vector<std::size_t>{0, 0, 0, 0, 1, 1, 1, 1, 1, 1});
  CHECK(first.passes_run == 1);
  p.passes = 2;
  const auto second = cairn::prune(tree, p);
  CHECK(second.labels == std::vector<std::size_t>{0, 0, 0, 0, 1, 1, 1, 1, 2, 2});
  CHECK(second.cut_pass == std::vector<int>{0, 0, 0, 0, 1, 0, 0, 0, 2, 0});
  CHECK(second.roots == std::vector<std::size_t>{0, 4, 8});
  // Cluster 1 and 2 remember pass 2's statistics of component {4..9}; cluster 0 those of {0..3}.
  CHECK(second.clusters[1].length_mean == Approx(1.6));
  CHECK(second.clusters[2].length_sd == Approx(1.2));
  CHECK(second.clusters[2].size_threshold == Approx(2.5 - 0.5 * std::sqrt(17.5 / 6.0)));
  CHECK(second.clusters[0].length_sd == 0.0);
  CHECK(second.clusters[0].last_pass == 2);
  // Pass 1's parameters on pass 2's component would not cut: the cut comes from the local statistics.
  p.C2 = 2.0;  // 2.4 > 2.4 is false
  CHECK(cairn::prune(tree, p).cluster_count == 2);
  // A third pass reuses (C2, K2, L2): components {4,5,6,7} and {8,9} have σ_l = 0, nothing more to cut.
  p.C2 = 1.5;
  p.passes = 3;
  const auto third = cairn::prune(tree, p);
  CHECK(third.labels == second.labels);
  CHECK(third.passes_run == 3);
  p.passes = 50;  // a pass that cuts nothing ends the loop: the rest would repeat it
  CHECK(cairn::prune(tree, p).passes_run == 3);
}

TEST_CASE("prune: the second pass hard length L2", "[density_mst][prune]") {
  const auto tree = tree_b();
  // min_members = 50 blocks every soft cut, so pass 1 leaves the whole tree; pass 2's L2 = 3.5 then cuts every
  // edge longer than 3.5 (nodes 1, 2, 3: 10; node 4: 100; node 8: 4) whatever the sizes.
  cairn::DensityMstParameters p{.C1 = 2,
                                .K1 = 0,
                                .L1 = inf,
                                .C2 = 100,
                                .K2 = 100,
                                .L2 = 3.5,
                                .min_members = 50,
                                .passes = 2,
                                .selection = cairn::DensityMstSelection::rules};
  const auto c = cairn::prune(tree, p);
  CHECK(c.cut_pass == std::vector<int>{0, 2, 2, 2, 2, 0, 0, 0, 2, 0});
  CHECK(c.labels == std::vector<std::size_t>{0, 1, 2, 3, 4, 4, 4, 4, 5, 5});
  p.passes = 1;
  CHECK(cairn::prune(tree, p).cluster_count == 1);
  p.L2 = 4;  // 4 > 4 is false: edge 8 stays
  p.passes = 2;
  CHECK(cairn::prune(tree, p).cluster_count == 5);
}

TEST_CASE("prune: labels follow the roots' density order, not their indices", "[density_mst][prune]") {
  // Tree A with nodes renamed by σ = (3 5 0 6 1 2 4): node k of tree A is node σ[k] here; density order σ[0], σ[1], …
  const std::array<std::size_t, 7> sigma{3, 5, 0, 6, 1, 2, 4};
  const auto a = tree_a();
  std::vector<std::size_t> parent(7), order(7);
  std::vector<double> length(7);
  for (std::size_t k = 0; k < 7; ++k) {
    parent[sigma[k]] = a.parent[k] == none ? none : sigma[a.parent[k]];
    length[sigma[k]] = a.edge_length[k];
    order[k] = sigma[k];
  }
  const auto tree = hand_tree(parent, length, order);
  const auto c = cairn::prune(tree, one_pass(1.0, -10.0, inf, 0));
  // Roots: σ[0] = 3 (densest, label 0), σ[1] = 5 (label 1), σ[6] = 4 (label 2).
  CHECK(c.roots == std::vector<std::size_t>{3, 5, 4});
  const auto reference = cairn::prune(a, one_pass(1.0, -10.0, inf, 0));
  for (std::size_t k = 0; k < 7; ++k) CHECK(c.labels[sigma[k]] == reference.labels[k]);
}

TEST_CASE("prune: a single node and a single edge", "[density_mst][prune]") {
  const auto one = hand_tree({none}, {0}, {0});
  const auto c1 = cairn::prune(one, cairn::DensityMstParameters::paper());
  CHECK(c1.cluster_count == 1);
  CHECK(c1.labels == std::vector<std::size_t>{0});
  CHECK(c1.clusters[0].size == 1);
  const auto two = hand_tree({1, none}, {3, 0}, {1, 0});
  CHECK(cairn::prune(two, cairn::DensityMstParameters::paper()).cluster_count == 1);  // σ_l = 0: soft rule never fires
  CHECK(cairn::prune(two, one_pass(0, 0, 2.5, 0)).roots == std::vector<std::size_t>{1, 0});  // hard rule
}

TEST_CASE("DensityMstClusterer on a 1-D set whose tree is computed by hand", "[density_mst][clusterer]") {
  // x = 0, 1, 2, 10, 11, 12. Σ_j |x_i − x_j| = 36, 32, 30, 30, 32, 36 → ρ = 1/Σ; 2 and 10 tie → index 2 first.
  // Order: 2, 3, 1, 4, 0, 5. Parents: 3→2 (8), 1→2 (1), 4→3 (1), 0→1 (1), 5→4 (1).
  // Pass 1: lengths 8,1,1,1,1: μ_l = 2.4, σ_l = 2.8; C1 = 1: 5.6 > 2.8. D: 6,3,2,2,1,1 → μ_D = 2.5, s(3) = 3 → cut.
  const std::vector<double> x{0, 1, 2, 10, 11, 12};
  cairn::DensityMstClusterer<cairn::Euclidean, cairn::InverseSum> clusterer(
      {.C1 = 1,
       .K1 = 0,
       .L1 = inf,
       .C2 = 1,
       .K2 = 0,
       .L2 = inf,
       .min_members = 0,
       .density = cairn::DensityKind::inverse_sum,
       .selection = cairn::DensityMstSelection::rules});
  const auto& c = clusterer.fit(Eigen::Map<const Eigen::MatrixXd>(x.data(), 6, 1));  // 6 points, d = 1
  const auto& tree = clusterer.tree();
  CHECK(tree.order == std::vector<std::size_t>{2, 3, 1, 4, 0, 5});
  CHECK(tree.parent == std::vector<std::size_t>{1, 2, none, 2, 3, 4});
  CHECK(tree.edge_length == std::vector<double>{1, 1, 0, 8, 1, 1});
  CHECK(tree.density[2] == 1.0 / 30.0);
  CHECK(c.labels == std::vector<std::size_t>{0, 0, 0, 1, 1, 1});
  CHECK(c.roots == std::vector<std::size_t>{2, 3});
  CHECK(c.cut_pass == std::vector<int>{0, 0, 0, 1, 0, 0});
  REQUIRE(c.clusters[1].centroid.size() == 1);
  CHECK(c.clusters[0].centroid[0] == 1.0);
  CHECK(c.clusters[1].centroid[0] == 11.0);
  // Pass 2 on {3,4,5}: lengths 1,1 → σ_l = 0, nothing cut; on {0,1,2}: likewise.
  CHECK(c.passes_run == 2);
  CHECK(c.clusters[1].last_pass == 2);
  CHECK(c.clusters[1].length_mean == 1.0);
}

// The defaults are the paper preset (the rules); the stability preset: the excess-of-mass selection (Campello,
// Moulavi & Sander 2013) on the tree's edge lengths, log scale, clusters of at least 15 points, sum-inverse tree.
TEST_CASE("DensityMstParameters: the defaults, the paper preset and the stability preset", "[density_mst][defaults]") {
  constexpr cairn::DensityMstParameters defaults{};
  CHECK(defaults.selection == cairn::DensityMstSelection::rules);
  CHECK(defaults.min_members == 10.0);
  CHECK(defaults.density == cairn::DensityKind::inverse_sum);
  constexpr auto d = cairn::DensityMstParameters::stability_selection();
  CHECK(d.selection == cairn::DensityMstSelection::stability);
  CHECK(d.min_members == 15.0);
  CHECK(d.density == cairn::DensityKind::sum_inverse);
  constexpr auto p = cairn::DensityMstParameters::paper();
  CHECK(p.selection == cairn::DensityMstSelection::rules);
  CHECK(p.C1 == 1.5);
  CHECK(p.K1 == 1.0);
  CHECK(p.L1 == inf);
  CHECK(p.C2 == 4.0);
  CHECK(p.K2 == 0.5);
  CHECK(p.L2 == inf);
  CHECK(p.min_members == 10.0);
  CHECK(p.passes == 2);
  CHECK(p.density == cairn::DensityKind::inverse_sum);
  CHECK(std::string(cairn::to_string(cairn::DensityMstSelection::stability)) == "stability");
  CHECK(cairn::parse_density_mst_selection("rules") == cairn::DensityMstSelection::rules);
  CHECK(cairn::parse_density_mst_selection("stability") == cairn::DensityMstSelection::stability);
}

// input: `"eom"`
// outcome: `invalid_input`: "cairn::parse_density_mst_selection: selection = eom: must be rules or stability"
TEST_CASE("lib.cluster.parse_density_mst_selection.unknown: an unknown name is rejected with the name",
          "[reliability][density_mst]") {
  CHECK_THROWS_WITH(cairn::parse_density_mst_selection("eom"),
                    "cairn::parse_density_mst_selection: selection = eom: must be rules or stability");
}

// input: `parameters.selection` cast from 7
// entry: `validate` (and `prune`, `DensityMstClusterer`)
// outcome: `invalid_input`: "cairn::validate: parameters.selection = 7: is not a DensityMstSelection"
TEST_CASE("lib.cluster.validate.selection: a selection that is no enumerator is rejected",
          "[reliability][density_mst]") {
  cairn::DensityMstParameters p;
  p.selection = static_cast<cairn::DensityMstSelection>(7);
  CHECK_THROWS_WITH(cairn::validate(p), "cairn::validate: parameters.selection = 7: is not a DensityMstSelection");
}

namespace {

// Tree C (12 nodes, node index = density rank): two stars of five, centres 0 and 5, edges of length 1 (or 2 in the
// second star), joined by the edge 5 → 0 of length 10; node 10 hangs from node 4 at length 3 and node 11 from
// node 10 at length 1.
//   0 ← 1, 2, 3, 4 (length 1);  4 ← 10 (3);  10 ← 11 (1);  0 ← 5 (10);  5 ← 6, 7, 8, 9 (length 2)
cairn::DensityTree tree_c(double scale = 1.0) {
  std::vector<double> l{0, 1, 1, 1, 1, 10, 2, 2, 2, 2, 3, 1};
  for (auto& v : l) v *= scale;
  return hand_tree({none, 0, 0, 0, 0, 0, 5, 5, 5, 5, 4, 10}, l, identity_order(12));
}

}  // namespace

TEST_CASE("prune, stability selection: two groups joined by a long edge", "[density_mst][prune][stability]") {
  // Single linkage on the edges with min_members = 4, λ = −log l. The top edge (10) splits {0..4, 10, 11} (7
  // nodes) from {5..9} (5 nodes): both ≥ 4, two clusters born at λ = −log 10; the whole tree's stability is 0
  // (it is born at its longest edge and splits there). Cluster A = {0..4, 10, 11}: at the edge of length 3 the side
  // {10, 11} (2 < 4) falls out, 2·(−log 3 + log 10); at length 1 everything else leaves: 5·log 10. Cluster B:
  // 5 nodes leave at length 2: 5·(log 10 − log 2). Both have no cluster-sized children, so both are selected
  // (A + B > 0): the edge 5 → 0 is cut, and {10, 11} stay with A, the component they hang from.
  const auto tree = tree_c();
  cairn::DensityMstParameters p;
  p.selection = cairn::DensityMstSelection::stability;
  p.min_members = 4;
  const auto c = cairn::prune(tree, p);
  CHECK(c.cluster_count == 2);
  CHECK(c.labels == std::vector<std::size_t>{0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 0, 0});
  CHECK(c.cut_pass == std::vector<int>{0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0});
  CHECK(c.roots == std::vector<std::size_t>{0, 5});
  CHECK(c.passes_run == 1);
  // Statistics of each cluster's own component; hard length = the edge that separated it (+inf for the root's).
  CHECK(c.clusters[0].size == 7);
  CHECK(c.clusters[1].size == 5);
  CHECK(c.clusters[1].hard_length == 10.0);
  CHECK(c.clusters[0].hard_length == inf);
  CHECK(c.clusters[1].length_mean == 2.0);
  CHECK(c.clusters[0].length_mean == Approx(8.0 / 6.0));
  CHECK(c.clusters[1].size_threshold == 4.0);
  // min_members = 6: B (5) is too small to be a cluster, it falls out at the top edge and the tree is one cluster.
  p.min_members = 6;
  CHECK(cairn::prune(tree, p).cluster_count == 1);
  // min_members = 2: {10, 11} is cluster-sized. Within A the edge of length 3 splits {10, 11} from {0..4}, both
  // born at −log 3: {0..4} leaves at length 1: 5·log 3, {10, 11} at length 1: 2·log 3; A itself:
  // 7·(log 10 − log 3) = 8.43 > 7·log 3 = 7.69, so A is kept whole.
  p.min_members = 2;
  CHECK(cairn::prune(tree, p).labels == c.labels);
}

TEST_CASE("prune, stability selection: scale-free, and one cluster for one group", "[density_mst][prune][stability]") {
  cairn::DensityMstParameters p;
  p.selection = cairn::DensityMstSelection::stability;
  p.min_members = 4;
  const auto reference = cairn::prune(tree_c(), p);
  for (const double scale : {1e-6, 0.37, 1.0, 42.0, 1e9}) {
    INFO("scale " << scale);
    CHECK(cairn::prune(tree_c(scale), p).labels == reference.labels);
  }
  // A star of ten edges of length 1 with one far point (length 10): the far point falls out (1 < 4) at the top,
  // the whole tree is then the only cluster and is selected: nothing is cut, the far point stays in it.
  std::vector<std::size_t> parent(11, 0);
  parent[0] = none;
  std::vector<double> length(11, 1.0);
  length[0] = 0;
  length[10] = 10;
  const auto star = cairn::prune(hand_tree(parent, length, identity_order(11)), p);
  CHECK(star.cluster_count == 1);
  CHECK(star.clusters[0].hard_length == inf);
  // Duplicate points (edges of length 0) count as half the smallest positive length; all zero: one cluster.
  std::fill(length.begin() + 1, length.end(), 0.0);
  CHECK(cairn::prune(hand_tree(parent, length, identity_order(11)), p).cluster_count == 1);
  CHECK(cairn::prune(hand_tree({none}, {0}, {0}), p).cluster_count == 1);
}
