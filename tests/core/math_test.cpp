// Shared mathematics in core/math: special functions, sample quantiles, reproducible and compensated sums, and
// the standard normal distribution. Reference values are from mpmath 1.3 at 40 significant digits (digamma,
// psi(1, x), loggamma, ncdf; the normal quantile by findroot on log ncdf), from closed forms (ψ(1) = −γ, …), from
// hand-computed R type-7 quantiles, and from exact integer arithmetic for the sums.
#include <cairn/core.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <list>
#include <numbers>
#include <vector>

#include "cairn/core/detail/int128.hpp"
#include "support/catch.hpp"

namespace {

double relative_error(double value, double reference) { return std::fabs(value - reference) / std::fabs(reference); }

struct SpecialReference {
  double x, digamma, trigamma, log_gamma;
};
// mpmath: digamma(x), psi(1, x), loggamma(x).
constexpr std::array<SpecialReference, 15> special_reference{{
    {1e-8, -100000000.57721564845, 10000000000000001.645, 18.420680738180208905},
    {0.001, -1000.5755719318103005, 1000001.642533195869, 6.9071788853838536825},
    {0.1, -10.423754940411076795, 101.43329915079275882, 2.2527126517342059599},
    {0.5, -1.9635100260214234794, 4.9348022005446793094, 0.57236494292470008707},
    {1.5, 0.036489973978576520559, 0.93480220054467930942, -0.12078223763524522235},
    {2.5, 0.70315664064524318723, 0.49035775610023486497, 0.28468287047291915963},
    {3, 0.92278433509846713939, 0.39493406684822643647, 0.69314718055994530942},
    {7.25, 1.9104535268837360284, 0.14787923315893216965, 7.0521854507385394449},
    {11.999, 2.4425747743291192008, 0.086909420732240828465, 17.499865227646104385},
    {12, 2.4426616799758120167, 0.08690187287176839075, 17.502307845873885839},
    {12.5, 2.4851956512749120482, 0.083285224601578370444, 18.734347511936445702},
    {30, 3.3844381326855248766, 0.033895060357739944214, 71.25703896716800901},
    {100, 4.6001618527380874002, 0.010050166663333571395, 359.13420536957539878},
    {1e4, 9.2102903711428494036, 0.00010000500016666666633, 82099.717496442377273},
    {1e8, 18.420680738952365464, 1.0000000050000000167e-8, 1742068066.1038347093},
}};

struct DifferenceReference {
  double alpha;
  std::size_t m;
  double value;
};
// mpmath: digamma(alpha + m) − digamma(alpha).
constexpr std::array<DifferenceReference, 35> difference_reference{{
    {1e-3, 5, 1002.0819108988065427},
    {1e-3, 32, 1004.0256332052080403},
    {1e-3, 33, 1004.0568822286760569},
    {1e-3, 100, 1005.175743834664549},
    {1e-3, 1000000, 1014.3910819907744917},
    {0.3, 5, 5.0729351538249414892},
    {0.3, 32, 6.9620317083983944287},
    {0.3, 33, 6.9929914607203758529},
    {0.3, 34, 7.0230214907504058829},
    {0.3, 1000, 10.410079522862934011},
    {1, 1, 1.0},
    {1, 5, 2.2833333333333333333},
    {1, 32, 4.0584951954365201028},
    {1, 33, 4.0887982257395504058},
    {1, 100, 5.1873775176396202608},
    {1, 1000000, 14.392726722865723631},
    {2.5, 32, 2.8232399223462387682},
    {2.5, 33, 2.8522254295926155798},
    {2.5, 1000, 6.2065966825000583572},
    {11.5, 1, 0.086956521739130434783},
    {11.5, 32, 1.3629835187290178861},
    {11.5, 33, 1.3859720244761443229},
    {11.5, 34, 1.4084439345885038734},
    {11.5, 1000000, 11.4172824283680346},
    {100, 5, 0.049029034147099637258},
    {100, 32, 0.27884740841261547431},
    {100, 33, 0.28642316598837305007},
    {100, 100, 0.69565343048182421525},
    {100, 1000000, 9.2154482002764316961},
    {1e6, 1, 1.0e-6},
    {1e6, 32, 0.00003199950401041575399},
    {1e6, 33, 0.000032999472011439721223},
    {1e6, 34, 0.000033999439012528685287},
    {1e6, 1000, 0.00099950083258419908431},
    {1e6, 1000000, 0.69314743056000780942},
}};

constexpr double euler_gamma = std::numbers::egamma;
constexpr double pi = std::numbers::pi;

}  // namespace

