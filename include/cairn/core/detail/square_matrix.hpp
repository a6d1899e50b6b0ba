// Storage for a full symmetric n × n distance matrix, row-major with rows padded to a multiple of 8 doubles (64
// bytes), allocated without touching it and advised to use transparent huge pages: the nearest-neighbour chain
// reads its rows contiguously and writes a column per merge, which with 4 KiB pages is a TLB miss per entry.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>

#include "cairn/core/detail/huge_pages.hpp"

namespace cairn::detail {

class SquareMatrix {
 public:
  static constexpr std::size_t alignment = 64;
  SquareMatrix() = default;
  /// Room for n × n entries, uninitialised; row i starts at data() + i·stride(), 64-byte aligned.
  explicit SquareMatrix(std::size_t n)
      : points_(n),
        stride_((n + 7) / 8 * 8),
        data_(static_cast<double*>(
            ::operator new[](std::max<std::size_t>(stride_* n, 1) * sizeof(double), std::align_val_t{alignment}))) {
    advise_huge_pages(data_.get(), stride_ * n * sizeof(double));
  }
  [[nodiscard]] std::size_t points() const noexcept { return points_; }
  [[nodiscard]] std::size_t stride() const noexcept { return stride_; }
  [[nodiscard]] double* row(std::size_t i) noexcept { return data_.get() + i * stride_; }
  [[nodiscard]] const double* row(std::size_t i) const noexcept { return data_.get() + i * stride_; }
  double& operator()(std::size_t i, std::size_t j) noexcept { return data_[i * stride_ + j]; }
  const double& operator()(std::size_t i, std::size_t j) const noexcept { return data_[i * stride_ + j]; }

 private:
  struct Free {
    void operator()(double* p) const noexcept { ::operator delete[](p, std::align_val_t{alignment}); }
  };
  std::size_t points_ = 0;
  std::size_t stride_ = 0;
  std::unique_ptr<double[], Free> data_;
};

}  // namespace cairn::detail
