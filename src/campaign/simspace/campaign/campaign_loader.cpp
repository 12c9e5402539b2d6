#include "simspace/campaign/campaign_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <set>
#include <string>
#include <vector>

#include "simspace/campaign/sample_flight.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/io/range_safety_values.hpp"
#include "simspace/safety/range_safety.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::campaign {
namespace {

using io::ConfigNode;
using io::Dim;
using io::Dimension;

constexpr std::string_view k_kinds[] = {"normal", "uniform", "truncated_normal"};

/// The unit a dispersed key of dimension `dim` is written in: degrees for angles and angular
/// rates, SI otherwise.
WrittenUnit written_unit(const Dimension& dim) {
  if (dim == Dim::angle) return {"deg", constants::k_deg};
  if (dim == Dim::angular_rate) return {"deg/s", constants::k_deg};
  return {io::si_unit(dim), 1.0};
}

/// The dimension of a trajectory column's (or range-safety value's) SI unit; "1" is a plain
/// number and a space a product ("Pa rad").
Dimension column_dimension(const sim::ColumnInfo& info, const SourceLocation& where) {
  std::string unit(info.unit);
  if (unit == "1") return Dim::dimensionless;
  std::replace(unit.begin(), unit.end(), ' ', '*');
  return io::parse_unit(unit, where).dim;
}

/// The dimension of a distribution: that of the first of its parameters written with a unit,
/// else that of the mission's value.
Dimension distribution_dimension(const ConfigNode& spec, const ConfigNode& mission_value) {
  for (const ConfigNode& p : spec.entries()) {
    if (!p.is_scalar()) continue;
    const io::Quantity q = io::parse_quantity(p.as_string(), p.where());
    if (q.has_unit) return q.dim;
  }
  return io::parse_quantity(mission_value.as_string(), mission_value.where()).dim;
}

/// The mission's number at `key` (read from a copy: looking a path up creates it).
const ConfigNode& mission_number(ConfigNode& scratch, const ConfigNode& key_node) {
  const std::string key = key_node.as_string();
  const ConfigNode& node = io::node_at_path(scratch, key, key_node.where());
  if (!node.is_scalar()) {
    throw InputError(key_node.where(),
                     fmt::format("the mission has no number at '{}' (a dispersion needs a key "
                                 "whose value is one number, e.g. vehicle.items[0].mass)",
                                 key));
  }
  return node;
}

montecarlo::Distribution read_distribution(const ConfigNode& spec, std::string_view kind,
                                           const Dimension& dim) {
  montecarlo::Distribution d;
  const auto q = [&](std::string_view key, double fallback) {
    return spec.has(key) ? spec.quantity(key, dim) : fallback;
  };
  if (kind == "uniform") {
    d.kind = montecarlo::Distribution::Kind::uniform;
    d.min = spec.quantity("min", dim);
    d.max = spec.quantity("max", dim);
  } else {
    d.kind = kind == "normal" ? montecarlo::Distribution::Kind::normal
                              : montecarlo::Distribution::Kind::truncated_normal;
    d.mean = q("mean", 0.0);
    d.sd = spec.quantity("sd", dim);
    if (kind == "truncated_normal") {
      d.min = spec.quantity("min", dim);
      d.max = spec.quantity("max", dim);
    }
  }
  spec.require_all_used();
  return d;
}

Dispersion read_dispersion(const ConfigNode& entry, const ConfigNode& tree) {
  Dispersion d;
  d.where = entry.where();
  const ConfigNode& key = entry.at("key", "a mission key path");
  d.key = key.as_string();
  if (d.key.rfind("range_safety", 0) == 0) {
    throw InputError(key.where(), "the range_safety section is read once for the whole "
                                  "campaign: its keys cannot be dispersed");
  }
  d.name = entry.get_or("name", d.key);
  const ConfigNode* spec = nullptr;
  std::string_view kind;
  for (std::string_view k : k_kinds) {
    if (const ConfigNode* s = entry.find(k)) {
      if (spec != nullptr) throw InputError(s->where(), "expected one distribution per dispersion");
      spec = s;
      kind = k;
    }
  }
  if (spec == nullptr || !spec->is_map()) {
    throw InputError(entry.where(), "expected one of normal: {sd}, uniform: {min, max}, "
                                    "truncated_normal: {sd, min, max}");
  }
  ConfigNode scratch = tree;
  const ConfigNode& value = mission_number(scratch, key);
  const Dimension dim = distribution_dimension(*spec, value);
  d.nominal_si = io::parse_quantity(value.as_string(), dim, value.where());
  d.distribution = read_distribution(*spec, kind, dim);
  io::located(*spec, [&] { montecarlo::check_distribution(d.distribution, "distribution"); });
  d.unit = written_unit(dim);
  return d;
}

std::size_t dispersion_index(const std::vector<Dispersion>& ds, const ConfigNode& name) {
  for (std::size_t i = 0; i < ds.size(); ++i) {
    if (ds[i].name == name.as_string()) return i;
  }
  throw InputError(name.where(), fmt::format("no dispersion named '{}'", name.as_string()));
}

montecarlo::CorrelationGroup read_group(const ConfigNode& entry, const std::vector<Dispersion>& ds) {
  montecarlo::CorrelationGroup g;
  for (const ConfigNode& name : entry.at("dispersions", "a list of dispersion names").items()) {
    g.members.push_back(dispersion_index(ds, name));
  }
  const ConfigNode& rows = entry.at("matrix", "the correlation matrix, a list of rows");
  const auto n = static_cast<Eigen::Index>(rows.items().size());
  g.correlation.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::vector<double> row = rows.element(static_cast<std::size_t>(i)).as_vector_double();
    if (static_cast<Eigen::Index>(row.size()) != n) {
      throw InputError(rows.element(static_cast<std::size_t>(i)).where(),
                       fmt::format("expected a row of {} numbers", n));
    }
    for (Eigen::Index j = 0; j < n; ++j) g.correlation(i, j) = row[static_cast<std::size_t>(j)];
  }
  return g;
}

