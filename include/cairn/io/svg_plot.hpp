// A small SVG plot writer: line and scatter plots with axes, "nice" 1-2-5 ticks, labels, a title and a legend,
// in the colour-blind-safe Okabe–Ito palette. Used by the `cairn` tool for ROC curves, clusters, timelines.
// Standard library only; text is XML-escaped, numbers are written locale-independently.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/io/detail/errors.hpp"
#include "cairn/io/output_file.hpp"

namespace cairn::io {

/// How one series is drawn. An empty colour takes the next palette colour; an empty label leaves the series
/// out of the legend.
struct SeriesStyle {
  std::string label{};
  std::string color{};  ///< any SVG colour ("#0072B2", "black"); "" = next palette colour
  double width = 1.5;   ///< line width in pixels
  bool dashed = false;
  double radius = 2.5;  ///< point radius in pixels (scatter, marker)
};

/// Where the legend goes.
/// `automatic` takes the inside corner covering the fewest data points, or goes outside (right of the plot)
/// when every corner would hide more than 2 of them and more than 0.2%.
enum class LegendPosition { automatic, top_right, top_left, bottom_right, bottom_left, outside_right };

/// Axis ticks: multiples of `step` (1, 2 or 5 times a power of ten), printed with `decimals` decimals.
struct AxisTicks {
  double step = 1;
  int decimals = 0;
  std::vector<double> values;
};

/// The Okabe–Ito colour-blind-safe palette (Okabe & Ito 2008), yellow last because it is faint on white.
inline constexpr std::array<const char*, 8> okabe_ito_palette{"#0072B2", "#D55E00", "#009E73", "#E69F00",
                                                              "#CC79A7", "#56B4E9", "#000000", "#F0E442"};

namespace detail {

/// The 1-2-5 step (times a power of ten) nearest to `raw` > 0, at most 1e308 (the largest finite such step;
/// `raw` may be +inf, for an interval whose width overflows).
inline double nice_step_near(double raw) {
  constexpr double largest = 1e308;
  if (!(raw < largest)) return largest;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  const double factor = normalised < 1.5 ? 1 : normalised < 3.5 ? 2 : normalised < 7.5 ? 5 : 10;
  return std::min(largest, factor * magnitude);
}

/// hi − lo halved, computed without overflow for any finite lo <= hi (|lo|, |hi| up to the largest double).
inline double half_width(double lo, double hi) noexcept { return hi / 2 - lo / 2; }

}  // namespace detail

/// The 1-2-5 step (times a power of ten) nearest to span / target_intervals, at most 1e308. Requires span > 0,
/// finite.
inline double nice_step(double span, int target_intervals = 6) {
  detail::require(std::isfinite(span) && span > 0, "cairn::io::nice_step", "span", span, "must be finite and > 0");
  detail::require(target_intervals >= 1, "cairn::io::nice_step", "target_intervals", target_intervals, "must be >= 1");
  return detail::nice_step_near(span / target_intervals);
}

/// Ticks covering [lo, hi]: the first tick <= lo, the last >= hi, about `target_intervals` intervals between.
/// lo == hi, or an interval too narrow to tell from its ends' rounding (hi − lo below 1e-12 of their magnitude),
/// is widened to an interval around the value. Ticks that would lie beyond the largest double (bounds within a
/// step of ±1.8e308) are left out, so there the first (last) tick may fall inside [lo, hi]. O(number of ticks).
/// Throws cairn::invalid_input for non-finite bounds, lo > hi or target_intervals < 1.
inline AxisTicks nice_ticks(double lo, double hi, int target_intervals = 6) {
  constexpr std::string_view function = "cairn::io::nice_ticks";
  detail::require_finite(function, "lo", lo);
  detail::require_finite(function, "hi", hi);
  detail::require(lo <= hi, function, "lo", lo, "must be <= hi = " + detail::format_value(hi));
  detail::require(target_intervals >= 1, function, "target_intervals", target_intervals, "must be >= 1");
  constexpr double largest = std::numeric_limits<double>::max();
  const double magnitude = std::max(std::fabs(lo), std::fabs(hi));
  if (detail::half_width(lo, hi) <= magnitude * 0.5e-12) {
    const double mid = lo / 2 + hi / 2;
    const double pad = mid == 0 ? 1 : std::fabs(mid) * 0.1;
    lo = std::max(-largest, mid - pad);
    hi = std::min(largest, mid + pad);
  }
  AxisTicks ticks;
  // (hi − lo) / target without overflow: the halves' difference is finite for any finite bounds.
  ticks.step = detail::nice_step_near(detail::half_width(lo, hi) / target_intervals * 2);
  ticks.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(ticks.step) + 1e-9)));
  const double first = std::floor(lo / ticks.step + 1e-9);
  const double last = std::ceil(hi / ticks.step - 1e-9);
  // The interval spans a few steps (at most 2·target_intervals + 2, and more only when the step is capped at
  // 1e308), so k counts exactly.
  for (double k = first; k <= last; k += 1) {
    const double v = k * ticks.step;
    if (!std::isfinite(v)) continue;  // beyond the largest double
    ticks.values.push_back(std::fabs(v) < ticks.step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

namespace detail {

/// Appends `value` with `decimals` fixed decimals (locale-independent); "-0" prints as "0".
inline void append_fixed(std::string& out, double value, int decimals) {
  char text[64];
  auto result = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) result = std::to_chars(text, text + sizeof text, value, std::chars_format::general);
  std::string_view s(text, static_cast<std::size_t>(result.ptr - text));
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string_view::npos) s.remove_prefix(1);
  out.append(s);
}

/// A tick label: fixed notation with the step's decimals, or scientific for very large or small magnitudes.
inline std::string tick_label(double value, const AxisTicks& ticks) {
  std::string out;
  const double biggest = std::max(std::fabs(ticks.values.front()), std::fabs(ticks.values.back()));
  if (biggest >= 1e6 || (ticks.step < 1e-4 && biggest < 1e-2)) {
    // value = n * 10^e with e the step's exponent and n a small integer: print n's digits as d.ddde<exponent>.
    const int e = static_cast<int>(std::floor(std::log10(ticks.step) + 1e-9));
    const long long n = std::llround(value / std::pow(10.0, e));
    if (n == 0) return "0";
    std::string digits = std::to_string(n < 0 ? -n : n);
    const int exponent = e + static_cast<int>(digits.size()) - 1;
    while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
    if (n < 0) out.push_back('-');
    out.push_back(digits[0]);
    if (digits.size() > 1) out.append(".").append(digits.substr(1));
    return out.append("e").append(std::to_string(exponent));
  }
  append_fixed(out, value, ticks.decimals);
  return out;
}

/// The label of the tick at 10^k on a logarithmic axis: 0.001 … 1000 written out, "1e-5" beyond.
inline std::string log_tick_label(double k) {
  const long long e = std::llround(k);
  if (e >= 0 && e <= 3) return std::string("1") + std::string(static_cast<std::size_t>(e), '0');
  if (e < 0 && e >= -3) return "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + "1";
  return "1e" + std::to_string(e);
}

/// XML-escapes text for element content and attribute values.
inline std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out.append("&amp;");
        break;
      case '<':
        out.append("&lt;");
        break;
      case '>':
        out.append("&gt;");
        break;
      case '"':
        out.append("&quot;");
        break;
      case '\'':
        out.append("&apos;");
        break;
      default:
        out.push_back(ch);
    }
  }
  return out;
}

}  // namespace detail

