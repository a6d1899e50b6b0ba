// The shared error helpers, visible inside cairn::io (whose own detail namespace would otherwise hide cairn::detail).
#pragma once

#include "cairn/core/error.hpp"

namespace cairn::io::detail {
using cairn::detail::format_value;
using cairn::detail::require;
using cairn::detail::require_all_finite;
using cairn::detail::require_finite;
using cairn::detail::require_non_empty;
using cairn::detail::require_same_size;
using cairn::detail::throw_invalid;
}  // namespace cairn::io::detail