const sim::ColumnInfo& column_info(const ConfigNode& column) {
  const std::string name = column.as_string();
  return io::located(column, [&]() -> const sim::ColumnInfo& {
    if (io::is_range_safety_value(name)) return io::range_safety_value_info(name);
    return sim::trajectory_columns()[sim::column_index(name)];
  });
}

std::optional<Limit> read_limit(const ConfigNode& entry, const Dimension& dim) {
  const ConfigNode* most = entry.find("at_most");
  const ConfigNode* least = entry.find("at_least");
  if (most != nullptr && least != nullptr) {
    throw InputError(least->where(), "expected one limit per output: at_most or at_least");
  }
  if (most == nullptr && least == nullptr) return std::nullopt;
  const ConfigNode& n = most != nullptr ? *most : *least;
  return Limit{most != nullptr, n.quantity(dim)};
}

trajopt::RunInstant read_instant(const ConfigNode* at, const std::set<std::string>& phases) {
  if (at == nullptr || at->as_string() == "end") return {trajopt::RunInstant::Kind::end, ""};
  if (at->as_string() == "start") return {trajopt::RunInstant::Kind::start, ""};
  if (phases.count(at->as_string()) == 0) {
    throw InputError(at->where(), fmt::format("expected start, end or a phase name, got '{}'",
                                              at->as_string()));
  }
  return {trajopt::RunInstant::Kind::phase_end, at->as_string()};
}