/// An SVG plot built series by series, then rendered with str() or write(). Data coordinates are checked when
/// added (finite, matching sizes, not empty: cairn::invalid_input otherwise). Rendering is O(total points).
/// Not thread-safe while being built; const member functions may be called concurrently.
class SvgPlot {
 public:
  struct Options {
    std::string title{}, x_label{}, y_label{};
    double width = 640, height = 480;  ///< pixels
    std::optional<std::pair<double, double>> x_range{},
        y_range{};              ///< fixed axis ranges; default: data, widened to ticks
    bool equal_aspect = false;  ///< one data unit is as long on both axes (widens one range)
    bool legend = true;
    LegendPosition legend_position = LegendPosition::automatic;
    bool grid = true;  ///< light grid lines at the ticks
    /// Logarithmic y axis: decades 10^k as ticks; every y value (and y_range) must then be > 0. y_range is given in
    /// data units; ranges() reports the y range as log10 values.
    bool y_log = false;
  };

  /// Throws cairn::invalid_input for a width or height that is not finite and >= 100, or a range with lo >= hi.
  explicit SvgPlot(Options options) : options_(std::move(options)) {
    constexpr std::string_view function = "cairn::io::SvgPlot";
    detail::require(std::isfinite(options_.width) && options_.width >= 100, function, "options.width", options_.width,
                    "must be finite and >= 100");
    detail::require(std::isfinite(options_.height) && options_.height >= 100, function, "options.height",
                    options_.height, "must be finite and >= 100");
    check_range(options_.x_range, "options.x_range");
    check_range(options_.y_range, "options.y_range");
    if (options_.y_log && options_.y_range) {
      if (!(options_.y_range->first > 0)) {
        detail::throw_invalid(function, "options.y_range", options_.y_range->first, "must be > 0 with options.y_log");
      }
      options_.y_range = std::pair{std::log10(options_.y_range->first), std::log10(options_.y_range->second)};
    }
  }

  /// A polyline through (x[i], y[i]) in the given order.
  SvgPlot& line(std::span<const double> x, std::span<const double> y, SeriesStyle style = {}) {
    check_xy("cairn::io::SvgPlot::line", x, y);
    add(Kind::line, x, y, {}, {}, std::move(style));
    return *this;
  }

