// Features with altitude angles and tracked key-point sets (Rituerto, Andreasson, Murillo, Lilienthal & Guerrero
// 2016, eq. 1): a feature is a descriptor and the altitude angle θ at which it was seen; a tracked set is a run of
// consecutive features in one store, so a set is a view, never a copy.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/point.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

/// The scalar types a feature store holds: float or double (real descriptors such as SURF or SIFT, measured by
/// cairn::Euclidean), or std::uint64_t (binary descriptors such as ORB or BRIEF packed 64 bits a word, measured by
/// cairn::Hamming).
template <class T>
concept DescriptorScalar = std::same_as<T, float> || std::same_as<T, double> || std::same_as<T, std::uint64_t>;

/// The metric a store's descriptors are measured with unless another is given: cairn::Euclidean for float and
/// double, cairn::Hamming for bit-packed std::uint64_t words.
template <DescriptorScalar T>
using default_descriptor_metric = std::conditional_t<std::is_floating_point_v<T>, Euclidean, Hamming>;

/// One tracked key-point set: features first … first + size − 1 of its store, as views into the store (valid while
/// the store is alive and unchanged).
template <DescriptorScalar T>
struct TrackedSet {
  std::size_t first = 0;          ///< index of the set's first feature in the store
  std::size_t size = 0;           ///< number of features (≥ 1)
  StridedPoints<T> descriptors;   ///< size × dimension, one descriptor per row (a cairn point set)
  std::span<const double> theta;  ///< the features' altitude angles, radians
};

/// Features (descriptor of a fixed dimension d + altitude angle θ in radians) grouped into tracked sets. The
/// descriptors are one row-major n × d block; set s is the run of features offsets()[s] … offsets()[s + 1] − 1.
/// Any cairn point type (std::array, Eigen vectors, a registered user struct, …) or point set (Eigen matrix rows,
/// a range of points) can be added: its coordinates are converted to T.
/// Thread safety: const member functions may be called concurrently; adding features is not thread-safe.
template <DescriptorScalar T = float>
class FeatureStore {
 public:
  using scalar = T;

  /// An empty store for descriptors of `dimension` scalars. Throws cairn::invalid_input for dimension 0.
  explicit FeatureStore(std::size_t dimension) : dimension_(dimension) {
    if (dimension == 0) detail::throw_invalid("cairn::FeatureStore", "dimension", dimension, "must be at least 1");
  }

  /// Appends a tracked set: row i of `descriptors` (any cairn point set with coordinates) seen at altitude
  /// theta[i]. Returns the new set's index. O(size · d).
  /// Throws cairn::invalid_input for an empty set, a descriptor dimension other than dimension(), non-finite
  /// coordinates (real descriptors), theta of another size than the descriptors, or a non-finite θ.
  template <class S, class Theta>
  std::size_t add_set(const S& descriptors, const Theta& theta) {
    constexpr std::string_view function = "cairn::FeatureStore::add_set";
    static_assert(CoordinatePointSet<S>,
                  "cairn::FeatureStore::add_set: descriptors must be a cairn point set "
                  "with coordinates (Eigen matrix rows, a range of cairn points, ...)");
    const auto view = cairn::points(descriptors);
    const std::size_t n = view.size();
    if (n == 0) detail::throw_invalid(function, "descriptors", "a tracked set must have at least one feature");
    const std::size_t theta_size = static_cast<std::size_t>(std::ranges::size(theta));
    detail::require_same_size(function, "theta", theta_size, "descriptors", n);
    detail::validate_points(function, "descriptors", view);
    if (view.dimension() != dimension_) {
      detail::throw_invalid(function, "descriptors dimension", view.dimension(),
                            "must equal the store's dimension " + std::to_string(dimension_));
    }
    auto t = std::ranges::begin(theta);
    for (std::size_t i = 0; i < n; ++i, ++t) {
      const double angle = static_cast<double>(*t);
      if (!std::isfinite(angle)) {
        detail::throw_invalid(function, "theta[" + std::to_string(i) + "]", angle, "must be finite");
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < dimension_; ++k) descriptors_.push_back(static_cast<T>(view.coordinate(i, k)));
    }
    t = std::ranges::begin(theta);
    for (std::size_t i = 0; i < n; ++i, ++t) {
      if (!source_.empty()) source_.push_back(theta_.size());
      theta_.push_back(static_cast<double>(*t));
    }
    offsets_.push_back(theta_.size());
    return set_count() - 1;
  }

