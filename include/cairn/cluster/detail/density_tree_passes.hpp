// The fast path of the density tree (Mundhenk et al. 2004, §2.2): coordinates packed once in panels of 16
// (original order for the densities, then density order for the parents, in the same buffer), the density pass,
// then the parent pass, all in one copy of the kernels, the one kernel_isa.hpp selects for this CPU. With
// CAIRN_KERNEL_NS defined this file is the body of one copy (see foreach_kernel_isa.hpp).
#if !defined(CAIRN_KERNEL_NS)
#if !defined(CAIRN_CLUSTER_DETAIL_DENSITY_TREE_PASSES_HPP)
#define CAIRN_CLUSTER_DETAIL_DENSITY_TREE_PASSES_HPP

#include <cstddef>
#include <vector>

#include "cairn/cluster/detail/density_pass.hpp"
#include "cairn/cluster/detail/parent_pass.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/packed_euclidean.hpp"

#define CAIRN_KERNEL_BODY "cairn/cluster/detail/density_tree_passes.hpp"
#include "cairn/core/detail/foreach_kernel_isa.hpp"

namespace cairn::detail {

/// fast_density_tree_passes in the copy `isa` names.
template <class T, bool Squared, class View, class Density, class SetDensities>
void run_fast_density_tree_passes(kernel_isa isa, const View& view, const Density& policy, int threads,
                                  const SetDensities& set_densities, std::vector<std::size_t>& parent,
                                  std::vector<double>& edge) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa,
                               fast_density_tree_passes<T, Squared>(view, policy, threads, set_densities, parent, edge))
}

/// packed_nearest_denser in the copy `isa` names.
template <class T, bool Squared, class View>
void run_packed_nearest_denser(kernel_isa isa, const View& view, const std::size_t* order, int threads,
                               std::vector<std::size_t>& parent, std::vector<double>& edge) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, packed_nearest_denser<T, Squared>(view, order, threads, parent, edge))
}

}  // namespace cairn::detail

#endif
#else

namespace cairn::detail::CAIRN_KERNEL_NS {

/// Both passes of the fast path over view's points (T coordinates, Euclidean, or squared when Squared):
/// order = set_densities(sums) takes the canonical density sums and returns the points in density order (valid
/// until this returns); then parent[i] and edge[i] for every point by the nearest-denser rule.
template <class T, bool Squared, class View, class Density, class SetDensities>
void fast_density_tree_passes(const View& view, const Density& policy, int threads, const SetDensities& set_densities,
                              std::vector<std::size_t>& parent, std::vector<double>& edge) {
  const std::size_t n = view.size();
  PackedEuclidean<T, Squared> packed(n, view.dimension());
  packed.pack(view, nullptr);
  const std::size_t* order = set_densities(canonical_density_sums(packed, n, policy, threads));
  packed.pack(view, order);
  nearest_denser(packed, n, order, threads, parent, edge);
}

/// The parent pass alone over view's points taken in `order` (slot q's candidates: slots 0 … q−1): parent and
/// edge by original index (both of size n, filled by the caller). For tests of the kernels.
template <class T, bool Squared, class View>
void packed_nearest_denser(const View& view, const std::size_t* order, int threads, std::vector<std::size_t>& parent,
                           std::vector<double>& edge) {
  const std::size_t n = view.size();
  PackedEuclidean<T, Squared> packed(n, view.dimension());
  packed.pack(view, order);
  nearest_denser(packed, n, order, threads, parent, edge);
}

}  // namespace cairn::detail::CAIRN_KERNEL_NS

#endif