  /// One dot per point.
  SvgPlot& scatter(std::span<const double> x, std::span<const double> y, SeriesStyle style = {}) {
    check_xy("cairn::io::SvgPlot::scatter", x, y);
    add(Kind::scatter, x, y, {}, {}, std::move(style));
    return *this;
  }

  /// Dots coloured by group (palette colour group % 8, and a different marker shape for every further 8
  /// groups); legend entries "<label_prefix><group>" for the first 12 distinct groups, then "... N more".
  SvgPlot& scatter_groups(std::span<const double> x, std::span<const double> y, std::span<const std::size_t> group,
                          std::string label_prefix = "cluster ") {
    constexpr std::string_view function = "cairn::io::SvgPlot::scatter_groups";
    check_xy(function, x, y);
    detail::require_same_size(function, "group", group.size(), "x", x.size());
    Series& s = add(Kind::groups, x, y, {}, {}, SeriesStyle{});
    s.group.assign(group.begin(), group.end());
    s.label_prefix = std::move(label_prefix);
    return *this;
  }

  /// Separate segments (x0[i], y0[i]) - (x1[i], y1[i]), e.g. the edges of a tree.
  SvgPlot& segments(std::span<const double> x0, std::span<const double> y0, std::span<const double> x1,
                    std::span<const double> y1, SeriesStyle style = {}) {
    constexpr std::string_view function = "cairn::io::SvgPlot::segments";
    check_xy(function, x0, y0);
    detail::require_same_size(function, "x1", x1.size(), "x0", x0.size());
    detail::require_same_size(function, "y1", y1.size(), "x0", x0.size());
    detail::require_all_finite(function, "x1", x1, x1.size());
    detail::require_all_finite(function, "y1", y1, y1.size());
    add(Kind::segments, x0, y0, x1, y1, std::move(style));
    return *this;
  }

  /// A highlighted point with a text annotation next to it (e.g. the chosen threshold on a ROC curve).
  SvgPlot& marker(double x, double y, std::string label, SeriesStyle style = {}) {
    constexpr std::string_view function = "cairn::io::SvgPlot::marker";
    detail::require_finite(function, "x", x);
    detail::require_finite(function, "y", y);
    Series& s =
        add(Kind::marker, std::span<const double>(&x, 1), std::span<const double>(&y, 1), {}, {}, std::move(style));
    s.annotation = std::move(label);
    return *this;
  }

  /// A line across the whole plot at x (default colour grey).
  SvgPlot& vertical_line(double x, SeriesStyle style = {}) {
    detail::require_finite("cairn::io::SvgPlot::vertical_line", "x", x);
    if (style.color.empty()) style.color = reference_grey;
    add(Kind::vertical, std::span<const double>(&x, 1), {}, {}, {}, std::move(style));
    return *this;
  }

  /// A line across the whole plot at y (default colour grey).
  SvgPlot& horizontal_line(double y, SeriesStyle style = {}) {
    detail::require_finite("cairn::io::SvgPlot::horizontal_line", "y", y);
    if (style.color.empty()) style.color = reference_grey;
    add(Kind::horizontal, {}, std::span<const double>(&y, 1), {}, {}, std::move(style));
    return *this;
  }

  /// The axis ranges the plot will use (after widening to ticks and equal aspect), for tests and callers.
  [[nodiscard]] std::pair<std::pair<double, double>, std::pair<double, double>> ranges() const {
    const Frame f = layout();
    return {{f.x0, f.x1}, {f.y0, f.y1}};
  }

  /// The SVG document.
  [[nodiscard]] std::string str() const;

  /// Writes str() to `file`, replacing a previous file only when complete (io::OutputFile). Throws
  /// cairn::invalid_input when the file cannot be created, io::output_error when it cannot be written.
  void write(const std::filesystem::path& file) const {
    OutputFile out(file, "cairn::io::SvgPlot::write", "file");
    const std::string text = str();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.commit();
  }

 private:
  enum class Kind { line, scatter, groups, segments, marker, vertical, horizontal };
  static constexpr const char* reference_grey = "#777777";
  static constexpr std::size_t max_legend_groups = 12;

  struct Series {
    Kind kind;
    std::vector<double> x, y, x1, y1;
    std::vector<std::size_t> group;
    SeriesStyle style;
    std::string label_prefix;
    std::string annotation;
  };

  struct LegendEntry {
    std::string label, color;
    Kind kind;
    double width;
    bool dashed;
    int shape;
  };

  /// Data ranges, pixel geometry, the ticks and the legend box.
  struct Frame {
    double x0, x1, y0, y1;            // data ranges
    double left, right, top, bottom;  // pixel box of the plot area
    AxisTicks x_ticks, y_ticks;
    std::vector<LegendEntry> legend;  // empty: no legend drawn
    double legend_x = 0, legend_y = 0, legend_w = 0, legend_h = 0;
    // Halved differences: finite even for data near ±1.8e308, where x − x0 would overflow.
    [[nodiscard]] double px(double x) const {
      return left + detail::half_width(x0, x) / detail::half_width(x0, x1) * (right - left);
    }
    [[nodiscard]] double py(double y) const {
      return bottom - detail::half_width(y0, y) / detail::half_width(y0, y1) * (bottom - top);
    }
  };

