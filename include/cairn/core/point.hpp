// Single points: the traits that say what a point's coordinates are, adaptors for std::array, Eigen vectors,
// std::vector and user structs (by specialisation, by a one-line registration macro, or by ADL functions).
#pragma once

#include <array>
#include <concepts>
#include <cstddef>  // offsetof, used by CAIRN_REGISTER_PACKED_POINT
#include <limits>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace cairn {

/// Dimension value for point types whose dimension is only known at run time.
inline constexpr std::size_t dynamic_dimension = std::numeric_limits<std::size_t>::max();

/// Customisation point: what a point type's coordinates are.
/// A specialisation provides
///   using scalar = <arithmetic type>;
///   static constexpr std::size_t dimension = D;          // or cairn::dynamic_dimension, plus
///   static std::size_t size(const P&);                    //   (only for dynamic_dimension)
///   static scalar get(const P&, std::size_t k);           // coordinate k
/// and optionally
///   static const scalar* data(const P&);                  // coordinates contiguous in memory
///   static constexpr bool packed = true;                  // the object *is* its `dimension` coordinates,
///                                                         //   so an array of P is an n x d row-major block
template <class P>
struct point_traits {};

namespace detail {
template <class T>
concept arithmetic = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
}  // namespace detail

// ---- the concept, in small named parts -------------------------------------------------------------

/// point_traits<P> names an arithmetic scalar type.
template <class P>
concept HasPointScalar = requires {
  typename point_traits<std::remove_cvref_t<P>>::scalar;
}
&&detail::arithmetic<typename point_traits<std::remove_cvref_t<P>>::scalar>;

/// point_traits<P> gives coordinate k.
template <class P>
concept HasPointCoordinates = requires(const P& p, std::size_t k) {
  { point_traits<std::remove_cvref_t<P>>::get(p, k) } -> std::convertible_to<double>;
};

/// point_traits<P> says the dimension (at compile time, or at run time through size()).
template <class P>
concept HasPointDimension = requires {
  { point_traits<std::remove_cvref_t<P>>::dimension } -> std::convertible_to<std::size_t>;
}
&&(point_traits<std::remove_cvref_t<P>>::dimension != dynamic_dimension || requires(const P& p) {
  { point_traits<std::remove_cvref_t<P>>::size(p) } -> std::convertible_to<std::size_t>;
});

/// A type with coordinates: cairn::dimension(p) and cairn::coordinate(p, k) work for it.
template <class P>
concept Point = HasPointScalar<P> && HasPointCoordinates<P> && HasPointDimension<P>;

/// A point whose coordinates are contiguous in memory (point_traits<P>::data).
template <class P>
concept ContiguousPoint = Point<P> && requires(const P& p) {
  {
    point_traits<std::remove_cvref_t<P>>::data(p)
    } -> std::same_as<const typename point_traits<std::remove_cvref_t<P>>::scalar*>;
};

/// A point whose object representation is exactly its coordinates (arrays of it are row-major blocks).
template <class P>
concept PackedPoint =
    ContiguousPoint<P> && point_traits<std::remove_cvref_t<P>>::dimension != dynamic_dimension&& requires {
  requires point_traits<std::remove_cvref_t<P>>::packed;
}
&&(sizeof(std::remove_cvref_t<P>) ==
   point_traits<std::remove_cvref_t<P>>::dimension * sizeof(typename point_traits<std::remove_cvref_t<P>>::scalar));

template <Point P>
using point_scalar_t = typename point_traits<std::remove_cvref_t<P>>::scalar;

/// Compile-time dimension of P, or dynamic_dimension.
template <Point P>
inline constexpr std::size_t static_dimension_v = point_traits<std::remove_cvref_t<P>>::dimension;

