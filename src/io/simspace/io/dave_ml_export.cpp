#include "simspace/io/dave_ml_export.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <fstream>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/daveml/units.hpp"
#include "simspace/daveml/writer.hpp"
#include "simspace/vehicle/dave_ml_aero.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;
using daveml::apply;
using daveml::ci;
using daveml::cn;

/// The outputs map of every inertia file written here.
constexpr const char* k_inertia_outputs =
    "{mass: XMASS, cg_x: DXCG, cg_y: DYCG, cg_z: DZCG, ixx: XIXX, iyy: XIYY, izz: XIZZ, "
    "ixy: XIXY, ixz: XIZX, iyz: XIYZ}";

[[noreturn]] void refuse(const std::string& what, const std::string& why) {
  throw InputError(what, "export-dml: " + why);
}

// ---- Mass properties ------------------------------------------------------------------------

/// A rigid part as constants; returns its `dave_ml:` map for the vehicle file.
std::string write_part(const vehicle::MassProperties& p, const fs::path& dir,
                       const std::string& stem) {
  daveml::Writer w(stem, "Mass properties of " + stem + " (body axes, about its own cg)");
  const Mat3& i = p.inertia_cg_body_kg_m2;
  w.constant("XMASS", "kg", p.mass_kg);
  w.constant("DXCG", "m", p.cg_body_m.x());
  w.constant("DYCG", "m", p.cg_body_m.y());
  w.constant("DZCG", "m", p.cg_body_m.z());
  w.constant("XIXX", "kgm2", i(0, 0));
  w.constant("XIYY", "kgm2", i(1, 1));
  w.constant("XIZZ", "kgm2", i(2, 2));
  // AIAA products of inertia are the integrals of x y dm: the tensor elements' negatives.
  w.constant("XIXY", "kgm2", -i(0, 1));
  w.constant("XIZX", "kgm2", -i(0, 2));
  w.constant("XIYZ", "kgm2", -i(1, 2));
  w.save(dir / (stem + ".dml"));
  return fmt::format("{{file: {}.dml, outputs: {}}}", stem, k_inertia_outputs);
}

/// A stage with a mass table: its mass and the nine columns over propellant consumed.
std::string write_table_stage(const vehicle::StageConfig& s, const fs::path& dir) {
  const vehicle::StageMassTable& t = *s.mass_table;
  const std::array<const interp::Table1D*, 9> columns{&t.cg_x_m,    &t.cg_y_m,    &t.cg_z_m,
                                                      &t.ixx_kg_m2, &t.iyy_kg_m2, &t.izz_kg_m2,
                                                      &t.ixy_kg_m2, &t.ixz_kg_m2, &t.iyz_kg_m2};
  const std::vector<double>& bps = t.cg_x_m.axes()[0].breakpoints;
  const double capacity_kg = s.propellant.mass_kg;
  for (const interp::Table1D* c : columns) {
    if (c->axes()[0].breakpoints != bps || c->method() != t.cg_x_m.method()) {
      refuse(s.name, "the mass table's columns differ in breakpoints or method");
    }
  }
  if (bps.front() != 0.0 || bps.back() != capacity_kg) {
    refuse(s.name, "the mass table must span 0 .. the propellant capacity");
  }
  daveml::Writer w(s.name + "_inertia", "Mass properties of stage " + s.name +
                                            " against its propellant consumed (body axes)");
  w.input("consumed", "kg");
  w.calculation("XMASS", "kg", apply("minus", {cn(s.dry.mass_kg + capacity_kg), ci("consumed")}));
  constexpr std::array<const char*, 9> k_ids{"DXCG", "DYCG", "DZCG", "XIXX", "XIYY",
                                             "XIZZ", "XIXY", "XIZX", "XIYZ"};
  for (std::size_t k = 0; k < columns.size(); ++k) {
    std::vector<double> data = columns[k]->data();
    if (k >= 6) {
      for (double& v : data) v = -v;  // the tensor element's negative (AIAA)
    }
    w.table(k_ids[k], k < 3 ? "m" : "kgm2", {daveml::WrittenAxis{"consumed", "kg", bps}}, data);
  }
  w.save(dir / (s.name + "_inertia.dml"));
  return fmt::format(
      "{{file: {}_inertia.dml, inputs: {{consumed: consumed}}, outputs: {}, propellant: {} kg, "
      "consumed: [{}], method: {}}}",
      s.name, k_inertia_outputs, capacity_kg, fmt::join(bps, ", "),
      interp::to_string(t.cg_x_m.method()));
}