  static void check_range(const std::optional<std::pair<double, double>>& range, std::string_view argument) {
    if (!range) return;
    const bool ok = std::isfinite(range->first) && std::isfinite(range->second) && range->first < range->second;
    if (!ok) {
      detail::throw_invalid("cairn::io::SvgPlot", argument,
                            "(" + detail::format_value(range->first) + ", " + detail::format_value(range->second) + ")",
                            "must be finite with lo < hi");
    }
  }

  static void check_xy(std::string_view function, std::span<const double> x, std::span<const double> y) {
    detail::require_non_empty(function, "x", x.size());
    detail::require_same_size(function, "y", y.size(), "x", x.size());
    detail::require_all_finite(function, "x", x, x.size());
    detail::require_all_finite(function, "y", y, y.size());
  }

  Series& add(Kind kind, std::span<const double> x, std::span<const double> y, std::span<const double> x1,
              std::span<const double> y1, SeriesStyle style) {
    if (options_.y_log) return add_log(kind, x, y, x1, y1, std::move(style));
    Series s{kind,
             {x.begin(), x.end()},
             {y.begin(), y.end()},
             {x1.begin(), x1.end()},
             {y1.begin(), y1.end()},
             {},
             std::move(style),
             {},
             {}};
    if (s.style.color.empty() && kind != Kind::groups) {
      s.style.color = okabe_ito_palette[next_color_ % okabe_ito_palette.size()];
      ++next_color_;
    }
    series_.push_back(std::move(s));
    return series_.back();
  }

  /// add() on a logarithmic y axis: the y values are stored as log10 (and must be > 0).
  Series& add_log(Kind kind, std::span<const double> x, std::span<const double> y, std::span<const double> x1,
                  std::span<const double> y1, SeriesStyle style) {
    const auto logs = [](std::span<const double> values, std::string_view name) {
      std::vector<double> out(values.size());
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (!(values[i] > 0)) {
          detail::throw_invalid("cairn::io::SvgPlot", std::string(name) + "[" + std::to_string(i) + "]", values[i],
                                "must be > 0 on a logarithmic y axis");
        }
        out[i] = std::log10(values[i]);
      }
      return out;
    };
    const std::vector<double> ly = logs(y, "y"), ly1 = logs(y1, "y1");
    options_.y_log = false;  // store the log values as they are
    Series& s = add(kind, x, ly, x1, ly1, std::move(style));
    options_.y_log = true;
    return s;
  }

  [[nodiscard]] Frame frame(double legend_reserve) const;
  [[nodiscard]] Frame layout() const;
  [[nodiscard]] std::vector<LegendEntry> legend_entries() const;
  void render_series(std::string& out, const Frame& f, const Series& s) const;
  void render_legend(std::string& out, const Frame& f) const;

  Options options_;
  std::vector<Series> series_;
  std::size_t next_color_ = 0;
};

namespace detail {

inline void append_px(std::string& out, double value) { append_fixed(out, value, 2); }

/// `name="value"` with a pixel value.
inline void append_attr(std::string& out, std::string_view name, double value) {
  out.append(" ").append(name).append("=\"");
  append_px(out, value);
  out.append("\"");
}

inline void append_attr(std::string& out, std::string_view name, std::string_view value) {
  out.append(" ").append(name).append("=\"").append(xml_escape(value)).append("\"");
}

/// A marker shape centred at (cx, cy): 0 circle, 1 square, 2 triangle, 3 diamond.
inline void append_shape(std::string& out, int shape, double cx, double cy, double r, std::string_view fill) {
  switch (shape % 4) {
    case 0:
      out.append("<circle");
      append_attr(out, "cx", cx);
      append_attr(out, "cy", cy);
      append_attr(out, "r", r);
      break;
    case 1:
      out.append("<rect");
      append_attr(out, "x", cx - r);
      append_attr(out, "y", cy - r);
      append_attr(out, "width", 2 * r);
      append_attr(out, "height", 2 * r);
      break;
    default: {
      const double k = 1.3 * r;
      out.append("<polygon points=\"");
      const std::array<std::pair<double, double>, 4> diamond{{{0, -k}, {k, 0}, {0, k}, {-k, 0}}};
      const std::array<std::pair<double, double>, 3> triangle{{{0, -k}, {k, 0.8 * k}, {-k, 0.8 * k}}};
      const std::span<const std::pair<double, double>> corners =
          shape % 4 == 2 ? std::span<const std::pair<double, double>>(triangle)
                         : std::span<const std::pair<double, double>>(diamond);
      for (const auto& [dx, dy] : corners) {
        append_px(out, cx + dx);
        out.push_back(',');
        append_px(out, cy + dy);
        out.push_back(' ');
      }
      out.back() = '"';
      break;
    }
  }
  append_attr(out, "fill", fill);
  out.append("/>\n");
}

inline void append_stroke(std::string& out, std::string_view color, double width, bool dashed) {
  append_attr(out, "stroke", color);
  append_attr(out, "stroke-width", width);
  if (dashed) {
    out.append(" stroke-dasharray=\"");
    append_px(out, 4 * width + 2);
    out.append(",");
    append_px(out, 2 * width + 2);
    out.append("\"");
  }
}

/// Rough width of text in a sans-serif font of the given size (no font metrics available).
inline double text_width(std::string_view text, double font_size) {
  std::size_t characters = 0;
  for (const char ch : text) characters += (static_cast<unsigned char>(ch) & 0xC0) != 0x80 ? 1 : 0;  // UTF-8
  return 0.58 * font_size * static_cast<double>(characters);
}

}  // namespace detail

