/// simspace.Atmosphere: an atmosphere model by name, evaluated over an array of altitudes.

#include <pybind11/numpy.h>

#include <memory>
#include <string>

#include "bindings.hpp"
#include "simspace/env/atmosphere.hpp"

namespace py = pybind11;

namespace simspace::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The air at every altitude of `alt_m` [m, geometric], field by field, in the array's shape.
py::dict evaluate(const env::Atmosphere& model, const Array& alt_m) {
  const auto shape = std::vector<py::ssize_t>(alt_m.shape(), alt_m.shape() + alt_m.ndim());
  Array t(shape), p(shape), rho(shape), a(shape), mw(shape);
  const double* h = alt_m.data();
  double* out[] = {t.mutable_data(), p.mutable_data(), rho.mutable_data(), a.mutable_data(),
                   mw.mutable_data()};
  const py::ssize_t n = alt_m.size();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      const env::AtmosphereSample s = model.at(h[i]);
      out[0][i] = s.temperature_k;
      out[1][i] = s.pressure_pa;
      out[2][i] = s.density_kg_m3;
      out[3][i] = s.speed_of_sound_m_s;
      out[4][i] = s.molecular_weight_kg_kmol;
    }
  }
  py::dict d;
  d["temperature"] = t;
  d["pressure"] = p;
  d["density"] = rho;
  d["speed_of_sound"] = a;
  d["molecular_weight"] = mw;
  return d;
}

}  // namespace

void bind_atmosphere(py::module_& m) {
  py::class_<env::Atmosphere, std::shared_ptr<env::Atmosphere>>(
      m, "Atmosphere",
      "An atmosphere model: Atmosphere(\"us76\") (U.S. Standard Atmosphere 1976, -5 to 1000 km) "
      "or Atmosphere(\"exponential\").\nCalled with altitudes [m, geometric] (a number or a "
      "numpy array) it returns a dict of arrays of the same shape: temperature [K], pressure "
      "[Pa], density [kg/m^3], speed_of_sound [m/s] (NaN where undefined) and "
      "molecular_weight [kg/kmol]. An altitude outside the model's range raises ValueError.")
      .def(py::init([](const std::string& name) {
             return std::shared_ptr<env::Atmosphere>(env::make_atmosphere(name));
           }),
           py::arg("name"))
      .def("__call__", &evaluate, py::arg("altitude_m"))
      .def_property_readonly("name", [](const env::Atmosphere& a) { return std::string(a.name()); })
      .def_property_readonly("min_altitude", &env::Atmosphere::min_altitude_m,
                             "The lowest valid altitude [m]")
      .def_property_readonly("max_altitude", &env::Atmosphere::max_altitude_m,
                             "The highest valid altitude [m]");
}

}  // namespace simspace::python
