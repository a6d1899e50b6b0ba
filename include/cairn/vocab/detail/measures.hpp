// Internals of cairn/vocab/measures.hpp: label checks and the distinct labels of a labelling.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/labels.hpp"

namespace cairn::detail {

/// Throws unless `values` holds no noise_label (an item every measure needs a label for).
inline void require_no_noise_label(std::string_view function, std::string_view argument,
                                   std::span<const cluster_label> values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (is_noise(values[i])) {
      throw_invalid(function, std::string(argument) + "[" + std::to_string(i) + "]", "noise_label",
                    "every item needs a label here");
    }
  }
}

/// The distinct labels other than noise_label, ascending.
inline std::vector<cluster_label> distinct_labels(std::span<const cluster_label> values) {
  std::vector<cluster_label> out;
  out.reserve(values.size());
  for (const cluster_label v : values) {
    if (!is_noise(v)) out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The index of `label` in the ascending `labels` (which must contain it).
inline std::size_t label_index(const std::vector<cluster_label>& labels, cluster_label label) {
  return static_cast<std::size_t>(std::lower_bound(labels.begin(), labels.end(), label) - labels.begin());
}

/// True when the ascending `labels` contain `label`.
inline bool contains_label(const std::vector<cluster_label>& labels, cluster_label label) {
  return std::binary_search(labels.begin(), labels.end(), label);
}

}  // namespace cairn::detail
