// The `cairn` tool's parameter files (examples/cli/density_mst_json.hpp): what `cairn train --output` writes and
// `cairn cluster --params` reads. Round trips, "inf" lengths, defaults for missing keys, and every rejection with
// the message naming the file and the key.
#include "density_mst_json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using cairn::DensityMstParameters;
using cairn::cli::density_mst_parameters_from_json;
using cairn::cli::density_mst_parameters_to_json;
using cairn::testing::invalid_input_message;
using nlohmann::json;

bool same(const DensityMstParameters& a, const DensityMstParameters& b) {
  return a.C1 == b.C1 && a.K1 == b.K1 && a.L1 == b.L1 && a.C2 == b.C2 && a.K2 == b.K2 && a.L2 == b.L2 &&
         a.min_members == b.min_members && a.passes == b.passes && a.density == b.density;
}

std::filesystem::path temporary(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("cairn_json_test_" + name);
}

}  // namespace

TEST_CASE("density-MST JSON: every key is written, an infinite length as \"inf\"", "[cli][json]") {
  DensityMstParameters p;
  p.C1 = 1.5;
  p.K1 = -0.25;
  p.L1 = DensityMstParameters::no_limit;
  p.C2 = 0.75;
  p.K2 = 2.0;
  p.L2 = 3.125;
  p.min_members = 4;
  p.passes = 3;
  p.density = cairn::DensityKind::sum_inverse;
  const json j = density_mst_parameters_to_json(p);
  CHECK(j.size() == 9);
  CHECK(j.at("C1").get<double>() == 1.5);
  CHECK(j.at("K1").get<double>() == -0.25);
  CHECK(j.at("L1") == "inf");
  CHECK(j.at("C2").get<double>() == 0.75);
  CHECK(j.at("K2").get<double>() == 2.0);
  CHECK(j.at("L2").get<double>() == 3.125);
  CHECK(j.at("min_members").get<double>() == 4.0);
  CHECK(j.at("passes").get<int>() == 3);
  CHECK(j.at("density") == "sum_inverse");
  CHECK(same(density_mst_parameters_from_json(j, "test"), p));
}

TEST_CASE("density-MST JSON: a file round trip keeps every bit", "[cli][json]") {
  DensityMstParameters p;
  p.C1 = 0.1 + 0.2;  // not a short decimal: the writer must keep full precision
  p.K1 = std::nextafter(1.0, 2.0);
  p.L1 = 1e-300;
  p.C2 = 12345.678901234567;
  p.K2 = -1.0 / 3.0;
  p.L2 = DensityMstParameters::no_limit;
  p.min_members = 2;
  p.passes = 1;
  const auto path = temporary("round_trip.json");
  cairn::cli::write_density_mst_parameters(path.string(), p);
  const DensityMstParameters back = cairn::cli::read_density_mst_parameters(path.string());
  std::filesystem::remove(path);
  CHECK(back.C1 == p.C1);
  CHECK(back.K1 == p.K1);
  CHECK(back.L1 == p.L1);
  CHECK(back.C2 == p.C2);
  CHECK(back.K2 == p.K2);
  CHECK(std::isinf(back.L2));
  CHECK(same(back, p));
}

TEST_CASE("density-MST JSON: missing keys keep the base values", "[cli][json]") {
  const DensityMstParameters defaults;
  CHECK(same(density_mst_parameters_from_json(json::object(), "test"), defaults));
  const DensityMstParameters p = density_mst_parameters_from_json(json{{"C2", 0.5}, {"L1", "+inf"}}, "test");
  CHECK(p.C2 == 0.5);
  CHECK(std::isinf(p.L1));
  CHECK(p.C1 == defaults.C1);
  CHECK(p.passes == defaults.passes);
  DensityMstParameters base;
  base.passes = 4;
  CHECK(density_mst_parameters_from_json(json{{"K1", 1.0}}, "test", base).passes == 4);
}

TEST_CASE("density-MST JSON: bad files and values are rejected naming the source and the key", "[cli][json]") {
  CHECK(invalid_input_message([] { (void)density_mst_parameters_from_json(json::array(), "p.json"); }) ==
        "p.json: parameters: must be a JSON object");
  CHECK(invalid_input_message([] {
          (void)density_mst_parameters_from_json(json{{"C3", 1}}, "p.json");
        }) == "p.json: key = \"C3\": is not a parameter (expected C1 K1 L1 C2 K2 L2 min_members passes density)");
  CHECK(invalid_input_message([] {
          (void)density_mst_parameters_from_json(json{{"C1", "inf"}}, "p.json");
        }) == "p.json: C1 = \"inf\": must be a number");
  CHECK(invalid_input_message([] {
          (void)density_mst_parameters_from_json(json{{"L2", "big"}}, "p.json");
        }) == "p.json: L2 = \"big\": must be a number or \"inf\"");
  CHECK(invalid_input_message([] {
          (void)density_mst_parameters_from_json(json{{"passes", 1.5}}, "p.json");
        }) == "p.json: passes = 1.5: must be an integer");
  CHECK(invalid_input_message([] {
          (void)density_mst_parameters_from_json(json{{"passes", 0}}, "p.json");
        }) == "p.json: passes = 0: must be in [1, 1000]");
  CHECK(invalid_input_message([] {
          (void)density_mst_parameters_from_json(json{{"density", 3}}, "p.json");
        }) == "p.json: density = 3: must be \"inverse_sum\" or \"sum_inverse\"");
  // Values the clusterer itself rejects (a negative hard length) come through its own validation.
  const std::string negative = invalid_input_message([] {
    (void)density_mst_parameters_from_json(json{{"L1", -1.0}}, "p.json");
  });
  CHECK(negative.rfind("p.json: ", 0) == 0);
  CHECK(negative.find("L1") != std::string::npos);

  const auto missing = temporary("does_not_exist.json");
  std::filesystem::remove(missing);
  CHECK(invalid_input_message([&] { (void)cairn::cli::read_density_mst_parameters(missing.string()); }) ==
        "cairn: --params = \"" + missing.string() + "\": no such file");
  const auto broken = temporary("broken.json");
  {
    std::ofstream out(broken);
    out << "{\"C1\": 1,";
  }
  const std::string parse =
      invalid_input_message([&] { (void)cairn::cli::read_density_mst_parameters(broken.string()); });
  std::filesystem::remove(broken);
  CHECK(parse.rfind("cairn: --params = \"" + broken.string() + "\": ", 0) == 0);
  CHECK(parse.find("is not valid JSON") != std::string::npos);
}
