// DensityMstParameters as JSON for the `cairn` tool: `cairn train --output` writes it, `cairn cluster --params`
// reads it. Keys C1 K1 L1 C2 K2 L2 min_members passes density; L1/L2 as a number or the string "inf".
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>

#include <cairn/cluster/density_mst.hpp>
#include <cairn/core/error.hpp>
#include <cairn/io/output_file.hpp>

namespace cairn::cli {

/// The parameters as a JSON object (every key present; an infinite L as the string "inf").
inline nlohmann::json density_mst_parameters_to_json(const DensityMstParameters& p) {
  const auto length = [](double v) -> nlohmann::json {
    if (std::isinf(v) && v > 0) return "inf";
    return v;
  };
  return nlohmann::json{{"C1", p.C1},
                        {"K1", p.K1},
                        {"L1", length(p.L1)},
                        {"C2", p.C2},
                        {"K2", p.K2},
                        {"L2", length(p.L2)},
                        {"min_members", p.min_members},
                        {"passes", p.passes},
                        {"density", to_string(p.density)}};
}

/// Reads parameters from a JSON object. Missing keys keep the values of `base` (default: the library defaults);
/// unknown keys, wrong types ("inf" is the only string a number may be, and only for L1/L2) and values the
/// clusterer rejects throw cairn::invalid_input naming `source` and the key.
inline DensityMstParameters density_mst_parameters_from_json(const nlohmann::json& json, std::string_view source,
                                                             DensityMstParameters base = {}) {
  const std::string where = std::string(source);
  if (!json.is_object()) throw_invalid_input(where, "parameters", "must be a JSON object");
  static constexpr std::string_view keys[] = {"C1", "K1", "L1", "C2", "K2", "L2", "min_members", "passes", "density"};
  for (const auto& item : json.items()) {
    bool known = false;
    for (const auto k : keys) known = known || item.key() == k;
    if (!known) {
      throw_invalid_input(where, "key", "\"" + item.key() + "\"",
                          "is not a parameter (expected C1 K1 L1 C2 K2 L2 min_members passes density)");
    }
  }
  const auto number = [&](const char* key, double& target, bool allow_inf) {
    if (!json.contains(key)) return;
    const auto& v = json.at(key);
    if (v.is_number()) {
      target = v.get<double>();
    } else if (allow_inf && v.is_string() && (v.get<std::string>() == "inf" || v.get<std::string>() == "+inf")) {
      target = DensityMstParameters::no_limit;
    } else {
      throw_invalid_input(where, key, v.dump(), allow_inf ? "must be a number or \"inf\"" : "must be a number");
    }
  };
  number("C1", base.C1, false);
  number("K1", base.K1, false);
  number("L1", base.L1, true);
  number("C2", base.C2, false);
  number("K2", base.K2, false);
  number("L2", base.L2, true);
  number("min_members", base.min_members, false);
  if (json.contains("passes")) {
    const auto& v = json.at("passes");
    if (!v.is_number_integer()) throw_invalid_input(where, "passes", v.dump(), "must be an integer");
    const auto passes = v.get<long long>();
    if (passes < 1 || passes > 1000) throw_invalid_input(where, "passes", passes, "must be in [1, 1000]");
    base.passes = static_cast<int>(passes);
  }
  if (json.contains("density")) {
    const auto& v = json.at("density");
    if (!v.is_string()) throw_invalid_input(where, "density", v.dump(), "must be \"inverse_sum\" or \"sum_inverse\"");
    base.density = parse_density_kind(v.get<std::string>(), where);
  }
  validate(base, where);
  return base;
}

/// Reads a parameters file written by density_mst_parameters_to_json (cairn train --output).
inline DensityMstParameters read_density_mst_parameters(const std::string& path, DensityMstParameters base = {}) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw_invalid_input("cairn", "--params", "\"" + path + "\"", "is a directory, not a parameters file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw_invalid_input("cairn", "--params", "\"" + path + "\"",
                        std::filesystem::exists(path, ec) ? "cannot be opened" : "no such file");
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw_invalid_input("cairn", "--params", "\"" + path + "\"", "cannot be read");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number such as 1e400 that no double holds.
    std::string what = e.what();
    if (const auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    throw_invalid_input("cairn", "--params", "\"" + path + "\"",
                        "holds a number out of the range of double (" + what + ")");
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    if (const auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    throw_invalid_input("cairn", "--params", "\"" + path + "\"", "is not valid JSON (" + what + ")");
  }
  return density_mst_parameters_from_json(json, path, base);
}

/// Writes the parameters as pretty JSON (2-space indent) with a final newline.
inline void write_density_mst_parameters(const std::string& path, const DensityMstParameters& p) {
  io::OutputFile out(path, "cairn", "--output");
  out << density_mst_parameters_to_json(p).dump(2) << '\n';
  out.commit();
}

}  // namespace cairn::cli