// ---- special functions ---------------------------------------------------------------------------

TEST_CASE("digamma and trigamma at their closed-form values", "[core][math][special]") {
  CHECK(relative_error(cairn::digamma(1.0), -euler_gamma) < 1e-15);
  CHECK(relative_error(cairn::digamma(0.5), -euler_gamma - 2.0 * std::numbers::ln2) < 1e-15);
  CHECK(relative_error(cairn::digamma(2.0), 1.0 - euler_gamma) < 1e-15);
  CHECK(relative_error(cairn::trigamma(1.0), pi * pi / 6.0) < 1e-15);
  CHECK(relative_error(cairn::trigamma(0.5), pi * pi / 2.0) < 1e-15);
  CHECK(relative_error(cairn::trigamma(2.0), pi * pi / 6.0 - 1.0) < 1e-15);
}

TEST_CASE("digamma, trigamma and log_gamma against mpmath", "[core][math][special]") {
  for (const auto& r : special_reference) {
    INFO("x = " << r.x);
    CHECK(relative_error(cairn::digamma(r.x), r.digamma) < 1e-14);
    CHECK(relative_error(cairn::trigamma(r.x), r.trigamma) < 1e-14);
    CHECK(relative_error(cairn::log_gamma(r.x), r.log_gamma) < 1e-14);
  }
  // Near ψ's positive root x₀ = 1.4616321449683623… only the absolute error is small.
  CHECK(std::fabs(cairn::digamma(1.4616321449683623)) < 1e-15);
}

TEST_CASE("log_gamma at integers and half-integers", "[core][math][special]") {
  // Γ(n) = (n − 1)!, Γ(n + 1/2) = (2n)! √π / (4ⁿ n!).
  double factorial = 1.0;  // (n − 1)!
  for (int n = 1; n <= 30; ++n) {
    INFO("n = " << n);
    if (n == 1 || n == 2) {
      CHECK(cairn::log_gamma(static_cast<double>(n)) == 0.0);
    } else {
      CHECK(relative_error(cairn::log_gamma(static_cast<double>(n)), std::log(factorial)) < 1e-14);
    }
    factorial *= n;
  }
  CHECK(relative_error(cairn::log_gamma(0.5), 0.5 * std::log(pi)) < 1e-15);
  CHECK(relative_error(cairn::log_gamma(1.5), std::log(0.5 * std::sqrt(pi))) < 1e-14);
  CHECK(relative_error(cairn::log_gamma(2.5), std::log(0.75 * std::sqrt(pi))) < 1e-14);
  CHECK(relative_error(cairn::log_gamma(10.5), std::log(1133278.3889487856)) < 1e-14);  // Γ(10.5), mpmath
}

TEST_CASE("the recurrences ψ(x + 1) = ψ(x) + 1/x and ψ′(x + 1) = ψ′(x) − 1/x² hold across the range",
          "[core][math][special]") {
  // x spans the recurrence region, the switch to the asymptotic series at 12, and the series itself.
  for (double x = 0.03125; x < 200.0; x *= 1.0905077326652577) {  // 2^(1/8)
    INFO("x = " << x);
    const double psi = cairn::digamma(x);
    const double psi_next = cairn::digamma(x + 1.0);
    const double scale = std::max({std::fabs(psi), std::fabs(psi_next), 1.0 / x});
    CHECK(std::fabs(psi_next - (psi + 1.0 / x)) <= 4e-15 * scale);
    // ψ′(x) − 1/x² cancels for small x, so the error is relative to ψ′(x).
    const double tri = cairn::trigamma(x);
    CHECK(std::fabs(cairn::trigamma(x + 1.0) - (tri - 1.0 / (x * x))) <= 4e-15 * tri);
  }
}

