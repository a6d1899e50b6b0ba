// Surprise-based landmark detection (Ranganathan & Dellaert, "Bayesian surprise and landmark detection", §IV): a
// streaming detector that smooths the surprise series with a fixed window and declares a landmark at a local maximum
// of the smoothed surprise above the expected surprise; the place model starts afresh at each landmark.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <ranges>
#include <string_view>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/surprise/expected_surprise.hpp"
#include "cairn/surprise/histogram.hpp"
#include "cairn/surprise/kl.hpp"
#include "cairn/surprise/place_model.hpp"

namespace cairn {

/// Options of LandmarkDetector and detect_landmarks.
struct LandmarkDetectorOptions {
  /// Width w ≥ 1 of the moving average: the smoothed value at step j is the mean surprise over steps
  /// j − ⌊w/2⌋ … j + ⌈w/2⌉ − 1 (centred for odd w) that lie in j's place segment and in the series.
  std::size_t window = 5;
  std::size_t samples = 100;  ///< N ≥ 1 measurements drawn for each expected surprise
  std::uint64_t seed = 0;     ///< the expected surprise of step j uses stream j of this seed (ExpectedSurpriseOptions)
  /// A landmark needs at least this many (≥ 1) measurements of the current place before it.
  std::size_t min_place_measurements = 3;
  /// κ ≥ 0: a landmark's smoothed surprise must exceed κ times the expected surprise. 1 is Ranganathan & Dellaert's
  /// rule; larger values trade missed landmarks for fewer false ones (docs/surprise_evaluation.md).
  double threshold_factor = 1.0;
  SurpriseUnits units = SurpriseUnits::nats;  ///< units of the reported surprise values (decisions do not change)
  int threads = 0;                            ///< threads of the expected surprise; results do not depend on it
  /// How the expected surprise scores its samples (the same values either way; fused is faster).
  ExpectedSurpriseMethod expected_method = ExpectedSurpriseMethod::fused;
};

/// The detector's verdict on one measurement (step `index`, counted from 0).
struct SurpriseStep {
  std::size_t index = 0;
  /// The surprise of the measurement under its place model (NaN for the series' first measurement: no prior yet).
  double surprise = std::numeric_limits<double>::quiet_NaN();
  /// The expected surprise of the place model the measurement met (NaN for the first measurement).
  double expected = std::numeric_limits<double>::quiet_NaN();
  /// The moving average of the surprise (non-finite values left out; NaN if the window holds none).
  double smoothed = std::numeric_limits<double>::quiet_NaN();
  bool is_landmark = false;
};

/// A whole series: one step per measurement, and the landmark indices in increasing order.
struct LandmarkSeries {
  std::vector<SurpriseStep> steps;
  std::vector<std::size_t> landmarks;
};

/// Streaming landmark detector over any PlaceModel. For each measurement z_t pushed:
/// 1. expected e_t = expected_surprise(model, N, seed, stream t) and surprise s_t = model.surprise(z_t) (both NaN
///    while the place model is empty, i.e. for t = 0), then model.add(z_t);
/// 2. step f = t − ⌈w/2⌉ is decided, since the smoothed values m_{f−1}, m_f, m_{f+1} are then all known: f is a
///    landmark iff m_f > m_{f−1}, m_f ≥ m_{f+1} (the first step of a plateau), m_f > κ·e_f, and the place held at least
///    min_place_measurements measurements before f. Neighbours must lie in f's segment: the first step of a segment
///    and the series' last step are never landmarks.
/// 3. On a landmark at f, measurement f starts a new place: the model is cleared, z_f … z_t are added again and
///    s, e of steps f + 1 … t recomputed against the new place; smoothing windows start again at step f + 1.
/// So a maximum is confirmed ⌈w/2⌉ steps late (w/2 for even w): push() returns the step decided by this
/// measurement, finish() the remaining ones (windows then clipped at the series' end). detect_landmarks() runs a
/// whole series through the same logic and gives the same answer.
/// Cost per push: one expected surprise (N samples and surprises), one surprise and one add, O(w) for smoothing;
/// a landmark adds ⌈w/2⌉ + 1 adds and ⌈w/2⌉ expected surprises. Memory O(w) measurements and O(place length) values.
/// Thread safety: one detector per thread (the expected surprise uses the core thread pool internally).
template <PlaceModel M>
class LandmarkDetector {
 public:
  using measurement_type = typename M::measurement_type;