/// Number of coordinates of p.
template <Point P>
constexpr std::size_t dimension(const P& p) {
  using traits = point_traits<std::remove_cvref_t<P>>;
  if constexpr (traits::dimension == dynamic_dimension) {
    return static_cast<std::size_t>(traits::size(p));
  } else {
    (void)p;
    return traits::dimension;
  }
}

/// Coordinate k of p.
template <Point P>
constexpr point_scalar_t<P> coordinate(const P& p, std::size_t k) {
  return point_traits<std::remove_cvref_t<P>>::get(p, k);
}

// ---- adaptors for common types -------------------------------------------------------------------

template <detail::arithmetic T, std::size_t D>
struct point_traits<std::array<T, D>> {
  using scalar = T;
  static constexpr std::size_t dimension = D;
  static constexpr bool packed = true;
  static constexpr T get(const std::array<T, D>& p, std::size_t k) { return p[k]; }
  static constexpr const T* data(const std::array<T, D>& p) { return p.data(); }
};

template <detail::arithmetic T, class Allocator>
struct point_traits<std::vector<T, Allocator>> {
  using scalar = T;
  static constexpr std::size_t dimension = dynamic_dimension;
  static std::size_t size(const std::vector<T, Allocator>& p) { return p.size(); }
  static T get(const std::vector<T, Allocator>& p, std::size_t k) { return p[k]; }
  static const T* data(const std::vector<T, Allocator>& p) { return p.data(); }
};

/// Eigen column or row vectors, fixed or dynamic size.
template <detail::arithmetic T, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
requires(Rows == 1 || Cols == 1) struct point_traits<Eigen::Matrix<T, Rows, Cols, Options, MaxRows, MaxCols>> {
  using type = Eigen::Matrix<T, Rows, Cols, Options, MaxRows, MaxCols>;
  using scalar = T;
  static constexpr bool fixed = Rows != Eigen::Dynamic && Cols != Eigen::Dynamic;
  static constexpr std::size_t dimension = fixed ? static_cast<std::size_t>(Rows * Cols) : dynamic_dimension;
  static constexpr bool packed = fixed;
  static std::size_t size(const type& p) { return static_cast<std::size_t>(p.size()); }
  static T get(const type& p, std::size_t k) { return p.coeff(static_cast<Eigen::Index>(k)); }
  static const T* data(const type& p) { return p.data(); }
};

/// A view of one point inside a strided block of coordinates (a row of a matrix, say).
template <detail::arithmetic T>
struct PointRef {
  const T* data = nullptr;
  std::ptrdiff_t stride = 1;  // distance between consecutive coordinates, in elements
  std::size_t size = 0;
  constexpr T operator[](std::size_t k) const { return data[static_cast<std::ptrdiff_t>(k) * stride]; }
};

template <detail::arithmetic T>
struct point_traits<PointRef<T>> {
  using scalar = T;
  static constexpr std::size_t dimension = dynamic_dimension;
  static constexpr std::size_t size(const PointRef<T>& p) { return p.size; }
  static constexpr T get(const PointRef<T>& p, std::size_t k) { return p[k]; }
};

/// Types that declare, next to themselves (found by ADL), `cairn_dimension(const P&)` and
/// `cairn_coordinate(const P&, std::size_t)` are points without a traits specialisation.
template <class P>
requires requires(const P& p, std::size_t k) {
  { cairn_dimension(p) } -> std::convertible_to<std::size_t>;
  { cairn_coordinate(p, k) } -> detail::arithmetic;
}
struct point_traits<P> {
  using scalar = std::remove_cvref_t<decltype(cairn_coordinate(std::declval<const P&>(), std::size_t{}))>;
  static constexpr std::size_t dimension = dynamic_dimension;
  static std::size_t size(const P& p) { return static_cast<std::size_t>(cairn_dimension(p)); }
  static scalar get(const P& p, std::size_t k) { return cairn_coordinate(p, k); }
};

}  // namespace cairn

// ---- registration macros -------------------------------------------------------------------------

