// The SVG plot writer: well-formed XML, legend entries, escaping, nice 1-2-5 ticks that cover the data,
// equal aspect, and rejection of bad data.
#include <cairn/core/random.hpp>
#include <cairn/io/svg_plot.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::io::SeriesStyle;
using cairn::io::SvgPlot;
using cairn::testing::invalid_input_message;

namespace {

/// A small XML well-formedness check: every tag closed in order, attributes quoted, '&' only in entities,
/// no '<' or '>' in text. Returns "" when well formed, else what is wrong.
std::string xml_problem(const std::string& xml) {
  std::vector<std::string> open;
  std::size_t i = 0;
  if (xml.rfind("<?xml", 0) == 0) i = xml.find("?>") + 2;
  bool root_closed = false;
  while (i < xml.size()) {
    const char ch = xml[i];
    if (ch == '<') {
      const std::size_t end = xml.find('>', i);
      if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
      std::string tag = xml.substr(i + 1, end - i - 1);
      // Quotes inside the tag must balance.
      std::size_t quotes = 0;
      for (const char c : tag) quotes += c == '"' ? 1 : 0;
      if (quotes % 2 != 0) return "unbalanced quotes in <" + tag + ">";
      if (!tag.empty() && tag[0] == '/') {
        const std::string name = tag.substr(1);
        if (open.empty() || open.back() != name)
          return "</" + name + "> does not close <" + (open.empty() ? "" : open.back()) + ">";
        open.pop_back();
        if (open.empty()) root_closed = true;
      } else {
        if (root_closed) return "content after the root element";
        const bool self_closing = !tag.empty() && tag.back() == '/';
        const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
        if (name.empty()) return "empty tag name";
        if (!self_closing) open.push_back(name);
      }
      i = end + 1;
    } else if (ch == '>') {
      return "'>' in text at " + std::to_string(i);
    } else if (ch == '&') {
      const std::size_t semicolon = xml.find(';', i);
      const std::string entity = xml.substr(i, semicolon - i + 1);
      if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" && entity != "&apos;") {
        return "bad entity " + entity;
      }
      ++i;
    } else {
      ++i;
    }
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  if (!root_closed) return "no root element";
  return "";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool is_one_two_five(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  return std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 || std::fabs(mantissa - 5) < 1e-9;
}

}  // namespace

TEST_CASE("svg: nice ticks for hand-worked ranges", "[io][svg]") {
  // span / 6 intervals, rounded to 1, 2 or 5 times a power of ten; first tick <= lo, last >= hi.
  const auto unit = cairn::io::nice_ticks(0, 1);
  CHECK(unit.step == Approx(0.2));  // 1/6 = 0.167 -> 0.2
  REQUIRE(unit.values.size() == 6);
  CHECK(unit.values.front() == 0);
  CHECK(unit.values.back() == Approx(1));
  CHECK(unit.decimals == 1);

  const auto shifted = cairn::io::nice_ticks(-3, 97);  // 100/6 = 16.7 -> 20
  CHECK(shifted.step == Approx(20));
  CHECK(shifted.values.front() == Approx(-20));
  CHECK(shifted.values.back() == Approx(100));
  CHECK(shifted.decimals == 0);

  const auto small = cairn::io::nice_ticks(0.0012, 0.0047);  // 0.0035/6 = 0.00058 -> 0.0005
  CHECK(small.step == Approx(0.0005));
  CHECK(small.values.front() == Approx(0.001));
  CHECK(small.values.back() == Approx(0.005));
  CHECK(small.decimals == 4);

  const auto flat = cairn::io::nice_ticks(5, 5);  // widened to [4.5, 5.5]
  CHECK(flat.values.front() <= 4.5);
  CHECK(flat.values.back() >= 5.5);

  CHECK(cairn::io::detail::tick_label(0.30000000000000004, unit) == "0.3");
  CHECK(cairn::io::detail::tick_label(-0.0, unit) == "0.0");
  const auto big = cairn::io::nice_ticks(0, 3e7);
  CHECK(cairn::io::detail::tick_label(2e6 * 7.5, big) == "1.5e7");
  CHECK(cairn::io::detail::tick_label(2e7, big) == "2e7");
  CHECK(cairn::io::detail::tick_label(-5e6, big) == "-5e6");
  const auto tiny = cairn::io::nice_ticks(0, 1.2e-5);
  CHECK(cairn::io::detail::tick_label(1e-5, tiny) == "1e-5");
  CHECK(cairn::io::detail::tick_label(6e-6, tiny) == "6e-6");
  CHECK(cairn::io::detail::tick_label(0, tiny) == "0");

  CHECK_THROWS_AS(cairn::io::nice_ticks(1, 0), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::io::nice_ticks(0, std::nan("")), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::io::nice_ticks(0, 1, 0), cairn::invalid_input);
}

TEST_CASE("svg: nice ticks cover any range with equally spaced 1-2-5 steps", "[io][svg]") {
  constexpr std::uint64_t seed = 77;
  INFO("seed " << seed);
  cairn::Rng rng(seed);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, cairn::uniform01(rng) * 16 - 8);
    const double a = (cairn::uniform01(rng) - 0.5) * scale * 10, b = a + cairn::uniform01(rng) * scale + 1e-300;
    const auto t = cairn::io::nice_ticks(a, b);
    INFO("range [" << a << ", " << b << "] step " << t.step);
    REQUIRE(is_one_two_five(t.step));
    REQUIRE(t.values.front() <= a);
    REQUIRE(t.values.back() >= b);
    REQUIRE(t.values.size() >= 3);
    REQUIRE(t.values.size() <= 14);
    for (std::size_t k = 1; k < t.values.size(); ++k) REQUIRE(t.values[k] - t.values[k - 1] == Approx(t.step));
    // Nothing wasted: the covering ticks are the tightest multiples of step.
    REQUIRE(t.values.front() > a - t.step * (1 + 1e-6));
    REQUIRE(t.values.back() < b + t.step * (1 + 1e-6));
  }
}