  /// Starts with `model` as the first place's model (normally empty; measurements already in it count as the
  /// place's). Throws cairn::invalid_input for window = 0, samples = 0, min_place_measurements = 0, threads < 0, or a
  /// threshold_factor that is negative or not finite.
  explicit LandmarkDetector(M model, LandmarkDetectorOptions options = {})
      : model_(std::move(model)), options_(options) {
    constexpr std::string_view function = "cairn::LandmarkDetector";
    if (options.window == 0) detail::throw_invalid(function, "options.window", options.window, "must be >= 1");
    if (options.samples == 0) detail::throw_invalid(function, "options.samples", options.samples, "must be >= 1");
    if (options.min_place_measurements == 0) {
      detail::throw_invalid(function, "options.min_place_measurements", options.min_place_measurements, "must be >= 1");
    }
    if (options.threads < 0) detail::throw_invalid(function, "options.threads", options.threads, "must be >= 0");
    if (!(std::isfinite(options.threshold_factor) && options.threshold_factor >= 0)) {
      detail::throw_invalid(function, "options.threshold_factor", options.threshold_factor, "must be finite and >= 0");
    }
  }

  /// ⌈w/2⌉: how many measurements after a step its verdict comes.
  [[nodiscard]] std::size_t delay() const noexcept { return (options_.window + 1) / 2; }
  [[nodiscard]] const LandmarkDetectorOptions& options() const noexcept { return options_; }
  /// The current place's model (holding the measurements since the last landmark).
  [[nodiscard]] const M& model() const noexcept { return model_; }
  /// Index of the first measurement of the current place.
  [[nodiscard]] std::size_t place_start() const noexcept { return place_start_; }
  /// Measurements pushed so far.
  [[nodiscard]] std::size_t size() const noexcept { return count_; }

  /// Pushes measurement z_t and returns the verdict on step t − ⌈w/2⌉ once there is one.
  /// Throws what the model throws for a bad measurement (the detector is then unchanged), and cairn::invalid_input
  /// after finish().
  std::optional<SurpriseStep> push(const measurement_type& z) {
    if (finished_) {
      detail::throw_invalid("cairn::LandmarkDetector::push", "z", "cannot be pushed after finish()");
    }
    const std::size_t t = count_;
    const auto [s, e] = observe(z, t);
    model_.add(z);
    pending_.push_back(z);
    surprise_.push_back(s);
    expected_.push_back(e);
    ++count_;
    if (t >= next_ + delay()) return decide(next_, t);
    return std::nullopt;
  }

  /// Decides every step not decided yet (smoothing windows clipped at the last measurement) and ends the series.
  std::vector<SurpriseStep> finish() {
    std::vector<SurpriseStep> steps;
    if (!finished_) {
      while (next_ < count_) steps.push_back(decide(next_, count_ - 1));
      finished_ = true;
    }
    return steps;
  }

 private:
  /// (s_t, e_t) of z against the current model, in the options' units; NaN while the model is empty.
  std::pair<double, double> observe(const measurement_type& z, std::size_t t) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (model_.size() == 0) return {nan, nan};
    const double e = expected_surprise(model_,
                                       ExpectedSurpriseOptions{.samples = options_.samples,
                                                               .seed = options_.seed,
                                                               .threads = options_.threads,
                                                               .method = options_.expected_method},
                                       t);
    const double s = static_cast<double>(model_.surprise(z));
    return {in_units(s, options_.units), in_units(e, options_.units)};
  }

  [[nodiscard]] double value(const std::deque<double>& values, std::size_t index) const {
    return values[index - history_start_];
  }

  /// The moving average at step j over the steps of j's segment up to `last`.
  [[nodiscard]] double smoothed(std::size_t j, std::size_t last) const {
    const std::size_t before = options_.window / 2;
    const std::size_t lo = std::max(segment_start_, j >= before ? j - before : 0);
    const std::size_t hi = std::min(last, j + delay() - 1);
    double sum = 0;
    std::size_t used = 0;
    for (std::size_t i = lo; i <= hi; ++i) {
      const double s = value(surprise_, i);
      if (std::isfinite(s)) sum += s, ++used;
    }
    return used == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(used);
  }