#define CAIRN_DETAIL_FE_1(M, T, x) M(T, x)
#define CAIRN_DETAIL_FE_2(M, T, x, ...) M(T, x), CAIRN_DETAIL_FE_1(M, T, __VA_ARGS__)
#define CAIRN_DETAIL_FE_3(M, T, x, ...) M(T, x), CAIRN_DETAIL_FE_2(M, T, __VA_ARGS__)
#define CAIRN_DETAIL_FE_4(M, T, x, ...) M(T, x), CAIRN_DETAIL_FE_3(M, T, __VA_ARGS__)
#define CAIRN_DETAIL_FE_5(M, T, x, ...) M(T, x), CAIRN_DETAIL_FE_4(M, T, __VA_ARGS__)
#define CAIRN_DETAIL_FE_6(M, T, x, ...) M(T, x), CAIRN_DETAIL_FE_5(M, T, __VA_ARGS__)
#define CAIRN_DETAIL_FE_7(M, T, x, ...) M(T, x), CAIRN_DETAIL_FE_6(M, T, __VA_ARGS__)
#define CAIRN_DETAIL_FE_8(M, T, x, ...) M(T, x), CAIRN_DETAIL_FE_7(M, T, __VA_ARGS__)
#define CAIRN_DETAIL_FE_PICK(_1, _2, _3, _4, _5, _6, _7, _8, NAME, ...) NAME
#define CAIRN_DETAIL_FOR_EACH(M, T, ...)                                                                        \
  CAIRN_DETAIL_FE_PICK(__VA_ARGS__, CAIRN_DETAIL_FE_8, CAIRN_DETAIL_FE_7, CAIRN_DETAIL_FE_6, CAIRN_DETAIL_FE_5, \
                       CAIRN_DETAIL_FE_4, CAIRN_DETAIL_FE_3, CAIRN_DETAIL_FE_2, CAIRN_DETAIL_FE_1, unused)      \
  (M, T, __VA_ARGS__)
#define CAIRN_DETAIL_MEMBER_POINTER(T, field) &T::field
#define CAIRN_DETAIL_MEMBER_OFFSET(T, field) offsetof(T, field)

namespace cairn::detail {
/// True when offsets[k] == k · size for every k: members laid out one after another without padding.
template <std::size_t N>
consteval bool offsets_contiguous(const std::size_t (&offsets)[N], std::size_t size) {
  for (std::size_t k = 0; k < N; ++k) {
    if (offsets[k] != k * size) return false;
  }
  return true;
}
}  // namespace cairn::detail

// The traits members shared by CAIRN_REGISTER_POINT and CAIRN_REGISTER_PACKED_POINT: coordinates read member by
// member through member pointers.
#define CAIRN_DETAIL_MEMBER_COORDINATES(Type, Scalar, ...)                                                            \
  using scalar = Scalar;                                                                                              \
  static constexpr Scalar Type::*members[] = {CAIRN_DETAIL_FOR_EACH(CAIRN_DETAIL_MEMBER_POINTER, Type, __VA_ARGS__)}; \
  static constexpr std::size_t dimension = sizeof(members) / sizeof(members[0]);                                      \
  static constexpr Scalar get(const Type& p, std::size_t k) { return p.*members[k]; }

/// Registers a struct whose coordinates are named scalar members (1 to 8 of them), in order:
///   struct Landmark { float x, y, z; int id; };
///   CAIRN_REGISTER_POINT(Landmark, float, x, y, z)
/// Use at global namespace scope. The coordinates are read member by member, so algorithms take their generic
/// path on such points; when the struct is nothing but its coordinates, CAIRN_REGISTER_PACKED_POINT gives the
/// same point with strided storage (the fast kernels).
#define CAIRN_REGISTER_POINT(Type, Scalar, ...)                \
  template <>                                                  \
  struct cairn::point_traits<Type> {                           \
    CAIRN_DETAIL_MEMBER_COORDINATES(Type, Scalar, __VA_ARGS__) \
  };

