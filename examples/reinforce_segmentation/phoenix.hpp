// A small recursive histogram-thresholding segmenter in the manner of Phoenix (Laws 1982, SRI TR 289; Ohlander,
// Price & Reddy 1978): a region is split at the valleys of its smoothed intensity histogram and each connected piece
// is split again. Its four parameters are the ones Peng & Bhanu (1998, Table 1) learn: hsmooth, maxmin, splitmin and
// height.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace reinforce_segmentation {

/// An 8-bit grey image, row-major.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width × height
};

/// The four parameters of Peng & Bhanu's Table 1.
struct PhoenixParameters {
  int hsmooth = 9;        ///< width of the uniform moving-average window smoothing the histogram (odd, ≥ 1)
  double maxmin = 160.0;  ///< peak-to-higher-shoulder ratio, in percent, an interval needs to stand alone
  int splitmin = 40;      ///< a region with fewer pixels is not split
  double height = 20.0;   ///< a peak lower than this percentage of the second-highest peak is merged away
};

/// The segmentation: a region label per pixel (0 … regions − 1).
struct Segmentation {
  std::vector<std::uint32_t> labels;
  std::size_t regions = 0;
};

namespace detail {

/// One histogram interval [first, last] with its peak (of the smoothed histogram).
struct Interval {
  int first = 0;
  int last = 0;
  double peak = 0.0;
};

/// The intervals of the region's histogram that survive Phoenix's two tests, or one interval when there is no split.
/// The histogram is smoothed by a centred uniform window of width hsmooth (zero outside 0 … 255); it is cut at its
/// local minima; then, repeatedly, the interval with the smallest ratio peak / higher shoulder (a histogram end
/// counts as a shoulder of height 0) is merged into the neighbour on its higher-shoulder side while that ratio is
/// below maxmin %; then the lowest peak is merged away while it is below height % of the second-highest peak.
inline std::vector<Interval> surviving_intervals(const std::array<int, 256>& histogram, int lo, int hi,
                                                 const PhoenixParameters& p) {
  const int half = std::max(0, (p.hsmooth - 1) / 2);
  const int first = std::max(0, lo - half);
  const int last = std::min(255, hi + half);
  std::vector<double> s(static_cast<std::size_t>(last - first + 1), 0.0);
  const double scale = 1.0 / static_cast<double>(2 * half + 1);
  long running = 0;
  for (int j = first - half; j <= first + half; ++j) {
    if (j >= 0 && j <= 255) running += histogram[static_cast<std::size_t>(j)];
  }
  for (int i = first; i <= last; ++i) {
    s[static_cast<std::size_t>(i - first)] = static_cast<double>(running) * scale;
    const int leaving = i - half;
    const int entering = i + half + 1;
    if (leaving >= 0 && leaving <= 255) running -= histogram[static_cast<std::size_t>(leaving)];
    if (entering >= 0 && entering <= 255) running += histogram[static_cast<std::size_t>(entering)];
  }
  const auto at = [&](int i) { return s[static_cast<std::size_t>(i - first)]; };

  std::vector<Interval> intervals;
  int start = first;
  for (int i = first + 1; i < last; ++i) {
    if (at(i) < at(i - 1) && at(i) <= at(i + 1)) {  // a valley: the first bin of a plateau
      intervals.push_back({start, i - 1, 0.0});
      start = i;
    }
  }
  intervals.push_back({start, last, 0.0});
  for (auto& interval : intervals) {
    for (int i = interval.first; i <= interval.last; ++i) interval.peak = std::max(interval.peak, at(i));
  }
  // The shoulder between intervals k and k + 1 is the valley bin, the first bin of interval k + 1.
  const auto left_shoulder = [&](std::size_t k) { return k == 0 ? 0.0 : at(intervals[k].first); };
  const auto right_shoulder = [&](std::size_t k) {
    return k + 1 == intervals.size() ? 0.0 : at(intervals[k + 1].first);
  };
  const auto merge = [&](std::size_t k) {  // into the neighbour on the higher-shoulder side
    const bool left = k > 0 && (k + 1 == intervals.size() || left_shoulder(k) >= right_shoulder(k));
    const std::size_t a = left ? k - 1 : k;
    intervals[a].last = intervals[a + 1].last;
    intervals[a].peak = std::max(intervals[a].peak, intervals[a + 1].peak);
    intervals.erase(intervals.begin() + static_cast<std::ptrdiff_t>(a + 1));
  };
  while (intervals.size() >= 2) {
    std::size_t worst = 0;
    double worst_ratio = 0.0;
    for (std::size_t k = 0; k < intervals.size(); ++k) {
      const double shoulder = std::max(left_shoulder(k), right_shoulder(k));
      const double ratio = shoulder > 0.0 ? 100.0 * intervals[k].peak / shoulder : 1e300;
      if (k == 0 || ratio < worst_ratio) {
        worst = k;
        worst_ratio = ratio;
      }
    }
    if (worst_ratio >= p.maxmin) break;
    merge(worst);
  }
  while (intervals.size() >= 3) {
    double highest = 0.0, second = 0.0;
    std::size_t lowest = 0;
    for (std::size_t k = 0; k < intervals.size(); ++k) {
      const double peak = intervals[k].peak;
      if (peak > highest) {
        second = highest;
        highest = peak;
      } else if (peak > second) {
        second = peak;
      }
      if (peak < intervals[lowest].peak) lowest = k;
    }
    if (intervals[lowest].peak * 100.0 >= p.height * second) break;
    merge(lowest);
  }
  return intervals;
}

}  // namespace detail