inline SvgPlot::Frame SvgPlot::frame(double legend_reserve) const {
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const Series& s : series_) {
    for (const double v : s.x) xlo = std::min(xlo, v), xhi = std::max(xhi, v);
    for (const double v : s.x1) xlo = std::min(xlo, v), xhi = std::max(xhi, v);
    for (const double v : s.y) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
    for (const double v : s.y1) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
  }
  if (xlo > xhi) xlo = 0, xhi = 1;  // no data on this axis
  if (ylo > yhi) ylo = 0, yhi = 1;

  Frame f{};
  f.right = options_.width - 24 - legend_reserve;
  f.top = options_.title.empty() ? 24 : 44;
  f.bottom = options_.height - (options_.x_label.empty() ? 40 : 56);

  const auto axis = [](const std::optional<std::pair<double, double>>& fixed, double lo, double hi) {
    if (fixed) return *fixed;
    const AxisTicks t = nice_ticks(lo, hi);
    if (t.values.empty()) return std::pair{lo, hi};
    // The ticks cover [lo, hi] except next to the largest double, where they stop short of it.
    return std::pair{std::min(lo, t.values.front()), std::max(hi, t.values.back())};
  };
  const auto inside = [](double lo, double hi, int target) {
    AxisTicks t = nice_ticks(lo, hi, target);
    const double eps = t.step * 1e-6;
    std::erase_if(t.values, [&](double v) { return v < lo - eps || v > hi + eps; });
    if (t.values.empty()) t.values = {lo, hi};
    return t;
  };
  const auto label_width = [](const AxisTicks& t) {
    double w = 0;
    for (const double v : t.values) w = std::max(w, detail::text_width(detail::tick_label(v, t), 11));
    return w;
  };
  std::tie(f.x0, f.x1) = axis(options_.x_range, xlo, xhi);
  std::tie(f.y0, f.y1) = axis(options_.y_range, ylo, yhi);
  if (options_.y_log && !options_.y_range) {  // whole decades
    f.y0 = std::floor(ylo + 1e-9);
    f.y1 = std::max(f.y0 + 1, std::ceil(yhi - 1e-9));
  }
  const auto y_axis_ticks = [&](int target) {
    if (!options_.y_log) return inside(f.y0, f.y1, target);
    AxisTicks t;
    t.step = std::max(1.0, std::ceil((f.y1 - f.y0) / std::max(1, target)));
    for (double k = std::ceil(f.y0 - 1e-9); k <= f.y1 + 1e-9; k += t.step) t.values.push_back(k);
    if (t.values.empty()) t.values = {f.y0};
    return t;
  };
  const auto y_label_width = [&](const AxisTicks& t) {
    if (!options_.y_log) return label_width(t);
    double w = 0;
    for (const double v : t.values) w = std::max(w, detail::text_width(detail::log_tick_label(v), 11));
    return w;
  };
  const int y_target = std::clamp(static_cast<int>((f.bottom - f.top) / 60), 2, 10);
  // The left margin fits the widest y tick label (before equal aspect, which may change the labels a little).
  f.left = (options_.y_label.empty() ? 8 : 30) + std::max(24.0, y_label_width(y_axis_ticks(y_target))) + 12;

  if (options_.equal_aspect) {
    // Pixels per half data unit (halved widths do not overflow), then the wider range kept, the other widened
    // about its middle (within the finite doubles).
    constexpr double largest = std::numeric_limits<double>::max();
    const double sx = (f.right - f.left) / detail::half_width(f.x0, f.x1);
    const double sy = (f.bottom - f.top) / detail::half_width(f.y0, f.y1);
    if (sx > sy) {
      const double half = (f.right - f.left) / sy, mid = f.x0 / 2 + f.x1 / 2;
      f.x0 = std::max(-largest, mid - half), f.x1 = std::min(largest, mid + half);
    } else {
      const double half = (f.bottom - f.top) / sx, mid = f.y0 / 2 + f.y1 / 2;
      f.y0 = std::max(-largest, mid - half), f.y1 = std::min(largest, mid + half);
    }
  }

  const int x_target = std::clamp(static_cast<int>((f.right - f.left) / 90), 2, 10);
  f.x_ticks = inside(f.x0, f.x1, x_target);
  f.y_ticks = y_axis_ticks(y_target);
  return f;
}