// ---- Motors (written as in a mission file) -------------------------------------------------

/// A 1-D table as the columns `x` and `y` of a mission file; `y_unit` "" for a plain number.
std::string table_yaml(const interp::Table1D& table, const char* x, const char* x_unit,
                       const char* y, const char* y_unit) {
  const std::string values = fmt::format("[{}]", fmt::join(table.data(), ", "));
  return fmt::format(
      "{{{}: {{values: [{}], unit: {}}}, {}: {}, method: {}, extrapolation: {}}}", x,
      fmt::join(table.axes()[0].breakpoints, ", "), x_unit, y,
      *y_unit == '\0' ? values : fmt::format("{{values: {}, unit: {}}}", values, y_unit),
      interp::to_string(table.method()), interp::to_string(table.axes()[0].extrapolation));
}

std::string placement_yaml(double xi, double eta, const Vec3& point) {
  return fmt::format(
      "misalignment: {{xi: {} rad, eta: {} rad}}, thrust_point: {{x: {} m, y: {} m, z: {} m}}", xi,
      eta, point.x(), point.y(), point.z());
}

std::string motor_yaml(const vehicle::SolidMotorConfig& m) {
  return fmt::format(
      "{{name: {}, type: solid, thrust_curve: {}, design_pressure: {} Pa, "
      "nozzle_exit_area: {} m^2, propellant_mass: {} kg, {}}}",
      m.name, table_yaml(m.thrust_N_vs_time_s, "time", "s", "thrust", "N"), m.design_pressure_pa,
      m.nozzle_exit_area_m2, m.propellant_mass_kg,
      placement_yaml(m.misalignment_xi_rad, m.misalignment_eta_rad, m.thrust_point_body_m));
}

std::string motor_yaml(const vehicle::LiquidMotorConfig& m) {
  std::string out = fmt::format(
      "{{name: {}, type: liquid, vacuum_thrust: {} N, vacuum_isp: {} s, sea_level_pressure: {} "
      "Pa, isp_gravity: {} m/s^2, {}",
      m.name, m.vacuum_thrust_N, m.vacuum_isp_s, m.sea_level_pressure_pa, m.isp_gravity_m_s2,
      placement_yaml(m.misalignment_xi_rad, m.misalignment_eta_rad, m.thrust_point_body_m));
  if (m.nozzle_exit_area_m2 > 0.0)
    out += fmt::format(", nozzle_exit_area: {} m^2", m.nozzle_exit_area_m2);
  if (m.sea_level_thrust_N) out += fmt::format(", sea_level_thrust: {} N", *m.sea_level_thrust_N);
  if (m.sea_level_isp_s) out += fmt::format(", sea_level_isp: {} s", *m.sea_level_isp_s);
  if (m.throttle_vs_time_s) {
    out += ", throttle: " + table_yaml(*m.throttle_vs_time_s, "time", "s", "value", "");
  }
  if (!m.tank.empty()) out += ", tank: " + m.tank;
  return out + "}";
}

// ---- Aerodynamics ---------------------------------------------------------------------------

/// A DAVE-ML aerodynamic file being written, with the flight quantities it reads.
class AeroFile {
 public:
  explicit AeroFile(const std::string& name)
      : name_(name),
        writer_(name + "_aero",
                "Aerodynamic model " + name + " (body/wind-axis coefficients, SI)") {}

  daveml::Writer& writer() { return writer_; }

  /// The input variable of a flight quantity (written once); its varID is the quantity's name.
  std::string input(const std::string& quantity) {
    if (inputs_.insert(quantity).second) {
      const auto q = vehicle::aero_quantity_from_name(quantity);
      writer_.input(quantity, *daveml::dml_spelling(vehicle::si_unit(*q)));
    }
    return quantity;
  }

