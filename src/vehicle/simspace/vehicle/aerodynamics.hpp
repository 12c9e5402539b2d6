#pragma once
/// Aerodynamic models (paper §2.2, eq. 13 and 16) behind one interface, in two conventions:
/// the paper's rocket form (axial and normal force, centre of pressure, moment coefficients
/// C1..C7) and the body/wind-axis form of DAVE-ML models (AIAA S-119; the NESC check-case
/// vehicles, NASA/TM-2015-218675). Models are immutable; evaluate is const and allocation-free.

#include <string>

#include "simspace/vehicle/aero_coefficient.hpp"
#include "simspace/vehicle/aero_input.hpp"

namespace simspace::vehicle {

/// An aerodynamic model: force and moment about the cg, body axes, at a flight condition.
class AeroModel {
 public:
  virtual ~AeroModel() = default;

  /// Force and moment about input.cg_body_m. Zero airspeed or dynamic pressure gives a zero
  /// output (no division by the airspeed; a zero dynamic pressure whatever the other inputs,
  /// since in vacuum the Mach number is NaN). Otherwise throws NumericalError when an input is
  /// NaN or infinite, and interp::OutOfRange from a table whose extrapolation policy is 'error'.
  AeroOutput evaluate(const AeroInput& input) const;

  const std::string& name() const noexcept { return name_; }  ///< model name

  /// Whether the moment can depend on the incidence rates (a nonzero sensitivity in
  /// AeroOutput); a flight computes the rates only for such models.
  virtual bool uses_incidence_rates() const noexcept { return false; }

 protected:
  /// A model called `name` (non-empty; InputError otherwise).
  explicit AeroModel(std::string name);

 private:
  /// The model itself, called with finite input, airspeed > 0 and qbar > 0.
  virtual AeroOutput do_evaluate(const AeroInput& input) const = 0;

  std::string name_;
};

/// The paper's rocket model (eq. 13, 16). Coefficients are over any flight variables (axis
/// names), e.g. CA over Mach and alpha_total, CN_alpha and x_cp over Mach.
struct RocketAeroConfig {
  std::string name;                   ///< model name, key of its errors
  double reference_area_m2 = 0.0;     ///< S [m^2], > 0
  double reference_diameter_m = 0.0;  ///< D [m], > 0
  /// Axial force coefficient C_A [-] along -x (the paper's C_D of eq. 13, applied along the
  /// body axis).
  Coefficient axial_force;
  Coefficient normal_force_slope_per_rad;         ///< C_N_alpha [1/rad] (eq. 13)
  Coefficient cp_station_body_m;                  ///< centre of pressure x_cp, body x station [m]
  Coefficient c1_roll_per_yaw_incidence_per_rad;  ///< C1 [1/rad]: Cl = C1 alpha_y
  Coefficient c2_roll_damping;                    ///< C2 [-]: Cl = C2 p D / (2V)
  Coefficient c3_roll_per_yaw_rate;               ///< C3 [-]: Cl = C3 r D / (2V)
  Coefficient c4_pitch_per_pitch_incidence_per_rad;  ///< C4 [1/rad]: Cm = C4 alpha_p
  Coefficient c5_pitch_damping;                      ///< C5 [-]: Cm = C5 q D / (2V)
  Coefficient c6_yaw_per_yaw_incidence_rate;         ///< C6 [-]: Cn = C6 alpha_y_dot D / (2V)
  Coefficient c7_yaw_damping;                        ///< C7 [-]: Cn = C7 r D / (2V)
};

/// The paper's rocket aerodynamics in a consistent form.
///
/// Force (eq. 13): F = qS (-C_A, -C_N_alpha alpha_y, -C_N_alpha alpha_p), acting at the
/// centre of pressure r_cp = (x_cp, 0, 0).
///
/// Moment about the cg: M = (r_cp - r_cg) x F + qS D (C1 alpha_y, C4 alpha_p, 0)
///   + qS D (D / 2V) (C2 p + C3 r, C5 q, C6 alpha_y_dot + C7 r), with (p, q, r) the body rates
///   relative to the air (eq. 3).
/// Eq. 16 as printed is inconsistent: B3 lacks the factor 2 U_R of B2's normal-force term and
/// the D factors differ between terms of the same kind, and the arm (C_g - C_p), stations from
/// the nozzle end, gives a nose-up pitching moment for a stable rocket (cp aft of cg) in these
/// axes. The moment of the normal force is taken as r x F, which makes a cp aft of the cg
/// restoring in pitch and yaw; the static terms are normalised by qSD and the rate terms by
/// qSD^2/(2V) (the standard D/(2V) reduced rates). alpha_y_dot is the rate of the yaw
/// incidence of eq. 15 (AeroInput::alpha_y_dot_rad_s), which the flight computes from the
/// acceleration (dynamics::incidence_rates).
class RocketAero final : public AeroModel {
 public:
  /// Validates S > 0 and D > 0 (InputError keyed by the model name).
  explicit RocketAero(RocketAeroConfig config);
  const RocketAeroConfig& config() const noexcept { return config_; }  ///< the input
  /// True unless C6 is the constant 0.
  bool uses_incidence_rates() const noexcept override { return uses_incidence_rates_; }