inline std::vector<SvgPlot::LegendEntry> SvgPlot::legend_entries() const {
  std::vector<LegendEntry> entries;
  for (const Series& s : series_) {
    if (s.kind == Kind::groups) {
      std::vector<std::size_t> distinct = s.group;
      std::sort(distinct.begin(), distinct.end());
      distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
      for (std::size_t k = 0; k < distinct.size() && k < max_legend_groups; ++k) {
        const std::size_t g = distinct[k];
        entries.push_back({s.label_prefix + std::to_string(g), okabe_ito_palette[g % okabe_ito_palette.size()],
                           Kind::scatter, 1, false, static_cast<int>(g / okabe_ito_palette.size())});
      }
      if (distinct.size() > max_legend_groups) {
        entries.push_back(
            {"... " + std::to_string(distinct.size() - max_legend_groups) + " more", "", Kind::groups, 1, false, 0});
      }
    } else if (!s.style.label.empty()) {
      entries.push_back({s.style.label, s.style.color, s.kind, s.style.width, s.style.dashed, 0});
    }
  }
  return entries;
}

inline void SvgPlot::render_series(std::string& out, const Frame& f, const Series& s) const {
  switch (s.kind) {
    case Kind::line: {
      out.append("<polyline fill=\"none\"");
      detail::append_stroke(out, s.style.color, s.style.width, s.style.dashed);
      out.append(" stroke-linejoin=\"round\" points=\"");
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        detail::append_px(out, f.px(s.x[i]));
        out.push_back(',');
        detail::append_px(out, f.py(s.y[i]));
        out.push_back(i + 1 < s.x.size() ? ' ' : '"');
      }
      out.append("/>\n");
      break;
    }
    case Kind::scatter:
      out.append("<g");
      detail::append_attr(out, "fill", s.style.color);
      out.append(">\n");
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        out.append("<circle");
        detail::append_attr(out, "cx", f.px(s.x[i]));
        detail::append_attr(out, "cy", f.py(s.y[i]));
        detail::append_attr(out, "r", s.style.radius);
        out.append("/>\n");
      }
      out.append("</g>\n");
      break;
    case Kind::groups:
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const std::size_t g = s.group[i];
        detail::append_shape(out, static_cast<int>((g / okabe_ito_palette.size()) % 4), f.px(s.x[i]), f.py(s.y[i]),
                             s.style.radius, okabe_ito_palette[g % okabe_ito_palette.size()]);
      }
      break;
    case Kind::segments: {
      out.append("<path fill=\"none\"");
      detail::append_stroke(out, s.style.color, s.style.width, s.style.dashed);
      out.append(" d=\"");
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        out.append("M");
        detail::append_px(out, f.px(s.x[i]));
        out.push_back(',');
        detail::append_px(out, f.py(s.y[i]));
        out.append("L");
        detail::append_px(out, f.px(s.x1[i]));
        out.push_back(',');
        detail::append_px(out, f.py(s.y1[i]));
      }
      out.append("\"/>\n");
      break;
    }
    case Kind::marker: {
      const double cx = f.px(s.x[0]), cy = f.py(s.y[0]);
      out.append("<circle");
      detail::append_attr(out, "cx", cx);
      detail::append_attr(out, "cy", cy);
      detail::append_attr(out, "r", 2 * s.style.radius);
      detail::append_attr(out, "fill", s.style.color);
      out.append(" stroke=\"white\" stroke-width=\"1.5\"/>\n");
      if (!s.annotation.empty()) {
        const bool left = cx + 8 + detail::text_width(s.annotation, 12) > f.right;
        const bool below = cy - 8 - 12 < f.top;
        out.append("<text font-size=\"12\"");
        detail::append_attr(out, "x", left ? cx - 8 : cx + 8);
        detail::append_attr(out, "y", below ? cy + 18 : cy - 8);
        out.append(left ? " text-anchor=\"end\"" : "");
        detail::append_attr(out, "fill", s.style.color);
        out.append(">").append(detail::xml_escape(s.annotation)).append("</text>\n");
      }
      break;
    }
    case Kind::vertical:
    case Kind::horizontal: {
      const bool vertical = s.kind == Kind::vertical;
      out.append("<line");
      detail::append_attr(out, "x1", vertical ? f.px(s.x[0]) : f.left);
      detail::append_attr(out, "y1", vertical ? f.top : f.py(s.y[0]));
      detail::append_attr(out, "x2", vertical ? f.px(s.x[0]) : f.right);
      detail::append_attr(out, "y2", vertical ? f.bottom : f.py(s.y[0]));
      detail::append_stroke(out, s.style.color, s.style.width, s.style.dashed);
      out.append("/>\n");
      break;
    }
  }
}

