// The labelling convention shared by the clusterers: labels 0 … k − 1, and noise_label for outliers.
#include <cairn/core/labels.hpp>

#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "support/catch.hpp"

static_assert(std::is_same_v<cairn::cluster_label, std::size_t>, "labels index per-cluster vectors directly");
static_assert(cairn::noise_label == std::numeric_limits<std::size_t>::max());
static_assert(cairn::is_noise(cairn::noise_label) && !cairn::is_noise(0) && !cairn::is_noise(cairn::noise_label - 1));

TEST_CASE("noise_label is distinct from every label a clustering can hold", "[core][labels]") {
  // k clusters of n points have labels 0 … k − 1 with k ≤ n ≤ max_size() of the label vector itself; the largest
  // real label is therefore at most max_size() − 1, below noise_label, and `label < k` is false for noise.
  const std::size_t most_points = std::vector<cairn::cluster_label>().max_size();
  CHECK(most_points - 1 < cairn::noise_label);
  CHECK_FALSE(cairn::noise_label < most_points);
  // A labelling with noise: counting members of the real clusters skips the noise points by `label < k`.
  const std::vector<cairn::cluster_label> labels{0, 1, cairn::noise_label, 1, cairn::noise_label, 2};
  std::vector<std::size_t> sizes(3, 0);
  std::size_t noise = 0;
  for (const cairn::cluster_label label : labels) {
    if (label < sizes.size()) {
      ++sizes[label];
    } else {
      CHECK(cairn::is_noise(label));
      ++noise;
    }
  }
  CHECK(sizes == std::vector<std::size_t>{1, 2, 1});
  CHECK(noise == 2);
}
