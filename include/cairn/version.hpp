// cairn's version, for programs that report it.
#pragma once

#define CAIRN_VERSION_MAJOR 0
#define CAIRN_VERSION_MINOR 1
#define CAIRN_VERSION_PATCH 0
#define CAIRN_VERSION_STRING "0.1.0"

namespace cairn {
inline constexpr const char* version = CAIRN_VERSION_STRING;
}  // namespace cairn