inline SvgPlot::Frame SvgPlot::layout() const {
  Frame f = frame(0);
  std::vector<LegendEntry> entries = legend_entries();
  if (!options_.legend || entries.empty()) return f;
  constexpr double font = 12, row = 18, pad = 8, sample = 24, gap = 8;
  double text = 0;
  for (const auto& e : entries) text = std::max(text, detail::text_width(e.label, font));
  const double w = pad + sample + 6 + text + pad;
  const double h = pad + row * static_cast<double>(entries.size()) + pad - 4;

  const auto origin = [&](const Frame& g, LegendPosition p) {
    const bool right = p == LegendPosition::top_right || p == LegendPosition::bottom_right;
    const bool top = p == LegendPosition::top_right || p == LegendPosition::top_left;
    return std::pair{right ? g.right - w - gap : g.left + gap, top ? g.top + gap : g.bottom - h - gap};
  };
  LegendPosition position = options_.legend_position;
  if (position == LegendPosition::automatic) {
    // Count the data points (and points along lines) each inside corner would hide.
    const std::array<LegendPosition, 4> corners{LegendPosition::top_right, LegendPosition::top_left,
                                                LegendPosition::bottom_right, LegendPosition::bottom_left};
    std::size_t best = std::numeric_limits<std::size_t>::max(), total = 0;
    for (const LegendPosition p : corners) {
      // Named copies: a lambda may not capture a structured binding before C++20's P1091 (Clang < 16).
      const auto corner = origin(f, p);
      const double x = corner.first;
      const double y = corner.second;
      std::size_t covered = 0, seen = 0;
      const auto count = [&](double px, double py) {
        ++seen;
        covered += (px >= x && px <= x + w && py >= y && py <= y + h) ? 1 : 0;
      };
      for (const Series& s : series_) {
        if (s.x.empty() || s.y.empty()) continue;                                // reference lines
        const std::size_t stride = std::max<std::size_t>(1, s.x.size() / 4096);  // sample big series
        for (std::size_t i = 0; i < s.x.size(); i += stride) {
          count(f.px(s.x[i]), f.py(s.y[i]));
          const bool joined = s.kind == Kind::line && i + 1 < s.x.size();
          const double tx = joined ? s.x[i + 1] : s.kind == Kind::segments ? s.x1[i] : 0;
          const double ty = joined ? s.y[i + 1] : s.kind == Kind::segments ? s.y1[i] : 0;
          if ((joined || s.kind == Kind::segments) && stride == 1) {
            for (int k = 1; k < 8; ++k) {  // points along the segment, so a line through the box counts
              const double t = k / 8.0;
              count(f.px(s.x[i] + t * (tx - s.x[i])), f.py(s.y[i] + t * (ty - s.y[i])));
            }
          }
        }
      }
      total = seen;
      if (covered < best) best = covered, position = p;
    }
    if (best > std::max<std::size_t>(2, total / 500)) position = LegendPosition::outside_right;
  }
  if (position == LegendPosition::outside_right) {
    f = frame(w + 2 * gap);
    f.legend_x = f.right + 2 * gap;
    f.legend_y = f.top;
  } else {
    std::tie(f.legend_x, f.legend_y) = origin(f, position);
  }
  f.legend = std::move(entries);
  f.legend_w = w;
  f.legend_h = h;
  return f;
}

inline void SvgPlot::render_legend(std::string& out, const Frame& f) const {
  if (f.legend.empty()) return;
  constexpr double row = 18, pad = 8, sample = 24;
  out.append("<g class=\"legend\">\n<rect");
  detail::append_attr(out, "x", f.legend_x);
  detail::append_attr(out, "y", f.legend_y);
  detail::append_attr(out, "width", f.legend_w);
  detail::append_attr(out, "height", f.legend_h);
  out.append(" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\" stroke-width=\"0.8\"/>\n");
  double cy = f.legend_y + pad + row / 2 - 2;
  for (const auto& e : f.legend) {
    const double sx = f.legend_x + pad;
    if (e.kind == Kind::scatter || e.kind == Kind::marker) {
      detail::append_shape(out, e.shape, sx + sample / 2, cy, e.kind == Kind::marker ? 5 : 4, e.color);
    } else if (e.kind != Kind::groups) {
      out.append("<line");
      detail::append_attr(out, "x1", sx);
      detail::append_attr(out, "y1", cy);
      detail::append_attr(out, "x2", sx + sample);
      detail::append_attr(out, "y2", cy);
      detail::append_stroke(out, e.color, std::max(e.width, 1.5), e.dashed);
      out.append("/>\n");
    }
    out.append("<text font-size=\"12\"");
    detail::append_attr(out, "x", sx + sample + 6);
    detail::append_attr(out, "y", cy + 4);
    out.append(">").append(detail::xml_escape(e.label)).append("</text>\n");
    cy += row;
  }
  out.append("</g>\n");
}