  SurpriseStep decide(std::size_t f, std::size_t last) {
    SurpriseStep step;
    step.index = f;
    step.surprise = value(surprise_, f);
    step.expected = value(expected_, f);
    step.smoothed = smoothed(f, last);
    if (f > segment_start_ && f < last && f - place_start_ >= options_.min_place_measurements) {
      const double previous = smoothed(f - 1, last);
      const double next = smoothed(f + 1, last);
      step.is_landmark = step.smoothed > previous && step.smoothed >= next &&
                         step.smoothed > options_.threshold_factor * step.expected;
    }
    if (step.is_landmark) start_place(f, last);
    pending_.pop_front();
    next_ = f + 1;
    // Keep the values the next decisions may read: from m_{next−1}'s window start on, within the segment.
    const std::size_t keep_from =
        std::max(segment_start_, next_ >= options_.window / 2 + 1 ? next_ - options_.window / 2 - 1 : 0);
    while (history_start_ < keep_from) {
      surprise_.pop_front();
      expected_.pop_front();
      ++history_start_;
    }
    return step;
  }

  /// A landmark at f: measurement f starts the new place; steps f + 1 … last are seen again by the new model.
  void start_place(std::size_t f, std::size_t last) {
    model_.clear();
    model_.add(pending_.front());
    place_start_ = f;
    segment_start_ = f + 1;
    for (std::size_t j = f + 1; j <= last; ++j) {
      const measurement_type& z = pending_[j - f];
      const auto [s, e] = observe(z, j);
      surprise_[j - history_start_] = s;
      expected_[j - history_start_] = e;
      model_.add(z);
    }
  }

  M model_;
  LandmarkDetectorOptions options_;
  std::size_t count_ = 0;                 // measurements pushed
  std::size_t next_ = 0;                  // first step not decided yet
  std::size_t place_start_ = 0;           // first measurement of the current place
  std::size_t segment_start_ = 0;         // first step of the current smoothing segment
  std::size_t history_start_ = 0;         // index of surprise_[0] and expected_[0]
  std::deque<measurement_type> pending_;  // z_next … z_{count−1}
  std::deque<double> surprise_, expected_;
  bool finished_ = false;
};

/// Runs a whole series of measurements through a LandmarkDetector (push each, then finish): the same steps and
/// landmarks as streaming. `model` is the first place's model (normally empty).
/// Cost and exceptions as LandmarkDetector.
template <PlaceModel M, std::ranges::input_range R>
requires std::convertible_to < std::ranges::range_reference_t<const R>,
const typename M::measurement_type& >
    LandmarkSeries detect_landmarks(M model, const R& measurements, const LandmarkDetectorOptions& options = {}) {
  LandmarkDetector<M> detector(std::move(model), options);
  LandmarkSeries series;
  const auto record = [&](const SurpriseStep& step) {
    if (step.is_landmark) series.landmarks.push_back(step.index);
    series.steps.push_back(step);
  };
  for (const auto& z : measurements) {
    if (const auto step = detector.push(z)) record(*step);
  }
  for (const SurpriseStep& step : detector.finish()) record(step);
  return series;
}

/// detect_landmarks over any cairn::HistogramSet (an Eigen matrix with one histogram per row, …) with a place model
/// whose measurements are cairn::SparseHistogram (EdcmPlaceModel): each histogram is converted as it is pushed.
template <PlaceModel M, HistogramSet S>
requires std::same_as<typename M::measurement_type, SparseHistogram> &&
    (!std::ranges::input_range<S> ||
     !std::convertible_to<std::ranges::range_reference_t<const S>, const SparseHistogram&>)LandmarkSeries
    detect_landmarks(M model, const S& histograms, const LandmarkDetectorOptions& options = {}) {
  LandmarkDetector<M> detector(std::move(model), options);
  LandmarkSeries series;
  const auto record = [&](const SurpriseStep& step) {
    if (step.is_landmark) series.landmarks.push_back(step.index);
    series.steps.push_back(step);
  };
  for (std::size_t d = 0; d < histogram_count(histograms); ++d) {
    if (const auto step = detector.push(to_sparse_histogram(histogram_at(histograms, d)))) record(*step);
  }
  for (const SurpriseStep& step : detector.finish()) record(step);
  return series;
}

}  // namespace cairn
