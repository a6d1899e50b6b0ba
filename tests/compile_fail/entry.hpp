// A stand-in for a cairn algorithm's entry point, written the way docs/concepts.md asks entry points to check their
// arguments: everything after detail::check_point_set is instantiated only when the check passes, so a bad
// argument gives one error, the check's own message.
#pragma once

#include <cairn/core/metric.hpp>
#include <cairn/core/point_set.hpp>

#include <cstddef>

template <class S, class Metric = cairn::Euclidean>
double sum_of_distances_to_first(const S& points, Metric metric = {}) {
  if constexpr (cairn::detail::check_point_set<S, Metric>()) {
    const auto& view = cairn::points(points);
    double sum = 0.0;
    for (std::size_t i = 1; i < view.size(); ++i) sum += metric(view.point(0), view.point(i));
    return sum;
  } else {
    return 0.0;
  }
}