inline std::string SvgPlot::str() const {
  const Frame f = layout();
  std::string out;
  out.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"");
  detail::append_attr(out, "width", options_.width);
  detail::append_attr(out, "height", options_.height);
  out.append(" viewBox=\"0 0 ");
  detail::append_px(out, options_.width);
  out.append(" ");
  detail::append_px(out, options_.height);
  out.append("\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n");
  out.append("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
  if (!options_.title.empty()) {
    out.append("<title>").append(detail::xml_escape(options_.title)).append("</title>\n");
    out.append("<text font-size=\"16\" font-weight=\"bold\" text-anchor=\"middle\"");
    detail::append_attr(out, "x", (f.left + f.right) / 2);
    detail::append_attr(out, "y", 28.0);
    out.append(">").append(detail::xml_escape(options_.title)).append("</text>\n");
  }
  out.append("<defs><clipPath id=\"plot-area\"><rect");
  detail::append_attr(out, "x", f.left);
  detail::append_attr(out, "y", f.top);
  detail::append_attr(out, "width", f.right - f.left);
  detail::append_attr(out, "height", f.bottom - f.top);
  out.append("/></clipPath></defs>\n");

  // Grid and ticks.
  out.append("<g class=\"axes\" font-size=\"11\" fill=\"#333333\">\n");
  for (const double v : f.x_ticks.values) {
    const double px = f.px(v);
    if (options_.grid) {
      out.append("<line");
      detail::append_attr(out, "x1", px);
      detail::append_attr(out, "y1", f.top);
      detail::append_attr(out, "x2", px);
      detail::append_attr(out, "y2", f.bottom);
      out.append(" stroke=\"#e6e6e6\" stroke-width=\"1\"/>\n");
    }
    out.append("<line");
    detail::append_attr(out, "x1", px);
    detail::append_attr(out, "y1", f.bottom);
    detail::append_attr(out, "x2", px);
    detail::append_attr(out, "y2", f.bottom + 5);
    out.append(" stroke=\"#333333\" stroke-width=\"1\"/>\n<text text-anchor=\"middle\"");
    detail::append_attr(out, "x", px);
    detail::append_attr(out, "y", f.bottom + 18);
    out.append(">").append(detail::tick_label(v, f.x_ticks)).append("</text>\n");
  }
  for (const double v : f.y_ticks.values) {
    const double py = f.py(v);
    if (options_.grid) {
      out.append("<line");
      detail::append_attr(out, "x1", f.left);
      detail::append_attr(out, "y1", py);
      detail::append_attr(out, "x2", f.right);
      detail::append_attr(out, "y2", py);
      out.append(" stroke=\"#e6e6e6\" stroke-width=\"1\"/>\n");
    }
    out.append("<line");
    detail::append_attr(out, "x1", f.left - 5);
    detail::append_attr(out, "y1", py);
    detail::append_attr(out, "x2", f.left);
    detail::append_attr(out, "y2", py);
    out.append(" stroke=\"#333333\" stroke-width=\"1\"/>\n<text text-anchor=\"end\"");
    detail::append_attr(out, "x", f.left - 8);
    detail::append_attr(out, "y", py + 4);
    out.append(">")
        .append(options_.y_log ? detail::log_tick_label(v) : detail::tick_label(v, f.y_ticks))
        .append("</text>\n");
  }
  out.append("</g>\n");

  out.append("<g class=\"data\" clip-path=\"url(#plot-area)\">\n");
  for (const Series& s : series_) render_series(out, f, s);
  out.append("</g>\n");

  // Frame on top of the data, then the axis labels and the legend.
  out.append("<rect fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"");
  detail::append_attr(out, "x", f.left);
  detail::append_attr(out, "y", f.top);
  detail::append_attr(out, "width", f.right - f.left);
  detail::append_attr(out, "height", f.bottom - f.top);
  out.append("/>\n");
  if (!options_.x_label.empty()) {
    out.append("<text font-size=\"13\" text-anchor=\"middle\"");
    detail::append_attr(out, "x", (f.left + f.right) / 2);
    detail::append_attr(out, "y", options_.height - 14);
    out.append(">").append(detail::xml_escape(options_.x_label)).append("</text>\n");
  }
  if (!options_.y_label.empty()) {
    const double cx = 18, cy = (f.top + f.bottom) / 2;
    out.append("<text font-size=\"13\" text-anchor=\"middle\"");
    detail::append_attr(out, "x", cx);
    detail::append_attr(out, "y", cy);
    out.append(" transform=\"rotate(-90 ");
    detail::append_px(out, cx);
    out.append(" ");
    detail::append_px(out, cy);
    out.append(")\">").append(detail::xml_escape(options_.y_label)).append("</text>\n");
  }
  render_legend(out, f);
  out.append("</svg>\n");
  return out;
}

}  // namespace cairn::io