  /// A coefficient as a constant or a table over its flight variables; returns its varID.
  std::string coefficient(const std::string& id, const vehicle::Coefficient& c,
                          std::string_view units) {
    if (const double* v = c.constant()) {
      writer_.constant(id, units, *v);
      return id;
    }
    std::vector<daveml::WrittenAxis> axes;
    const auto add_axes = [&](const auto& table) {
      for (std::size_t k = 0; k < table.axes().size(); ++k) {
        const interp::Axis& a = table.axes()[k];
        const interp::Method m = table.methods()[k];
        if (m != interp::Method::linear && m != interp::Method::step) {
          refuse(name_, "table '" + table.name() + "' is interpolated by " +
                            std::string(interp::to_string(m)) + " (DAVE-ML: linear or floor)");
        }
        if (a.extrapolation == interp::Extrapolation::error) {
          refuse(name_, "table '" + table.name() +
                            "' refuses extrapolation, which DAVE-ML "
                            "cannot say");
        }
        const auto q = vehicle::aero_quantity_from_name(a.name);
        if (!q) refuse(name_, "table '" + table.name() + "' has an axis '" + a.name + "'");
        axes.push_back(daveml::WrittenAxis{
            input(a.name), std::string(*daveml::dml_spelling(vehicle::si_unit(*q))), a.breakpoints,
            a.extrapolation == interp::Extrapolation::linear, m == interp::Method::step});
      }
      writer_.table(id, units, axes, table.data());
    };
    if (const interp::Table1D* t = c.table1d()) add_axes(*t);
    if (const interp::Table2D* t = c.table2d()) add_axes(*t);
    return id;
  }

  /// The mapping of the vehicle file: inputs and outputs (coefficients, then S, b, c).
  std::string mapping(const std::array<std::string, 6>& coefficients, const Vec3& reference) const {
    std::vector<std::string> in;
    for (const std::string& q : inputs_) in.push_back(q + ": " + q);
    return fmt::format(
        "{{file: {}_aero.dml, inputs: {{{}}}, outputs: {{lift: {}, drag: {}, side_force: {}, "
        "roll: {}, pitch: {}, yaw: {}, reference_area: SREF, span: BSPAN, chord: CBAR}}, "
        "moment_reference: {{x: {} m, y: {} m, z: {} m}}}}",
        name_, fmt::join(in, ", "), coefficients[0], coefficients[1], coefficients[2],
        coefficients[3], coefficients[4], coefficients[5], reference.x(), reference.y(),
        reference.z());
  }

 private:
  std::string name_;
  daveml::Writer writer_;
  std::set<std::string> inputs_;
};

bool is_zero(const vehicle::Coefficient& c) {
  return c.constant() && *c.constant() == 0.0;
}

/// `rate * b / (2 V)` for a body rate input and a reference length variable.
std::string reduced_rate(AeroFile& f, const char* rate, const char* length) {
  return apply("divide", {apply("times", {ci(f.input(rate)), ci(length)}),
                          apply("times", {cn(2.0), ci(f.input("airspeed"))})});
}