Output read_output(const ConfigNode& entry, const std::set<std::string>& phases, Campaign& c) {
  Output o;
  o.name = entry.at("name", "the output's name").as_string();
  const ConfigNode& column = entry.at("column", "a trajectory column or range-safety value");
  const sim::ColumnInfo& info = column_info(column);
  const std::string name = column.as_string();  // info.name is generic for a zone's margin
  o.unit = {std::string(info.written_unit), info.written_unit_si};
  o.limit = read_limit(entry, column_dimension(info, column.where()));
  const bool derived = io::is_range_safety_value(name);
  if (derived) {
    io::located(column, [&] { io::check_range_safety_value(name, c.range_safety); });
    c.derived_names.push_back(name);
  }
  if (const ConfigNode* path = entry.find("path")) {
    if (derived) throw InputError(path->where(), "a range-safety value has no path extreme");
    o.kind = Output::Kind::path;
    o.path.label = o.name;
    o.path.column = name;
    o.path.sense = path->as_one_of({"max", "min"}) == "max" ? trajopt::ConstraintSense::at_most
                                                            : trajopt::ConstraintSense::at_least;
    for (const std::string& p : io::read_names(entry, "phases")) {
      if (phases.count(p) == 0) throw InputError(entry.at("phases").where(), "no phase " + p);
      o.path.phases.push_back(p);
    }
    if (entry.has("at")) throw InputError(entry.at("at").where(), "a path extreme has no 'at'");
    return o;
  }
  o.value = {name, read_instant(entry.find("at"), phases), derived};
  return o;
}

std::size_t output_index(const std::vector<Output>& outputs, const ConfigNode& name) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].name == name.as_string()) return i;
  }
  throw InputError(name.where(), fmt::format("no output named '{}'", name.as_string()));
}

std::uint64_t read_seed(const ConfigNode& node) {
  const std::string& text = node.as_string();
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw InputError(node.where(), "expected a seed: an integer from 0 to 2^64 - 1");
  }
  return seed;
}

void read_counts(const ConfigNode& root, const CampaignOverrides& o, Campaign& c) {
  long long samples = 0;
  if (o.samples) {
    samples = *o.samples;
    if (samples < 1) throw InputError("--samples", "expected at least one sample");
  } else {
    const ConfigNode& n = root.at("samples", "the number of samples");
    samples = n.as_int();
    if (samples < 1) throw InputError(n.where(), "expected at least one sample");
  }
  c.samples = static_cast<std::size_t>(samples);
  c.seed = o.seed ? *o.seed : read_seed(root.at("seed", "an integer seed"));
  if (o.seed) root.ignore("seed");
  if (o.samples) root.ignore("samples");
}

/// The nominal flight's parts that reach the ground, in separation order.
std::vector<std::string> landing_parts(const Campaign& c) {
  const io::MissionBuild build = io::build_mission_parts(c.mission_tree, c.shared.get());
  sim::RunOptions options;
  options.keep_checkpoints = true;
  const sim::RunResult run = sim::run_mission(sim::FlightModel(build.mission), options);
  std::vector<std::string> parts;
  const safety::RangeSafetyConfig pass = impacts_only(c.range_safety);
  for (const safety::PartImpact& p : safety::analyse_run(*build.mission, run, pass).impacts) {
    if (p.impact.exists) parts.push_back(p.part);
  }
  return parts;
}

void add_impacts(const ConfigNode& root, Campaign& c) {
  const bool wanted = root.get_or("impacts", c.range_safety.enabled && c.range_safety.impacts);
  if (!wanted) return;
  c.impact_parts = landing_parts(c);
  for (const std::string& part : c.impact_parts) {
    for (const bool lat : {true, false}) {
      Output o;
      o.name = fmt::format("impact.{}.{}", part, lat ? "latitude" : "longitude");
      o.kind = lat ? Output::Kind::impact_latitude : Output::Kind::impact_longitude;
      o.part = part;
      o.unit = {"deg", constants::k_deg};
      c.outputs.push_back(o);
    }
  }
  c.run_options.keep_checkpoints = true;
}

void read_mission(const ConfigNode& root, Campaign& c) {
  const ConfigNode& mission = root.at("mission", "the mission file the campaign flies");
  c.mission_file = mission.as_path();
  c.mission_tree = io::load_config(c.mission_file, {}, mission.where());
  // `runs:` as in problem files: the dof, and keys set before dispersing (a top-level `set:`
  // would apply to the campaign file itself, config_loader.hpp).
  const ConfigNode* runs = root.find("runs");
  if (runs == nullptr) return;
  if (const ConfigNode* dof = runs->find("dof")) {
    if (dof->as_int() != 3 && dof->as_int() != 6) throw InputError(dof->where(), "expected 3 or 6");
    io::node_at_path(c.mission_tree, "simulation.dof", dof->where()).merge(*dof);
  }
  if (const ConfigNode* set = runs->find("set")) {
    for (const ConfigNode& entry : set->entries()) {
      io::node_at_path(c.mission_tree, entry.name(), entry.where()).merge(entry);
      entry.mark_used();
    }
  }
}