TEST_CASE("digamma_difference: the sum, the asymptotic form, and the switch between them", "[core][math][special]") {
  CHECK(cairn::digamma_difference(0.7, 0) == 0.0);
  CHECK(cairn::digamma_difference(2.0, 3) == 1.0 / 2 + 1.0 / 3 + 1.0 / 4);
  for (const auto& r : difference_reference) {
    INFO("alpha = " << r.alpha << ", m = " << r.m);
    CHECK(relative_error(cairn::digamma_difference(r.alpha, r.m), r.value) < 1e-14);
  }
  // Across the switch from the sum (m ≤ 32) to the asymptotic form: adding the next term to the sum for m = 32
  // gives the value for m = 33, for α over twelve decades.
  constexpr std::size_t m = cairn::digamma_difference_direct_terms;
  for (double alpha = 1e-4; alpha < 1e8; alpha *= 3.7) {
    INFO("alpha = " << alpha);
    const double below = cairn::digamma_difference(alpha, m);
    const double above = cairn::digamma_difference(alpha, m + 1);
    CHECK(relative_error(above, below + 1.0 / (alpha + static_cast<double>(m))) < 1e-13);
    // And it is the digamma difference where that is well conditioned.
    if (alpha > 0.1 && alpha < 50.0) {
      CHECK(relative_error(above, cairn::digamma(alpha + static_cast<double>(m + 1)) - cairn::digamma(alpha)) < 1e-13);
    }
  }
}

TEST_CASE("special functions reject arguments outside x > 0", "[core][math][special]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -1.0, -0.5, nan, -inf}) {
    CHECK_THROWS_AS(cairn::digamma(x), cairn::invalid_input);
    CHECK_THROWS_AS(cairn::trigamma(x), cairn::invalid_input);
    CHECK_THROWS_AS(cairn::log_gamma(x), cairn::invalid_input);
    CHECK_THROWS_AS(cairn::digamma_difference(x, 3), cairn::invalid_input);
  }
  CHECK_THROWS_WITH(cairn::digamma(-2.0), "cairn::digamma: x = -2: must be > 0");
  CHECK_THROWS_AS(cairn::digamma_difference(inf, 3), cairn::invalid_input);
  CHECK(cairn::digamma(inf) == inf);
  CHECK(cairn::trigamma(inf) == 0.0);
  CHECK(cairn::log_gamma(inf) == inf);
}

// ---- quantiles -----------------------------------------------------------------------------------

TEST_CASE("type-7 quantiles match R's quantile() by hand", "[core][math][quantile]") {
  // R: quantile(c(3, 1, 4, 1, 5, 9, 2, 6), c(0, .1, .25, .5, .9, 1)) = 1, 1, 1.75, 3.5, 6.9, 9
  // (sorted 1 1 2 3 4 5 6 9; h = 7p; e.g. p = .9: h = 6.3, 6 + 0.3 · (9 − 6) = 6.9).
  const std::vector<int> data{3, 1, 4, 1, 5, 9, 2, 6};
  const std::vector<double> ps{0.0, 0.1, 0.25, 0.5, 0.9, 1.0};
  const std::vector<double> expected{1.0, 1.0, 1.75, 3.5, 6.9, 9.0};
  std::vector<int> sorted = data;
  std::sort(sorted.begin(), sorted.end());
  const std::vector<double> all = cairn::quantiles(data, ps);
  REQUIRE(all.size() == ps.size());
  for (std::size_t j = 0; j < ps.size(); ++j) {
    INFO("p = " << ps[j]);
    CHECK(cairn::quantile(data, ps[j]) == Approx(expected[j]).epsilon(1e-15));
    CHECK(cairn::quantile_sorted(sorted, ps[j]) == Approx(expected[j]).epsilon(1e-15));
    CHECK(all[j] == Approx(expected[j]).epsilon(1e-15));
  }
  // One value: every quantile is that value. Two: linear between them.
  CHECK(cairn::quantile(std::vector<double>{4.5}, 0.3) == 4.5);
  CHECK(cairn::quantile(std::list<double>{10.0, 0.0}, 0.25) == 2.5);  // forward ranges are accepted
  // The minimum and maximum are exact, infinite ones included.
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(cairn::quantile(std::vector<double>{2.0, -inf, 1.0}, 0.0) == -inf);
  CHECK(cairn::quantile(std::vector<double>{2.0, -inf, 1.0}, 1.0) == 2.0);
}

TEST_CASE("quantile agrees with quantile_sorted on shuffled data", "[core][math][quantile]") {
  std::vector<double> data;
  for (int i = 0; i < 101; ++i) data.push_back(std::sin(0.37 * i) * 10.0);
  std::vector<double> sorted = data;
  std::sort(sorted.begin(), sorted.end());
  for (double p = 0.0; p <= 1.0; p += 0.0625) {
    INFO("p = " << p);
    CHECK(cairn::quantile(data, p) == cairn::quantile_sorted(sorted, p));
  }
}

