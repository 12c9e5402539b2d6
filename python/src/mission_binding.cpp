/// _Mission and _Flight, which simspace.Mission and simspace.RunResult wrap.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "mission.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/io/range_safety_outputs.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/sim/trajectory.hpp"

namespace py = pybind11;

namespace simspace::python {
namespace {

py::array_t<double> as_array(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

/// The trajectory as (columns, units): each column of docs/outputs.md as a numpy array [SI],
/// the IIP columns of the range-safety pass after them, and `phase` (the phase of each row).
py::tuple trajectory_columns(const Flight& f) {
  const sim::Trajectory& tr = f.flight.result.trajectory;
  const std::size_t rows = tr.rows.size();
  py::dict columns, units;
  std::vector<std::string> phases(rows);
  for (std::size_t r = 0; r < rows; ++r) phases[r] = tr.phase_names.at(tr.phase_of_row[r]);
  // As trajectory.csv: the time, the phase, then the other columns.
  const auto all = sim::trajectory_columns();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::string name(all[k].name);
    columns[py::str(name)] = as_array(tr.column(name));
    units[py::str(name)] = std::string(all[k].unit);
    if (k == 0) {
      columns["phase"] = py::array(py::cast(phases));
      units["phase"] = "";
    }
  }
  if (f.range_safety) {
    for (const io::ExtraColumn& c : io::iip_columns(f.flight.safety)) {
      std::vector<double> values = c.values_si;
      values.resize(rows, std::numeric_limits<double>::quiet_NaN());
      columns[py::str(c.name)] = as_array(values);
      // Written in SI already ("m", "s", "1"), or in a unit whose SI unit the grammar names.
      units[py::str(c.name)] = c.written_unit_si == 1.0
                                   ? c.written_unit
                                   : io::si_unit(io::parse_unit(c.written_unit).dim);
    }
  }
  return py::make_tuple(columns, units);
}

/// The events, each a dict: phase, name, kind, ends_phase, time [s] and state (every
/// trajectory column at that instant [SI]).
py::list events(const Flight& f) {
  py::list out;
  const auto columns = sim::trajectory_columns();
  for (const sim::EventRecord& e : f.flight.result.events) {
    py::dict state;
    for (std::size_t k = 0; k < columns.size() && k < e.sample.size(); ++k) {
      state[py::str(std::string(columns[k].name))] = e.sample[k];
    }
    py::dict ev;
    ev["phase"] = e.phase;
    ev["name"] = e.name;
    ev["kind"] = std::string(sim::to_string(e.kind));
    ev["ends_phase"] = e.ends_phase;
    ev["time"] = e.t_s;
    ev["state"] = state;
    out.append(ev);
  }
  return out;
}

py::object summary(const Flight& f) {
  return to_python(
      io::run_summary(*f.mission, f.flight.result, f.range_safety ? &f.flight.safety : nullptr));
}

}  // namespace

void bind_mission(py::module_& m) {
  py::class_<Flight>(m, "_Flight", "A flown mission (wrapped by simspace.RunResult)")
      .def("trajectory_columns", &trajectory_columns)
      .def("events", &events)
      .def("summary", &summary)
      .def_property_readonly("status",
                             [](const Flight& f) { return sim::to_string(f.flight.result.status); })
      .def_property_readonly("message", [](const Flight& f) { return f.flight.result.message; });

  py::class_<Mission>(m, "_Mission", "A loaded mission (wrapped by simspace.Mission)")
      .def(py::init<std::string>(), py::arg("file"))
      .def("set", py::overload_cast<const std::string&, double>(&Mission::set), py::arg("key"),
           py::arg("value_si"))
      .def("set", py::overload_cast<const std::string&, std::string_view>(&Mission::set),
           py::arg("key"), py::arg("text"))
      .def("get", &Mission::get, py::arg("key"))
      .def_property_readonly("keys", &Mission::keys)
      .def_property_readonly("file", &Mission::file)
      .def("run", &Mission::run, py::arg("dof") = 0, py::call_guard<py::gil_scoped_release>());
}

}  // namespace simspace::python
