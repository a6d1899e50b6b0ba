// The Catch2 main for every cairn test executable (Catch2 v2 single header, or v3 when installed).
#if defined(CAIRN_CATCH_V3)
// Catch2WithMain provides main().
#else
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#endif