TEST_CASE("quantiles reject empty data, NaN, unsorted input and p outside [0, 1]", "[core][math][quantile]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> data{1.0, 2.0, 3.0};
  CHECK_THROWS_WITH(cairn::quantile(std::vector<double>{}, 0.5), "cairn::quantile: data: must not be empty");
  CHECK_THROWS_WITH(cairn::quantile(std::vector<double>{1.0, nan}, 0.5),
                    "cairn::quantile: data[1] = nan: must not be NaN");
  CHECK_THROWS_WITH(cairn::quantile(data, 1.5), "cairn::quantile: p = 1.5: must be in [0, 1]");
  CHECK_THROWS_AS(cairn::quantile(data, -0.1), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::quantile(data, nan), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::quantile_sorted(data, nan), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::quantile_sorted(std::vector<double>{}, 0.5), cairn::invalid_input);
  CHECK_THROWS_WITH(cairn::quantile_sorted(std::vector<double>{1.0, 3.0, 2.0}, 0.5),
                    "cairn::quantile_sorted: sorted[2] = 2: is less than the value before it: the data must be in "
                    "ascending order");
  CHECK_THROWS_WITH(cairn::quantiles(data, std::vector<double>{0.5, 2.0}),
                    "cairn::quantiles: ps[1] = 2: must be in [0, 1]");
}

// ---- sums ----------------------------------------------------------------------------------------

namespace {
// Values m·2^e with |m| < 2^30 and e in [−20, 50] are integers in units of 2^−20, so their exact sum is an
// integer below 2^110 for a few thousand terms: exact dyadic-rational arithmetic in 128 bits.
struct ExactSum {
  cairn::detail::int128 units = 0;
  void add(double v) { units += static_cast<cairn::detail::int128>(std::ldexp(v, 20)); }
  [[nodiscard]] double rounded() const { return std::ldexp(static_cast<double>(units), -20); }
};

// An ill-conditioned sum: large terms and their exact negations, interleaved with small terms, in a seeded order.
std::vector<double> cancelling_terms(std::uint64_t seed, ExactSum& exact) {
  cairn::Rng rng(seed);
  std::vector<double> terms;
  for (int i = 0; i < 500; ++i) {
    const double big = std::ldexp(static_cast<double>(cairn::uniform_index(rng, 1u << 30)) + 1.0,
                                  20 + static_cast<int>(cairn::uniform_index(rng, 31)));
    const double small = std::ldexp(static_cast<double>(cairn::uniform_index(rng, 1u << 30)) - (1 << 29), -20);
    terms.push_back(big);
    terms.push_back(small);
    terms.push_back(-big * (1.0 + 0x1p-40));  // not an exact negation: leaves a residual of about big · 2^−40
  }
  cairn::shuffle(terms.begin(), terms.end(), rng);
  for (double t : terms) exact.add(t);
  return terms;
}
}  // namespace

TEST_CASE("compensated_sum is accurate on ill-conditioned sums where the plain sum is not", "[core][math][sum]") {
  CHECK(cairn::compensated_sum(std::vector<double>{1e100, 1.0, -1e100}) == 1.0);
  CHECK(cairn::compensated_sum(std::vector<double>{1.0, 1e100, 1.0, -1e100}) == 2.0);  // Kahan's sum gives 0
  int plain_wrong = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    ExactSum exact;
    const std::vector<double> terms = cancelling_terms(seed, exact);
    const double reference = exact.rounded();
    INFO("seed " << seed << ": exact sum " << reference);
    const double compensated = cairn::compensated_sum(terms);
    // The documented bound ε·|s| + n·ε²·Σ|x_i| (with ε = 2^−53, the unit roundoff), doubled.
    double magnitude = 0.0;
    for (double t : terms) magnitude += std::fabs(t);
    const double u = std::numeric_limits<double>::epsilon() / 2;
    const double bound = u * std::fabs(reference) + static_cast<double>(terms.size()) * u * u * magnitude;
    CHECK(std::fabs(compensated - reference) <= 2.0 * bound);
    double plain = 0.0;
    for (double t : terms) plain += t;
    if (std::fabs(plain - reference) > 1e-6 * std::fabs(reference)) ++plain_wrong;
  }
  CHECK(plain_wrong > 10);  // the inputs are ill-conditioned enough to defeat the plain sum
}

TEST_CASE("compensated_sum: empty, integer, float and non-finite input", "[core][math][sum]") {
  CHECK(cairn::compensated_sum(std::vector<double>{}) == 0.0);
  const auto integers = cairn::compensated_sum(std::list<int>{1, 2, 3});
  STATIC_REQUIRE(std::is_same_v<decltype(integers), const double>);
  CHECK(integers == 6.0);
  STATIC_REQUIRE(std::is_same_v<decltype(cairn::compensated_sum(std::vector<float>{})), float>);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(cairn::compensated_sum(std::vector<double>{1.0, inf, 2.0}) == inf);
  CHECK(std::isnan(cairn::compensated_sum(std::vector<double>{inf, -inf})));
}