void read_dispersions(const ConfigNode& root, Campaign& c) {
  for (const ConfigNode& entry : root.at("dispersions", "a list of dispersions").items()) {
    Dispersion d = read_dispersion(entry, c.mission_tree);
    for (const Dispersion& other : c.dispersions) {
      if (other.name == d.name || other.key == d.key) {
        throw InputError(entry.where(), fmt::format("the key {} (or name {}) is dispersed twice",
                                                    d.key, d.name));
      }
    }
    c.dispersions.push_back(std::move(d));
  }
  std::vector<montecarlo::CorrelationGroup> groups;
  std::vector<montecarlo::Distribution> distributions;
  for (const Dispersion& d : c.dispersions) distributions.push_back(d.distribution);
  const ConfigNode* correlations = root.find("correlations");
  if (correlations != nullptr) {
    for (const ConfigNode& g : correlations->items()) groups.push_back(read_group(g, c.dispersions));
  }
  c.sampler = io::located(correlations != nullptr ? *correlations : root, [&] {
    return std::make_shared<const montecarlo::Sampler>(std::move(distributions), std::move(groups));
  });
}

void read_outputs(const ConfigNode& root, Campaign& c) {
  std::set<std::string> phases;
  for (const ConfigNode& p : c.mission_tree.at("phases").items()) {
    if (const ConfigNode* name = p.find("name")) phases.insert(name->as_string());
  }
  for (const ConfigNode& entry : root.at("outputs", "a list of outputs").items()) {
    Output o = read_output(entry, phases, c);
    if (std::any_of(c.outputs.begin(), c.outputs.end(), [&](const Output& x) { return x.name == o.name; })) {
      throw InputError(entry.where(), "two outputs named " + o.name);
    }
    c.outputs.push_back(std::move(o));
  }
}

void read_ellipses(const ConfigNode& root, Campaign& c) {
  const ConfigNode* list = root.find("ellipses");
  if (list == nullptr) return;
  for (const ConfigNode& e : list->items()) {
    EllipsePair p;
    p.x = output_index(c.outputs, e.at("x", "an output name"));
    p.y = output_index(c.outputs, e.at("y", "an output name"));
    p.name = e.get_or("name", c.outputs[p.x].name + "/" + c.outputs[p.y].name);
    c.ellipses.push_back(p);
  }
}

/// The columns kept between events: those the path extremes read; whole rows when a
/// range-safety value is read (its pass reads the IIP of every row).
void choose_run_options(Campaign& c) {
  c.run_options.grid_columns.emplace();
  for (const Output& o : c.outputs) {
    if (o.kind == Output::Kind::path) c.run_options.grid_columns->push_back(sim::column_index(o.path.column));
  }
  if (!c.derived_names.empty()) c.run_options.grid_columns.reset();
}

}  // namespace

Campaign load_campaign(const std::filesystem::path& file, const CampaignOverrides& overrides) {
  const ConfigNode root = io::load_config(file);
  root.ignore("name");
  root.ignore("description");
  Campaign c;
  c.file = file;
  read_counts(root, overrides, c);
  read_mission(root, c);
  c.range_safety = io::build_mission_parts(c.mission_tree, c.shared.get()).range_safety;
  read_dispersions(root, c);
  read_outputs(root, c);
  read_ellipses(root, c);
  add_impacts(root, c);
  root.require_all_used();
  choose_run_options(c);
  SampleFlight nominal(c);
  const std::vector<double> zeros(c.dispersions.size(), 0.0);
  const SampleRecord r = nominal.fly_offsets(0, zeros);
  c.nominal_outputs = r.outputs;
  c.nominal_status = to_string(r.status);
  return c;
}

}  // namespace simspace::campaign
