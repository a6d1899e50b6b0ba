// Fuzz target: the tool's parameter-JSON reader (examples/cli/density_mst_json.hpp), on the bytes as a file given
// to `cairn cluster --params`. Property: cairn::invalid_input or parameters that validate() accepts and that
// survive density_mst_parameters_to_json, dump and a second read unchanged.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "density_mst_json.hpp"
#include "fuzz_support.hpp"

namespace {

bool same(const cairn::DensityMstParameters& a, const cairn::DensityMstParameters& b) {
  return a.C1 == b.C1 && a.K1 == b.K1 && a.L1 == b.L1 && a.C2 == b.C2 && a.K2 == b.K2 && a.L2 == b.L2 &&
         a.min_members == b.min_members && a.passes == b.passes && a.density == b.density;
}

const std::string& scratch_file() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("cairn_fuzz_params_" + std::to_string(::getpid()) + ".json")).string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string& path = scratch_file();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  cairn::DensityMstParameters p;
  const bool read = cairn_fuzz::documented([&] { p = cairn::cli::read_density_mst_parameters(path); });
  std::remove(path.c_str());
  if (!read) return 0;
  if (!cairn_fuzz::documented([&] { cairn::validate(p); })) cairn_fuzz::fail("read parameters fail validate()");
  const std::string text = cairn::cli::density_mst_parameters_to_json(p).dump(2);
  cairn::DensityMstParameters again;
  try {
    again = cairn::cli::density_mst_parameters_from_json(nlohmann::json::parse(text), "again");
  } catch (const std::exception& e) {
    cairn_fuzz::fail("the written parameters do not read back", e.what());
  }
  cairn_fuzz::check(same(p, again), "parameters changed in a write and read", text);
  return 0;
}