TEST_CASE("pairwise_sum: fixed order, and within its error bound where the plain sum is not", "[core][math][sum]") {
  CHECK(cairn::pairwise_sum(std::vector<double>{}) == 0.0);
  // Up to 8 terms it is the left-to-right sum; beyond, the two halves' sums are added.
  const std::vector<double> nine{1e16, 1.0, 1.0, 1.0, 1.0, -1e16, 1.0, 1.0, 1.0};
  double left = 0.0, right = 0.0;
  for (std::size_t i = 0; i < 4; ++i) left += nine[i];
  for (std::size_t i = 4; i < 9; ++i) right += nine[i];
  CHECK(cairn::pairwise_sum(nine) == left + right);
  // 2^20 copies of 0.1f in float: the bound (log₂(n/8) + 8)·ε·Σ|x| is 25 · 2^−24 ≈ 1.5e−6 relative; the plain
  // float sum is off by more than 1e−3.
  const std::vector<float> tenths(1u << 20, 0.1f);
  const double exact = static_cast<double>(0.1f) * static_cast<double>(1u << 20);
  const float pairwise = cairn::pairwise_sum(tenths);
  CHECK(std::fabs(pairwise - exact) <= 1.5e-6 * exact);
  float plain = 0.0f;
  for (float t : tenths) plain += t;
  CHECK(std::fabs(plain - exact) > 1e-3 * exact);
}

// ---- the normal distribution ---------------------------------------------------------------------

TEST_CASE("normal_cdf against mpmath, in both tails", "[core][math][normal]") {
  // Deep in the tail the rounding of x/√2 alone moves erfc by a relative 2(x/√2)²·2^−53 ≈ 1e−13 at x = −30.
  CHECK(relative_error(cairn::normal_cdf(-30.0), 4.9067139271481870595e-198) < 3e-13);
  CHECK(relative_error(cairn::normal_cdf(-10.0), 7.619853024160526066e-24) < 1e-14);
  CHECK(relative_error(cairn::normal_cdf(-1.0), 0.15865525393145705141) < 1e-15);
  CHECK(cairn::normal_cdf(0.0) == 0.5);
  CHECK(relative_error(cairn::normal_cdf(1.5), 0.933192798731141934) < 1e-15);
  CHECK(relative_error(cairn::normal_cdf(8.0), 0.9999999999999993779) < 1e-15);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(cairn::normal_cdf(-inf) == 0.0);
  CHECK(cairn::normal_cdf(inf) == 1.0);
  CHECK(std::isnan(cairn::normal_cdf(std::numeric_limits<double>::quiet_NaN())));
}

TEST_CASE("normal_quantile against mpmath, at 0 and 1, and for invalid p", "[core][math][normal]") {
  CHECK(relative_error(cairn::normal_quantile(1e-300), -37.047096299361199237) < 1e-14);
  CHECK(relative_error(cairn::normal_quantile(1e-100), -21.273453560965324294) < 1e-14);
  CHECK(relative_error(cairn::normal_quantile(1e-20), -9.2623400897984075796) < 1e-14);
  CHECK(relative_error(cairn::normal_quantile(0.025), -1.9599639845400542118) < 1e-14);
  CHECK(relative_error(cairn::normal_quantile(0.3), -0.52440051270804081597) < 1e-14);
  CHECK(relative_error(cairn::normal_quantile(0.999999), 4.7534243088170877657) < 1e-10);  // 1 − p loses digits
  for (double p : {1e-12, 0.01, 0.2, 0.5, 0.7, 0.99}) {
    INFO("p = " << p);
    CHECK(relative_error(cairn::normal_cdf(cairn::normal_quantile(p)), p) < 1e-14);
  }
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(cairn::normal_quantile(0.0) == -inf);
  CHECK(cairn::normal_quantile(1.0) == inf);
  CHECK_THROWS_WITH(cairn::normal_quantile(1.5), "cairn::normal_quantile: p = 1.5: must be in [0, 1]");
  CHECK_THROWS_AS(cairn::normal_quantile(-1e-300), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::normal_quantile(std::numeric_limits<double>::quiet_NaN()), cairn::invalid_input);
}