/// Registers a struct whose coordinates are one array member (C array or std::array):
///   struct Descriptor { std::array<float, 64> values; float angle; };
///   CAIRN_REGISTER_POINT_ARRAY(Descriptor, values)
/// Use at global namespace scope. The point is contiguous (point_traits::data); when the array is the struct's
/// only content (standard-layout, sizeof(Type) == sizeof(member)) it is also packed, so contiguous ranges of it
/// take the fast kernels. With other members, as Descriptor's angle, it takes the generic path.
#define CAIRN_REGISTER_POINT_ARRAY(Type, member)                                                          \
  template <>                                                                                             \
  struct cairn::point_traits<Type> {                                                                      \
    using scalar = std::remove_cvref_t<decltype(std::declval<const Type&>().member[0])>;                  \
    static constexpr std::size_t dimension = sizeof(std::declval<const Type&>().member) / sizeof(scalar); \
    static constexpr bool packed =                                                                        \
        std::is_standard_layout_v<Type> && sizeof(Type) == sizeof(std::declval<const Type&>().member);    \
    static constexpr scalar get(const Type& p, std::size_t k) { return p.member[k]; }                     \
    static constexpr const scalar* data(const Type& p) { return &p.member[0]; }                           \
  };

/// Registers a struct that is nothing but its coordinates — 1 to 8 members of one scalar type, declared in this
/// order, with no other data members — as a packed point:
///   struct Vec3 { float x, y, z; };
///   CAIRN_REGISTER_PACKED_POINT(Vec3, float, x, y, z)
/// The point is the same as with CAIRN_REGISTER_POINT, and also a cairn::PackedPoint: a contiguous range of it
/// (std::vector<Vec3>, std::span<const Vec3>, a C array) is strided storage, an n × d row-major block, so algorithms
/// take their fast kernels on it (cairn::DensityTreeFastPath holds for float and double coordinates). Checked at
/// compile time, each with its own static_assert: the type is standard-layout, member k sits at offset
/// k · sizeof(Scalar) (so the list names every member, in declaration order, with no padding), and
/// sizeof(Type) is exactly dimension · sizeof(Scalar) (no other members, no tail padding).
/// Use at global namespace scope.
#define CAIRN_REGISTER_PACKED_POINT(Type, Scalar, ...)                                                               \
  template <>                                                                                                        \
  struct cairn::point_traits<Type> {                                                                                 \
    CAIRN_DETAIL_MEMBER_COORDINATES(Type, Scalar, __VA_ARGS__)                                                       \
    static constexpr bool packed = true;                                                                             \
    static_assert(std::is_standard_layout_v<Type>,                                                                   \
                  "CAIRN_REGISTER_PACKED_POINT: the type must be standard-layout (no virtual functions or virtual "  \
                  "bases, every data member with the same access)");                                                 \
    static constexpr std::size_t offsets[] = {CAIRN_DETAIL_FOR_EACH(CAIRN_DETAIL_MEMBER_OFFSET, Type, __VA_ARGS__)}; \
    static_assert(::cairn::detail::offsets_contiguous(offsets, sizeof(Scalar)),                                      \
                  "CAIRN_REGISTER_PACKED_POINT: the members must be listed in declaration order and be contiguous "  \
                  "(member k at offset k * sizeof(Scalar)); for other layouts use CAIRN_REGISTER_POINT");            \
    static_assert(sizeof(Type) == dimension * sizeof(Scalar),                                                        \
                  "CAIRN_REGISTER_PACKED_POINT: the type must hold nothing but the listed coordinates "              \
                  "(sizeof(Type) == number of members * sizeof(Scalar)); for a type with other members use "         \
                  "CAIRN_REGISTER_POINT");                                                                           \
    static constexpr const Scalar* data(const Type& p) { return &(p.*members[0]); }                                  \
  };