std::string write_body_axis(const vehicle::BodyAxisAeroConfig& c, const fs::path& dir) {
  AeroFile f(c.name);
  daveml::Writer& w = f.writer();
  w.constant("SREF", "m2", c.reference_area_m2);
  w.constant("BSPAN", "m", c.span_m);
  w.constant("CBAR", "m", c.chord_m);
  std::array<std::string, 6> out{
      f.coefficient("CL", c.lift, "nd"),         f.coefficient("CD", c.drag, "nd"),
      f.coefficient("CY", c.side_force, "nd"),   f.coefficient("Cl_static", c.roll, "nd"),
      f.coefficient("Cm_static", c.pitch, "nd"), f.coefficient("Cn_static", c.yaw, "nd")};
  const bool damped =
      !(is_zero(c.clp) && is_zero(c.clr) && is_zero(c.cmq) && is_zero(c.cnp) && is_zero(c.cnr));
  if (damped) {
    // The totals of BodyAxisAero: C_l + C_lp p b/2V + C_lr r b/2V, and so on.
    const std::string clp = f.coefficient("Clp", c.clp, "_rad");
    const std::string clr = f.coefficient("Clr", c.clr, "_rad");
    const std::string cmq = f.coefficient("Cmq", c.cmq, "_rad");
    const std::string cnp = f.coefficient("Cnp", c.cnp, "_rad");
    const std::string cnr = f.coefficient("Cnr", c.cnr, "_rad");
    w.calculation("PHAT", "nd", reduced_rate(f, "p", "BSPAN"));
    w.calculation("QHAT", "nd", reduced_rate(f, "q", "CBAR"));
    w.calculation("RHAT", "nd", reduced_rate(f, "r", "BSPAN"));
    const auto total = [&](const std::string& id, const std::string& base,
                           std::initializer_list<std::string> terms) {
      std::string sum = "<apply><plus/>" + ci(base);
      for (const std::string& t : terms) sum += t;
      w.calculation(id, "nd", sum + "</apply>");
      return id;
    };
    const auto term = [](const std::string& k, const char* rate) {
      return apply("times", {ci(k), ci(rate)});
    };
    out[3] = total("Cl", out[3], {term(clp, "PHAT"), term(clr, "RHAT")});
    out[4] = total("Cm", out[4], {term(cmq, "QHAT")});
    out[5] = total("Cn", out[5], {term(cnp, "PHAT"), term(cnr, "RHAT")});
  }
  w.save(dir / (c.name + "_aero.dml"));
  return f.mapping(out, c.moment_reference_body_m);
}

std::string write_rocket(const vehicle::RocketAeroConfig& c, const fs::path& dir) {
  if (!is_zero(c.c6_yaw_per_yaw_incidence_rate)) {
    refuse(c.name, "the incidence-rate term C6 has no body-axis DAVE-ML form");
  }
  AeroFile f(c.name);
  daveml::Writer& w = f.writer();
  w.constant("SREF", "m2", c.reference_area_m2);
  w.constant("BSPAN", "m", c.reference_diameter_m);
  w.constant("CBAR", "m", c.reference_diameter_m);
  const std::string ca = f.coefficient("CA", c.axial_force, "nd");
  const std::string cna = f.coefficient("CNA", c.normal_force_slope_per_rad, "_rad");
  const std::string xcp = f.coefficient("XCP", c.cp_station_body_m, "m");
  const std::string c1 = f.coefficient("C1", c.c1_roll_per_yaw_incidence_per_rad, "_rad");
  const std::string c2 = f.coefficient("C2", c.c2_roll_damping, "nd");
  const std::string c3 = f.coefficient("C3", c.c3_roll_per_yaw_rate, "nd");
  const std::string c4 = f.coefficient("C4", c.c4_pitch_per_pitch_incidence_per_rad, "_rad");
  const std::string c5 = f.coefficient("C5", c.c5_pitch_damping, "nd");
  const std::string c7 = f.coefficient("C7", c.c7_yaw_damping, "nd");
  const auto t = [](std::string a, std::string b) { return apply("times", {a, b}); };
  const std::string a = ci(f.input("alpha")), b = ci(f.input("beta"));
  // Body force coefficients of eq. 13, then the wind-axis drag and lift that give them:
  // fx = -CD cos a cos b + CL sin a, fz = -CD sin a cos b - CL cos a, fy = -CD sin b + CY.
  w.calculation("FX", "nd", apply("minus", {ci(ca)}));
  w.calculation("FY", "nd", apply("minus", {t(ci(cna), ci(f.input("alpha_y")))}));
  w.calculation("FZ", "nd", apply("minus", {t(ci(cna), ci(f.input("alpha_p")))}));
  const std::string sa = apply("sin", {a}), ca_ = apply("cos", {a});
  w.calculation(
      "CD", "nd",
      apply("divide", {apply("minus", {apply("plus", {t(ca_, ci("FX")), t(sa, ci("FZ"))})}),
                       apply("cos", {b})}));
  w.calculation("CL", "nd", apply("minus", {t(sa, ci("FX")), t(ca_, ci("FZ"))}));
  w.calculation("CY", "nd", apply("plus", {ci("FY"), t(ci("CD"), apply("sin", {b}))}));
  // Moments about the body origin over qSD: r_cp x F, the static terms, D/2V times the rates.
  w.calculation("RATE", "s",
                apply("divide", {ci("CBAR"), apply("times", {cn(2.0), ci(f.input("airspeed"))})}));
  const std::string p = ci(f.input("p")), q = ci(f.input("q")), r = ci(f.input("r"));
  w.calculation("Cl", "nd",
                apply("plus", {t(ci(c1), ci("alpha_y")),
                               t(ci("RATE"), apply("plus", {t(ci(c2), p), t(ci(c3), r)}))}));
  w.calculation(
      "Cm", "nd",
      apply("plus", {apply("divide", {apply("minus", {t(ci(xcp), ci("FZ"))}), ci("CBAR")}),
                     t(ci(c4), ci("alpha_p")), t(ci("RATE"), t(ci(c5), q))}));
  w.calculation("Cn", "nd",
                apply("plus", {apply("divide", {t(ci(xcp), ci("FY")), ci("CBAR")}),
                               t(ci("RATE"), t(ci(c7), r))}));
  w.save(dir / (c.name + "_aero.dml"));
  return f.mapping({"CL", "CD", "CY", "Cl", "Cm", "Cn"}, Vec3::Zero());
}

