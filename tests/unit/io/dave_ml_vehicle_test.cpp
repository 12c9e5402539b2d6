// The `dave_ml:` entries of the vehicle file (docs/dave-ml.md): units converted from the
// model's `units` attributes, and the errors of a mapping that does not fit its model (unknown
// units at the DAVE-ML file's line, an unmapped input or a unit of the wrong kind at the
// vehicle file's entry).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/vehicle/dave_ml_aero.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;

/// A DAVE-ML aerodynamic model whose lift is 0.1 per degree of `alpha`, declared in
/// `alpha_units` on line 3.
std::string aero_model(const std::string& alpha_units) {
  return "<?xml version=\"1.0\"?>\n<DAVEfunc>\n"
         "<variableDef name=\"alpha\" varID=\"alpha\" units=\"" +
         alpha_units +
         "\"/>\n"
         "<variableDef name=\"S\" varID=\"S\" units=\"ft2\" initialValue=\"2\"/>\n"
         "<variableDef name=\"L\" varID=\"L\" units=\"ft\" initialValue=\"1\"/>\n"
         "<variableDef name=\"CL\" varID=\"CL\" units=\"nd\"><calculation><math>"
         "<apply><times/><cn>0.1</cn><ci>alpha</ci></apply></math></calculation></variableDef>\n"
         "</DAVEfunc>\n";
}

/// Writes `text` to a file of the test's own temporary folder and returns its path.
fs::path write_model(const std::string& name, const std::string& text) {
  const fs::path dir = simspace::testing::test_scratch_dir("simspace_dave_ml_vehicle_test");
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

std::string mission(const fs::path& model, const std::string& inputs) {
  return "name: dml\nlaunch:\n  site: {latitude: 0 deg, longitude: 0 deg, altitude: 0 m}\n"
         "environment:\n  gravity: j2\n  atmosphere: none\n"
         "vehicle:\n  stages:\n    - name: s1\n"
         "      dry: {mass: 100 kg, inertia: {xx: 10 kg*m^2, yy: 10 kg*m^2, zz: 10 kg*m^2}}\n"
         "  aerodynamics:\n    - name: body\n      dave_ml:\n        file: " +
         model.string() + "\n        inputs: " + inputs +
         "\n        outputs: {lift: CL, drag: 0, side_force: 0, roll: 0, pitch: 0, yaw: 0,"
         " reference_area: S, span: L, chord: L}\n"
         "simulation:\n  integrator: {method: rk4, step: 0.01 s}\n  max_time: 1 s\n"
         "phases:\n  - name: fall\n    guidance: none\n    end: {time: 1 s}\n";
}

InputError error_of(const std::string& yaml) {
  try {
    (void)build_mission(parse_config(yaml, "dml.yaml"));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", "");
}

TEST(DaveMlVehicle, InputsAndReferenceValuesAreConvertedFromTheFileUnits) {
  const fs::path file = write_model("deg.dml", aero_model("deg"));
  const MissionBuild build =
      build_mission_parts(parse_config(mission(file, "{alpha: alpha}"), "dml.yaml"));
  const auto model =
      std::dynamic_pointer_cast<const vehicle::DaveMlAero>(build.models.find_aero("body"));
  ASSERT_NE(model, nullptr);
  // 0.1 per degree at 0.05 rad (2.8648 deg); S = 2 ft^2, L = 1 ft.
  constexpr double k_alpha_rad = 0.05;
  vehicle::AeroInput in;
  in.alpha_rad = k_alpha_rad;
  EXPECT_NEAR(model->coefficients(in).lift, 0.1 * k_alpha_rad * 180.0 / std::numbers::pi, 1e-15);
  EXPECT_NEAR(model->config().geometry.reference_area_m2, 2.0 * 0.3048 * 0.3048, 1e-16);
  EXPECT_NEAR(model->config().geometry.span_m, 0.3048, 1e-16);
}

TEST(DaveMlVehicle, UnknownUnitsAreAnErrorAtTheVariableDef) {
  const fs::path file = write_model("furlong.dml", aero_model("furlong"));
  const InputError e = error_of(mission(file, "{alpha: alpha}"));
  EXPECT_EQ(e.where().file, file.string()) << e.what();
  EXPECT_EQ(e.where().line, 3) << e.what();
  EXPECT_EQ(e.where().key, "variableDef[alpha]") << e.what();
  EXPECT_NE(e.message().find("unknown units 'furlong'"), std::string::npos) << e.what();
}

TEST(DaveMlVehicle, AnUnmappedInputIsAnErrorAtTheEntry) {
  const fs::path file = write_model("deg.dml", aero_model("deg"));
  const InputError e = error_of(mission(file, "{}"));
  EXPECT_EQ(e.where().file, "dml.yaml") << e.what();
  EXPECT_NE(e.message().find("input 'alpha'"), std::string::npos) << e.what();
}

TEST(DaveMlVehicle, AUnitOfTheWrongKindIsAnErrorAtTheMapping) {
  const fs::path file = write_model("ft.dml", aero_model("ft"));
  const InputError e = error_of(mission(file, "{alpha: alpha}"));
  EXPECT_EQ(e.where().file, "dml.yaml") << e.what();
  EXPECT_EQ(e.where().key, "vehicle.aerodynamics[0].dave_ml.inputs.alpha") << e.what();
  EXPECT_NE(e.message().find("expected a value in rad"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace simspace::io