  /// Appends one feature to a new tracked set (new_set = true) or to the last set (new_set = false; the store must
  /// have a set). Returns the feature's index. O(d). Throws cairn::invalid_input as add_set, and for new_set =
  /// false on an empty store.
  template <Point P>
  std::size_t add_feature(const P& descriptor, double theta, bool new_set) {
    constexpr std::string_view function = "cairn::FeatureStore::add_feature";
    if (!new_set && set_count() == 0) {
      detail::throw_invalid(function, "new_set", false, "the store has no set to append to");
    }
    const std::size_t d = cairn::dimension(descriptor);
    if (d != dimension_) {
      detail::throw_invalid(function, "descriptor dimension", d,
                            "must equal the store's dimension " + std::to_string(dimension_));
    }
    for (std::size_t k = 0; k < d; ++k) {
      const auto v = cairn::coordinate(descriptor, k);
      if constexpr (std::is_floating_point_v<decltype(v)>) {
        if (!std::isfinite(v))
          detail::throw_invalid(function, "descriptor[" + std::to_string(k) + "]", v, "must be finite");
      }
    }
    detail::require_finite(function, "theta", theta);
    for (std::size_t k = 0; k < d; ++k) descriptors_.push_back(static_cast<T>(cairn::coordinate(descriptor, k)));
    if (!source_.empty()) source_.push_back(theta_.size());
    theta_.push_back(theta);
    if (new_set) {
      offsets_.push_back(theta_.size());
    } else {
      offsets_.back() = theta_.size();
    }
    return theta_.size() - 1;
  }

  /// A store from per-feature set labels (the `set,theta,d0,d1,…` layout of a feature table): row i of
  /// `descriptors` with altitude theta[i] belongs to the set labelled set_labels[i]. Sets are numbered in the order
  /// of their labels' first appearance; inside a set the rows keep their order. source_row(f) gives the input row
  /// of stored feature f. O(n · d). Throws cairn::invalid_input as add_set, and for set_labels of another size.
  template <class S, class Theta, class Labels>
  static FeatureStore grouped(const S& descriptors, const Theta& theta, const Labels& set_labels) {
    constexpr std::string_view function = "cairn::FeatureStore::grouped";
    static_assert(CoordinatePointSet<S>, "cairn::FeatureStore::grouped: descriptors must be a cairn point set");
    const auto view = cairn::points(descriptors);
    const std::size_t n = view.size();
    detail::validate_points(function, "descriptors", view);
    detail::require_same_size(function, "theta", static_cast<std::size_t>(std::ranges::size(theta)), "descriptors", n);
    detail::require_same_size(function, "set_labels", static_cast<std::size_t>(std::ranges::size(set_labels)),
                              "descriptors", n);
    std::vector<double> angles;
    angles.reserve(n);
    for (const auto& t : theta) angles.push_back(static_cast<double>(t));
    detail::require_all_finite(function, "theta", angles, n);
    using label_type = std::remove_cvref_t<decltype(*std::ranges::begin(set_labels))>;
    std::unordered_map<label_type, std::size_t> set_of_label;
    std::vector<std::size_t> set_of_row(n);
    std::vector<std::size_t> counts;
    {
      std::size_t i = 0;
      for (const auto& label : set_labels) {
        auto [it, inserted] = set_of_label.try_emplace(label, counts.size());
        if (inserted) counts.push_back(0);
        set_of_row[i++] = it->second;
        ++counts[it->second];
      }
    }
    FeatureStore store(view.dimension());
    store.offsets_.assign(counts.size() + 1, 0);
    for (std::size_t s = 0; s < counts.size(); ++s) store.offsets_[s + 1] = store.offsets_[s] + counts[s];
    std::vector<std::size_t> next(store.offsets_.begin(), store.offsets_.end() - 1);
    store.source_.resize(n);
    for (std::size_t i = 0; i < n; ++i) store.source_[next[set_of_row[i]]++] = i;
    const std::size_t d = store.dimension_;
    store.descriptors_.resize(n * d);
    store.theta_.resize(n);
    for (std::size_t f = 0; f < n; ++f) {
      const std::size_t i = store.source_[f];
      for (std::size_t k = 0; k < d; ++k) store.descriptors_[f * d + k] = static_cast<T>(view.coordinate(i, k));
      store.theta_[f] = angles[i];
    }
    return store;
  }

