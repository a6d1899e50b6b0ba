// Shared by the tests/threads suite: the thread counts every parallel function is run with, and a helper that
// runs a computation once per count and compares each result with the one-thread result.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/random.hpp"
#include "support/catch.hpp"

namespace threads_test {

/// The thread counts every parallel function is checked at: one thread, the machine's two, an odd count and more
/// threads than blocks of work at times. The suite sets CAIRN_MAX_THREADS=8 before main (pool_test.cpp), so 3 and 7 are
/// real on any machine.
inline constexpr std::array<int, 4> counts{1, 2, 3, 7};

/// reference = run(1); then for 2, 3 and 7 threads, same(reference, run(t)) (which CHECKs equality).
template <class Run, class Same>
void for_each_count(const Run& run, const Same& same) {
  const auto reference = run(1);
  for (const int t : counts) {
    if (t == 1) continue;
    INFO(t << " threads");
    same(reference, run(t));
  }
}

/// n × d standard normal points around `clusters` centres spread over [0, spread)^d, seeded.
inline Eigen::MatrixXd blobs(std::uint64_t seed, Eigen::Index n, Eigen::Index d, Eigen::Index clusters,
                             double spread = 20.0) {
  cairn::Rng rng(seed);
  Eigen::MatrixXd centres(clusters, d);
  for (Eigen::Index c = 0; c < clusters; ++c)
    for (Eigen::Index k = 0; k < d; ++k) centres(c, k) = cairn::uniform01(rng) * spread;
  Eigen::MatrixXd x(n, d);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < d; ++k) x(i, k) = centres(i % clusters, k) + cairn::standard_normal(rng);
  return x;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a == b;
}

template <class A, class B>
bool same_matrix(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

}  // namespace threads_test