std::string write_aero(const vehicle::AeroModel& model, const fs::path& dir) {
  if (const auto* m = dynamic_cast<const vehicle::BodyAxisAero*>(&model)) {
    return write_body_axis(m->config(), dir);
  }
  if (const auto* m = dynamic_cast<const vehicle::RocketAero*>(&model)) {
    return write_rocket(m->config(), dir);
  }
  refuse(model.name(), "the model is already a DAVE-ML model; use its file");
}

}  // namespace

void export_dave_ml(const VehicleModels& models, const fs::path& dir) {
  fs::create_directories(dir);
  const vehicle::Vehicle& v = *models.vehicle;
  std::string yaml =
      "# Written by simspace export-dml (docs/dave-ml.md): the vehicle's mass "
      "properties and\n# aerodynamic models as DAVE-ML files beside this one.\n"
      "vehicle:\n  stages:\n";
  for (std::size_t i = 0; i < v.stage_count(); ++i) {
    const vehicle::StageConfig& s = v.stage(i);
    yaml += "    - name: " + s.name + "\n";
    if (s.mass_table) {
      yaml += "      dave_ml: " + write_table_stage(s, dir) + "\n";
    } else {
      yaml += "      dry: {dave_ml: " + write_part(s.dry, dir, s.name + "_dry") + "}\n";
      if (s.propellant.mass_kg > 0.0) {
        yaml +=
            "      propellant: {dave_ml: " + write_part(s.propellant, dir, s.name + "_propellant") +
            "}\n";
      }
    }
    if (!s.motors.empty()) yaml += "      motors:\n";
    for (const vehicle::MotorConfig& m : s.motors) {
      yaml += "        - " + std::visit([](const auto& c) { return motor_yaml(c); }, m) + "\n";
    }
  }
  if (v.item_count() > 0) yaml += "  items:\n";
  for (std::size_t i = 0; i < v.item_count(); ++i) {
    const vehicle::ItemConfig& item = v.item(i);
    yaml +=
        "    - {name: " + item.name + ", dave_ml: " + write_part(item.mass, dir, item.name) + "}\n";
  }
  if (!models.aerodynamics.empty()) yaml += "  aerodynamics:\n";
  for (const auto& model : models.aerodynamics) {
    yaml += "    - {name: " + model->name() + ", dave_ml: " + write_aero(*model, dir) + "}\n";
  }
  std::ofstream out(dir / "vehicle.yaml");
  out << yaml;
  if (!out)
    throw InputError(SourceLocation{(dir / "vehicle.yaml").string(), 0, ""}, "cannot write");
}

}  // namespace simspace::io