TEST_CASE("svg: a line and scatter plot is well-formed XML with axes, labels and legend", "[io][svg]") {
  const std::vector<double> x{0, 0.25, 0.5, 1}, y{0, 0.6, 0.8, 1};
  SvgPlot plot({.title = "ROC <test> & more", .x_label = "false positive rate", .y_label = "true positive rate"});
  plot.line(x, y, {.label = "curve \"A\""})
      .scatter(x, y, {.label = "points", .color = "#123456"})
      .line(std::vector<double>{0, 1}, std::vector<double>{0, 1}, {.label = "chance", .dashed = true})
      .marker(0.25, 0.6, "t = 0.7 <best>")
      .vertical_line(0.5)
      .horizontal_line(0.8, {.label = "target"});
  const std::string svg = plot.str();
  INFO(svg);
  CHECK(xml_problem(svg).empty());
  CHECK(xml_problem(svg) == "");
  CHECK(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
  CHECK(svg.find("ROC &lt;test&gt; &amp; more") != std::string::npos);
  CHECK(svg.find("ROC <test>") == std::string::npos);
  CHECK(svg.find(">false positive rate</text>") != std::string::npos);
  CHECK(svg.find(">true positive rate</text>") != std::string::npos);
  CHECK(svg.find(">curve &quot;A&quot;</text>") != std::string::npos);
  CHECK(svg.find(">points</text>") != std::string::npos);
  CHECK(svg.find(">chance</text>") != std::string::npos);
  CHECK(svg.find(">target</text>") != std::string::npos);
  CHECK(svg.find(">t = 0.7 &lt;best&gt;</text>") != std::string::npos);
  CHECK(svg.find("stroke-dasharray") != std::string::npos);
  CHECK(svg.find("fill=\"#123456\"") != std::string::npos);
  CHECK(count(svg, "<polyline") == 2);
  // Tick labels 0.0, 0.2, ..., 1.0 on both axes.
  for (const char* label : {">0.0</text>", ">0.2</text>", ">0.4</text>", ">0.6</text>", ">0.8</text>", ">1.0</text>"}) {
    CHECK(count(svg, label) == 2);
  }
  // The first palette colour goes to the first series without one.
  CHECK(svg.find("stroke=\"#0072B2\"") != std::string::npos);
}

TEST_CASE("svg: axis ranges cover the data, or are as given", "[io][svg]") {
  SvgPlot plot({});
  plot.scatter(std::vector<double>{-3, 97}, std::vector<double>{0.0012, 0.0047});
  const auto [xr, yr] = plot.ranges();
  CHECK(xr.first == Approx(-20));
  CHECK(xr.second == Approx(100));
  CHECK(yr.first == Approx(0.001));
  CHECK(yr.second == Approx(0.005));

  SvgPlot fixed({.x_range = std::pair{0.0, 1.0}, .y_range = std::pair{-1.0, 1.0}});
  fixed.line(std::vector<double>{-5, 5}, std::vector<double>{0, 2});  // clipped to the plot area
  CHECK(fixed.ranges().first == std::pair{0.0, 1.0});
  CHECK(fixed.ranges().second == std::pair{-1.0, 1.0});
  CHECK(xml_problem(fixed.str()) == "");
  CHECK(fixed.str().find("clip-path=\"url(#plot-area)\"") != std::string::npos);

  SvgPlot reference({});
  reference.scatter(std::vector<double>{0, 1}, std::vector<double>{0, 1}).vertical_line(3).horizontal_line(-2);
  CHECK(reference.ranges().first.second >= 3);
  CHECK(reference.ranges().second.first <= -2);
}

TEST_CASE("svg: data spanning nearly the whole double range gets finite ticks and coordinates", "[io][svg]") {
  // hi − lo overflows to +inf for bounds near ±1.7e308; the ticks and the pixel mapping must not.
  constexpr double largest = std::numeric_limits<double>::max();
  const auto wide = cairn::io::nice_ticks(-1.7e308, 1.7e308);  // 3.4e308 / 6 = 5.7e307 -> 5e307
  CHECK(wide.step == 5e307);
  REQUIRE(wide.values.size() == 7);  // ±2e308 would be infinite: the ticks stop at ±1.5e308
  CHECK(wide.values.front() == -1.5e308);
  CHECK(wide.values.back() == 1.5e308);
  CHECK(cairn::io::detail::tick_label(wide.values.back(), wide) == "1.5e308");
  CHECK(cairn::io::nice_ticks(-largest, largest, 1).step == 1e308);  // the largest finite 1-2-5 step
  CHECK(cairn::io::nice_step(largest, 1) == 1e308);
  const auto top = cairn::io::nice_ticks(largest, largest);  // widened below the largest double only
  CHECK(top.values.front() <= largest * 0.9);
  for (const double v : top.values) CHECK(std::isfinite(v));

  const std::vector<std::vector<double> > spans{
      {-1.7e308, 1.7e308}, {-largest, largest}, {0, largest}, {largest, largest}, {-largest, -1e308}};
  for (const bool equal_aspect : {false, true}) {
    for (const auto& data : spans) {
      INFO("data [" << data.front() << ", " << data.back() << "], equal aspect " << equal_aspect);
      SvgPlot plot({.equal_aspect = equal_aspect});
      plot.scatter(data, data).line(data, std::vector<double>(data.size(), 0.0));
      const std::string svg = plot.str();
      CHECK(xml_problem(svg) == "");
      CHECK(svg.find("nan") == std::string::npos);
      CHECK(svg.find("inf") == std::string::npos);
      const auto [xr, yr] = plot.ranges();
      CHECK(xr.first <= data.front());  // the axis still covers the data
      CHECK(xr.second >= data.back());
      CHECK(std::isfinite(xr.first));
      CHECK(std::isfinite(xr.second));
    }
  }
  // The two points land in the plot area's corners.
  SvgPlot corners({});
  corners.scatter(std::vector<double>{-1.7e308, 1.7e308}, std::vector<double>{-1.7e308, 1.7e308});
  const std::string svg = corners.str();
  CHECK(svg.find("<circle cx=\"616.00\" cy=\"24.00\"") != std::string::npos);  // right = 640 − 24, top = 24
}

TEST_CASE("svg: an interval one rounding step wide is widened, not split into 10^16 ticks", "[io][svg]") {
  // [1, 1 + 2^-52]: a 1-2-5 step of its width would need ~10^16 ticks (and k += 1 stalls past 2^53).
  const auto t = cairn::io::nice_ticks(1.0, 1.0 + 0x1p-52);
  CHECK(t.values.size() <= 14);
  CHECK(t.values.front() <= 1.0);
  CHECK(t.values.back() >= 1.0 + 0x1p-52);
  CHECK(t.step == Approx(0.02));  // as for lo == hi: [0.9, 1.1] in 10 steps
}

TEST_CASE("svg: equal aspect gives both axes the same scale", "[io][svg]") {
  SvgPlot plot({.width = 800, .height = 400, .equal_aspect = true});
  plot.scatter(std::vector<double>{0, 1}, std::vector<double>{0, 1});
  const auto [xr, yr] = plot.ranges();
  const std::string svg = plot.str();
  // Plot area from the clip rectangle.
  const auto attribute = [&](const std::string& name) {
    const std::size_t clip = svg.find("<clipPath");
    const std::size_t at = svg.find(" " + name + "=\"", clip) + name.size() + 3;
    return std::stod(svg.substr(at, svg.find('"', at) - at));
  };
  const double px_per_x = attribute("width") / (xr.second - xr.first);
  const double px_per_y = attribute("height") / (yr.second - yr.first);
  CHECK(px_per_x == Approx(px_per_y).epsilon(1e-3));  // pixel values are written with 2 decimals
  CHECK(xr.first <= 0);
  CHECK(xr.second >= 1);
  CHECK(yr.first <= 0);
  CHECK(yr.second >= 1);
}

TEST_CASE("svg: groups get one colour each and a capped legend", "[io][svg]") {
  std::vector<double> x, y;
  std::vector<std::size_t> group;
  for (std::size_t g = 0; g < 15; ++g) {
    for (int k = 0; k < 3; ++k) {
      x.push_back(static_cast<double>(g));
      y.push_back(k);
      group.push_back(g);
    }
  }
  SvgPlot plot({.title = "clusters"});
  plot.scatter_groups(x, y, group, "cluster ");
  const std::string svg = plot.str();
  CHECK(xml_problem(svg) == "");
  for (std::size_t g = 0; g < 12; ++g)
    CHECK(svg.find(">cluster " + std::to_string(g) + "</text>") != std::string::npos);
  CHECK(svg.find(">cluster 12</text>") == std::string::npos);
  CHECK(svg.find(">... 3 more</text>") != std::string::npos);
  // Groups 0 and 8 share a colour but not a shape: group 8 is drawn as squares.
  CHECK(count(svg, "fill=\"#0072B2\"") >= 3 + 3 + 2);  // points of groups 0 and 8, plus their legend samples
  CHECK(count(svg, "<rect x=") >= 3);

  SvgPlot no_legend({.legend = false});
  no_legend.scatter_groups(x, y, group);
  CHECK(no_legend.str().find("class=\"legend\"") == std::string::npos);
}

TEST_CASE("svg: tree edges as segments", "[io][svg]") {
  const std::vector<double> x0{0, 1}, y0{0, 1}, x1{1, 2}, y1{1, 0};
  SvgPlot plot({});
  plot.segments(x0, y0, x1, y1, {.label = "edges"});
  const std::string svg = plot.str();
  CHECK(xml_problem(svg) == "");
  const std::size_t d = svg.find(" d=\"");
  REQUIRE(d != std::string::npos);
  const std::string path = svg.substr(d + 4, svg.find('"', d + 4) - d - 4);
  CHECK(count(path, "M") == 2);  // one move-to per edge
  CHECK(count(path, "L") == 2);
  CHECK(svg.find(">edges</text>") != std::string::npos);
}

TEST_CASE("svg: bad data and options are rejected", "[io][svg]") {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  SvgPlot plot({});
  const std::vector<double> ok{0, 1}, with_nan{0, nan}, with_inf{inf, 1}, one{0};
  CHECK_THROWS_AS(plot.line(ok, with_nan), cairn::invalid_input);
  CHECK_THROWS_AS(plot.scatter(with_inf, ok), cairn::invalid_input);
  CHECK_THROWS_AS(plot.line(ok, one), cairn::invalid_input);
  CHECK_THROWS_AS(plot.line(std::vector<double>{}, std::vector<double>{}), cairn::invalid_input);
  CHECK_THROWS_AS(plot.segments(ok, ok, ok, with_nan), cairn::invalid_input);
  CHECK_THROWS_AS(plot.segments(ok, ok, one, ok), cairn::invalid_input);
  CHECK_THROWS_AS(plot.marker(nan, 0, "m"), cairn::invalid_input);
  CHECK_THROWS_AS(plot.vertical_line(inf), cairn::invalid_input);
  CHECK_THROWS_AS(plot.horizontal_line(nan), cairn::invalid_input);
  CHECK_THROWS_AS(plot.scatter_groups(ok, ok, std::vector<std::size_t>{0}), cairn::invalid_input);
  CHECK_THROWS_WITH(plot.line(ok, with_nan), "cairn::io::SvgPlot::line: y[1] = nan: must be finite");

  CHECK_THROWS_AS(SvgPlot({.width = nan}), cairn::invalid_input);
  CHECK_THROWS_AS(SvgPlot({.height = 10}), cairn::invalid_input);
  CHECK_THROWS_AS(SvgPlot({.x_range = std::pair{1.0, 1.0}}), cairn::invalid_input);
  CHECK_THROWS_AS(SvgPlot({.y_range = std::pair{0.0, inf}}), cairn::invalid_input);

  // Nothing was added by the rejected calls: an empty plot still renders, with default axes.
  CHECK(xml_problem(plot.str()) == "");
  CHECK_THROWS_AS(plot.write("/nonexistent-dir/x.svg"), cairn::invalid_input);
}

namespace {

/// A numeric attribute of the first element after `marker` in `svg`.
double attribute_after(const std::string& svg, const std::string& marker, const std::string& name) {
  const std::size_t from = svg.find(marker);
  REQUIRE(from != std::string::npos);
  const std::size_t at = svg.find(" " + name + "=\"", from) + name.size() + 3;
  return std::stod(svg.substr(at, svg.find('"', at) - at));
}

}  // namespace

TEST_CASE("svg: the legend goes where it hides the least data", "[io][svg]") {
  // A good ROC curve (0,0)-(0.05,0.93)-(1,0.97) runs through both top corners; bottom-right is the first free one.
  SvgPlot roc({.x_range = std::pair{0.0, 1.0}, .y_range = std::pair{0.0, 1.0}});
  roc.line(std::vector<double>{0, 0.05, 1}, std::vector<double>{0, 0.93, 0.97}, {.label = "curve"});
  const std::string svg = roc.str();
  const double plot_left = attribute_after(svg, "<clipPath", "x"), plot_top = attribute_after(svg, "<clipPath", "y");
  const double plot_right = plot_left + attribute_after(svg, "<clipPath", "width");
  const double plot_bottom = plot_top + attribute_after(svg, "<clipPath", "height");
  const double lx = attribute_after(svg, "class=\"legend\"", "x"), ly = attribute_after(svg, "class=\"legend\"", "y");
  CHECK(lx > (plot_left + plot_right) / 2);
  CHECK(ly > (plot_top + plot_bottom) / 2);
  CHECK(lx + attribute_after(svg, "class=\"legend\"", "width") <= plot_right);

  // Points everywhere: no corner is free, so the legend moves out to the right of the plot.
  cairn::Rng rng(5);
  std::vector<double> x, y;
  for (int i = 0; i < 2000; ++i) {
    x.push_back(cairn::uniform01(rng));
    y.push_back(cairn::uniform01(rng));
  }
  SvgPlot crowded({});
  crowded.scatter(x, y, {.label = "uniform"});
  const std::string dense = crowded.str();
  CHECK(xml_problem(dense) == "");
  const double right = attribute_after(dense, "<clipPath", "x") + attribute_after(dense, "<clipPath", "width");
  CHECK(attribute_after(dense, "class=\"legend\"", "x") > right);
  CHECK(attribute_after(dense, "class=\"legend\"", "x") + attribute_after(dense, "class=\"legend\"", "width") <= 640);

  // A fixed position is honoured.
  SvgPlot fixed({.legend_position = cairn::io::LegendPosition::top_left});
  fixed.scatter(x, y, {.label = "uniform"});
  const std::string top_left = fixed.str();
  CHECK(attribute_after(top_left, "class=\"legend\"", "x") < attribute_after(top_left, "<clipPath", "x") + 20);
  CHECK(attribute_after(top_left, "class=\"legend\"", "y") < attribute_after(top_left, "<clipPath", "y") + 20);
}

TEST_CASE("svg: a logarithmic y axis has decade ticks and places values by their logarithm", "[io][svg]") {
  SvgPlot plot({.y_log = true});
  plot.line(std::vector<double>{0, 1, 2, 3}, std::vector<double>{0.002, 0.05, 3.0, 0.4}, {.label = "surprise"});
  plot.marker(2, 3.0, "landmark");
  plot.horizontal_line(0.1);
  const std::string svg = plot.str();
  CHECK(xml_problem(svg) == "");
  // The data span 10^-2.7 … 10^0.48: the axis runs over whole decades 10^-3 … 10^1.
  const auto [x_range, y_range] = plot.ranges();
  CHECK(y_range.first == -3.0);
  CHECK(y_range.second == 1.0);
  for (const char* label : {">0.001<", ">0.01<", ">0.1<", ">1<", ">10<"}) CHECK(svg.find(label) != std::string::npos);
  // Equal ratios are equal distances: the horizontal line at 0.1 sits half-way between 10 (the top) and 0.001.
  const double top = attribute_after(svg, "<clipPath", "y"), height = attribute_after(svg, "<clipPath", "height");
  const std::size_t at = svg.find("<line", svg.find("class=\"data\""));
  const double y1 = attribute_after(svg.substr(at), "<line", "y1");
  CHECK(y1 == Approx(top + 0.5 * height).margin(0.02));
  CHECK(invalid_input_message([] {
          SvgPlot bad({.y_log = true});
          bad.line(std::vector<double>{0, 1}, std::vector<double>{1, 0});
        }) == "cairn::io::SvgPlot: y[1] = 0: must be > 0 on a logarithmic y axis");
  CHECK(cairn::io::detail::log_tick_label(-5) == "1e-5");
  CHECK(cairn::io::detail::log_tick_label(3) == "1000");
}
