// vehicle::DaveMlAero: a compiled program's coefficients give the force and moment of the
// body/wind-axis convention, as BodyAxisAero does with the same coefficients; its checks.

#include "simspace/vehicle/dave_ml_aero.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "simspace/core/error.hpp"

namespace simspace::vehicle {
namespace {

/// Force and moment: a few roundings of the same products.
constexpr double k_rounding_rel = 1e-14;

/// CL = 2 alpha, CD = 0.3, Cm = -0.5 q c / 2V (computed in the program from q and airspeed).
DaveMlAeroConfig config() {
  auto p = std::make_shared<daveml::Program>();
  const std::uint32_t alpha = p->add_slot(0.0), q = p->add_slot(0.0), v = p->add_slot(0.0);
  const std::uint32_t two = p->add_slot(2.0), cd = p->add_slot(0.3), zero = p->add_slot(0.0);
  const std::uint32_t chord = p->add_slot(1.5), cmq = p->add_slot(-0.5);
  const std::uint32_t cl = p->add_slot(0.0), qc = p->add_slot(0.0), twov = p->add_slot(0.0);
  const std::uint32_t qhat = p->add_slot(0.0), cm = p->add_slot(0.0);
  using daveml::OpCode;
  p->add({OpCode::mul, cl, {two, alpha, 0}, 0});
  p->add({OpCode::mul, qc, {q, chord, 0}, 0});
  p->add({OpCode::mul, twov, {two, v, 0}, 0});
  p->add({OpCode::div, qhat, {qc, twov, 0}, 0});
  p->add({OpCode::mul, cm, {cmq, qhat, 0}, 0});
  DaveMlAeroConfig c;
  c.name = "program";
  c.program = p;
  c.inputs = {{AeroQuantity::alpha, alpha, 1.0},
              {AeroQuantity::q, q, 1.0},
              {AeroQuantity::airspeed, v, 1.0}};
  c.coefficient_slots = {cl, cd, zero, zero, cm, zero};
  c.geometry = BodyAxisGeometry{2.0, 1.0, 1.5, Vec3(0.5, 0.0, 0.0)};
  return c;
}

TEST(DaveMlAero, GivesTheBodyAxisForceAndMomentOfItsCoefficients) {
  const DaveMlAero model(config());
  BodyAxisAeroConfig b;
  b.name = "tables";
  b.reference_area_m2 = 2.0;
  b.span_m = 1.0;
  b.chord_m = 1.5;
  b.moment_reference_body_m = Vec3(0.5, 0.0, 0.0);
  b.lift = Coefficient(interp::Table1D(
      "cl", {interp::Axis{"alpha", "rad", {-1.0, 1.0}, interp::Extrapolation::linear}}, {-2.0, 2.0},
      interp::Method::linear));
  b.drag = 0.3;
  b.cmq = -0.5;
  const BodyAxisAero reference(b);
  AeroInput in;
  in.alpha_rad = 0.1;
  in.beta_rad = -0.05;
  in.airspeed_m_s = 250.0;
  in.qbar_pa = 3.0e4;
  in.omega_rel_body_rad_s = Vec3(0.0, 0.2, 0.0);
  in.cg_body_m = Vec3(-0.3, 0.0, 0.01);
  const AeroOutput got = model.evaluate(in);
  const AeroOutput want = reference.evaluate(in);
  EXPECT_LE((got.force_body_N - want.force_body_N).norm(),
            k_rounding_rel * want.force_body_N.norm());
  EXPECT_LE((got.moment_cg_body_Nm - want.moment_cg_body_Nm).norm(),
            k_rounding_rel * want.moment_cg_body_Nm.norm());
  EXPECT_NEAR(model.coefficients(in).pitch, -0.5 * 0.2 * 1.5 / 500.0, 1e-17);
}

TEST(DaveMlAero, RefusesAMissingProgramASlotOutsideItAndABadGeometry) {
  DaveMlAeroConfig none = config();
  none.program = nullptr;
  EXPECT_THROW(DaveMlAero{none}, InputError);
  DaveMlAeroConfig outside = config();
  outside.coefficient_slots[2] = 1000;
  EXPECT_THROW(DaveMlAero{outside}, InputError);
  DaveMlAeroConfig flat = config();
  flat.geometry.span_m = 0.0;
  EXPECT_THROW(DaveMlAero{flat}, InputError);
}

TEST(DaveMlAero, QuantityNamesAndUnits) {
  EXPECT_EQ(aero_quantity_from_name("alpha_total"), AeroQuantity::alpha_total);
  EXPECT_FALSE(aero_quantity_from_name("time").has_value());
  EXPECT_EQ(si_unit(AeroQuantity::p), "rad/s");
  EXPECT_EQ(si_unit(AeroQuantity::qbar), "Pa");
}

}  // namespace
}  // namespace simspace::vehicle