  /// Number of features.
  [[nodiscard]] std::size_t size() const noexcept { return theta_.size(); }
  /// Number of tracked sets.
  [[nodiscard]] std::size_t set_count() const noexcept { return offsets_.size() - 1; }
  /// d, the scalars per descriptor.
  [[nodiscard]] std::size_t dimension() const noexcept { return dimension_; }
  /// Set s holds features offsets()[s] … offsets()[s + 1] − 1 (set_count() + 1 entries, offsets()[0] = 0).
  [[nodiscard]] std::span<const std::size_t> offsets() const noexcept { return offsets_; }
  /// Every descriptor, one per row (a cairn point set over the store's memory).
  [[nodiscard]] StridedPoints<T> descriptors() const noexcept {
    return {descriptors_.data(), size(), dimension_, static_cast<std::ptrdiff_t>(dimension_), 1};
  }
  /// Every altitude angle, radians.
  [[nodiscard]] std::span<const double> theta() const noexcept { return theta_; }
  /// The descriptor of feature f (f < size() is a precondition). O(1).
  [[nodiscard]] PointRef<T> descriptor(std::size_t f) const noexcept {
    return {descriptors_.data() + f * dimension_, 1, dimension_};
  }
  /// The descriptor's scalars of feature f, contiguous.
  [[nodiscard]] const T* descriptor_data(std::size_t f) const noexcept { return descriptors_.data() + f * dimension_; }
  /// The altitude angle of feature f.
  [[nodiscard]] double theta(std::size_t f) const noexcept { return theta_[f]; }
  /// Tracked set s as views into the store (s < set_count() is a precondition). O(1).
  [[nodiscard]] TrackedSet<T> set(std::size_t s) const noexcept {
    const std::size_t first = offsets_[s];
    const std::size_t n = offsets_[s + 1] - first;
    return {first, n,
            StridedPoints<T>(descriptors_.data() + first * dimension_, n, dimension_,
                             static_cast<std::ptrdiff_t>(dimension_), 1),
            std::span<const double>(theta_).subspan(first, n)};
  }
  /// The set that feature f belongs to. O(log set_count()).
  [[nodiscard]] std::size_t set_of(std::size_t f) const noexcept {
    std::size_t lo = 0, hi = set_count();
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (offsets_[mid] <= f) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return lo;
  }
  /// For a store made by grouped(): the input row of stored feature f; otherwise f itself.
  [[nodiscard]] std::size_t source_row(std::size_t f) const noexcept { return source_.empty() ? f : source_[f]; }

 private:
  std::size_t dimension_;
  std::vector<T> descriptors_;
  std::vector<double> theta_;
  std::vector<std::size_t> offsets_ = std::vector<std::size_t>(1, 0);
  std::vector<std::size_t> source_;  // empty unless made by grouped()
};

}  // namespace cairn