 private:
  AeroOutput do_evaluate(const AeroInput& input) const override;
  RocketAeroConfig config_;
  bool uses_incidence_rates_ = false;
};

/// A DAVE-ML style model (AIAA S-119 variable names in brackets): wind-axis lift and drag
/// [totalCoefficientOfLift, totalCoefficientOfDrag], body-axis side force
/// [aeroBodyForceCoefficient_Y], body-axis moment coefficients about a moment reference point
/// [aeroBodyMomentCoefficient_Roll/Pitch/Yaw] and rate-damping derivatives.
struct BodyAxisAeroConfig {
  std::string name;                             ///< model name, key of its errors
  double reference_area_m2 = 0.0;               ///< S [m^2], > 0
  double span_m = 0.0;                          ///< b, lateral reference length [m], > 0
  double chord_m = 0.0;                         ///< c, longitudinal reference length [m], > 0
  Vec3 moment_reference_body_m = Vec3::Zero();  ///< moment reference point, body axes [m]
  Coefficient lift;        ///< C_L [-], normal to the airspeed in the body x-z plane, up
  Coefficient drag;        ///< C_D [-], along -airspeed
  Coefficient side_force;  ///< C_Y [-], along body +y
  Coefficient roll;        ///< C_l [-], normalised by qSb
  Coefficient pitch;       ///< C_m [-], normalised by qSc
  Coefficient yaw;         ///< C_n [-], normalised by qSb
  Coefficient clp;         ///< dC_l / d(p b / 2V) [1/rad]
  Coefficient clr;         ///< dC_l / d(r b / 2V) [1/rad]
  Coefficient cmq;         ///< dC_m / d(q c / 2V) [1/rad]
  Coefficient cnp;         ///< dC_n / d(p b / 2V) [1/rad]
  Coefficient cnr;         ///< dC_n / d(r b / 2V) [1/rad]
};

/// Total body/wind-axis coefficients at one flight condition, rate terms included (the
/// DAVE-ML convention of BodyAxisAeroConfig).
struct BodyAxisCoefficients {
  double lift = 0.0;        ///< C_L [-]
  double drag = 0.0;        ///< C_D [-]
  double side_force = 0.0;  ///< C_Y [-]
  double roll = 0.0;        ///< C_l' [-], normalised by qSb
  double pitch = 0.0;       ///< C_m' [-], normalised by qSc
  double yaw = 0.0;         ///< C_n' [-], normalised by qSb
};

/// Reference geometry of a body/wind-axis model.
struct BodyAxisGeometry {
  double reference_area_m2 = 0.0;               ///< S [m^2]
  double span_m = 0.0;                          ///< b [m]
  double chord_m = 0.0;                         ///< c [m]
  Vec3 moment_reference_body_m = Vec3::Zero();  ///< moment reference point, body axes [m]
};

/// The force and the moment about the cg of total body/wind-axis coefficients (the formulas of
/// BodyAxisAero below, after its rate terms are added); shared by every model of that
/// convention.
AeroOutput body_axis_output(const BodyAxisCoefficients& k, const BodyAxisGeometry& g,
                            const AeroInput& input);

/// Body/wind-axis aerodynamics. Force in body axes from the wind-axis drag and lift and the
/// body side force: F = qS (-C_D cos a cos b + C_L sin a, -C_D sin b + C_Y,
/// -C_D sin a cos b - C_L cos a) with a = alpha, b = beta (the drag along -V, the lift along
/// (sin a, 0, -cos a), normal to V in the x-z plane). Moment about the reference point
/// M_ref = qS (b C_l', c C_m', b C_n') with C_l' = C_l + C_lp p b/2V + C_lr r b/2V,
/// C_m' = C_m + C_mq q c/2V, C_n' = C_n + C_np p b/2V + C_nr r b/2V, (p, q, r) relative to the
/// air; moved to the cg: M_cg = M_ref + (r_ref - r_cg) x F.
class BodyAxisAero final : public AeroModel {
 public:
  /// Validates S, b, c > 0 and a finite reference point (InputError keyed by the model name).
  explicit BodyAxisAero(BodyAxisAeroConfig config);
  const BodyAxisAeroConfig& config() const noexcept { return config_; }  ///< the input

 private:
  AeroOutput do_evaluate(const AeroInput& input) const override;
  BodyAxisAeroConfig config_;
};

}  // namespace simspace::vehicle