/// Segments `image`: starting from the whole image, a region of at least splitmin pixels whose histogram keeps two
/// or more intervals is replaced by the 4-connected components of its pixels grouped by interval, and each component
/// is examined in turn. O(pixels · depth) time, O(pixels) memory.
inline Segmentation segment(const GreyImage& image, const PhoenixParameters& p) {
  const int w = image.width;
  const int h = image.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  Segmentation result;
  result.labels.assign(n, 0);
  std::vector<std::uint32_t> region_token(n, 0);  // which pending region a pixel is in
  std::vector<std::uint32_t> visit_token(n, 0);
  std::vector<std::vector<std::uint32_t>> pending;
  pending.emplace_back(n);
  for (std::size_t i = 0; i < n; ++i) pending.back()[i] = static_cast<std::uint32_t>(i);
  std::uint32_t token = 0;
  std::array<int, 256> histogram{};
  std::array<int, 256> interval_of{};
  std::vector<std::uint32_t> stack;
  while (!pending.empty()) {
    std::vector<std::uint32_t> region = std::move(pending.back());
    pending.pop_back();
    const auto finish = [&] {
      for (const std::uint32_t q : region) result.labels[q] = static_cast<std::uint32_t>(result.regions);
      ++result.regions;
    };
    if (region.size() < static_cast<std::size_t>(std::max(p.splitmin, 2))) {
      finish();
      continue;
    }
    histogram.fill(0);
    int lo = 255, hi = 0;
    for (const std::uint32_t q : region) {
      const int v = image.pixels[q];
      ++histogram[static_cast<std::size_t>(v)];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const auto intervals = detail::surviving_intervals(histogram, lo, hi, p);
    if (intervals.size() < 2) {
      finish();
      continue;
    }
    for (std::size_t k = 0; k < intervals.size(); ++k) {
      for (int v = intervals[k].first; v <= intervals[k].last; ++v) interval_of[static_cast<std::size_t>(v)] = int(k);
    }
    ++token;
    for (const std::uint32_t q : region) region_token[q] = token;
    std::vector<std::vector<std::uint32_t>> pieces;
    for (const std::uint32_t seed : region) {
      if (visit_token[seed] == token) continue;
      visit_token[seed] = token;
      const int cls = interval_of[image.pixels[seed]];
      std::vector<std::uint32_t> piece;
      stack.assign(1, seed);
      while (!stack.empty()) {
        const std::uint32_t q = stack.back();
        stack.pop_back();
        piece.push_back(q);
        const int x = static_cast<int>(q % static_cast<std::uint32_t>(w));
        const int y = static_cast<int>(q / static_cast<std::uint32_t>(w));
        const auto visit = [&](int xx, int yy) {
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) return;
          const auto r = static_cast<std::uint32_t>(yy * w + xx);
          if (region_token[r] != token || visit_token[r] == token || interval_of[image.pixels[r]] != cls) return;
          visit_token[r] = token;
          stack.push_back(r);
        };
        visit(x - 1, y);
        visit(x + 1, y);
        visit(x, y - 1);
        visit(x, y + 1);
      }
      pieces.push_back(std::move(piece));
    }
    if (pieces.size() < 2) {
      finish();
      continue;
    }
    for (auto& piece : pieces) pending.push_back(std::move(piece));
  }
  return result;
}

/// The overlap score of a segmentation with the true object: the largest intersection-over-union |R ∩ M| / |R ∪ M|
/// of any region R with the object mask M (1 for an exact region, 0 when no region touches the object). Like the
/// matching confidence Peng & Bhanu use as reward, it asks whether one region of the segmentation is the object.
inline double best_overlap(const Segmentation& segmentation, const std::vector<std::uint8_t>& mask) {
  std::vector<std::size_t> inside(segmentation.regions, 0), size(segmentation.regions, 0);
  std::size_t object = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const auto r = segmentation.labels[i];
    ++size[r];
    if (mask[i] != 0) {
      ++inside[r];
      ++object;
    }
  }
  double best = 0.0;
  for (std::size_t r = 0; r < segmentation.regions; ++r) {
    if (inside[r] == 0) continue;
    const double iou = static_cast<double>(inside[r]) / static_cast<double>(size[r] + object - inside[r]);
    best = std::max(best, iou);
  }
  return best;
}

}  // namespace reinforce_segmentation
