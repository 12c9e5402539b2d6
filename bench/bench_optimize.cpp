/// Speed of the optimisation levels on the examples of examples/optimize/: level 1 (analytic
/// staging) and level 2 (staging with losses iterated with the HSTE trajectory; the trajectory
/// NLP of the SLV-3-class maximum-payload problem on the 3-DOF simulator, by the method of
/// multipliers and by NLopt's SLSQP). Counters: simulator runs and the optimum found. The cost
/// of one NLP evaluation is split into building the mission from its tree and flying it.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "simspace/hste/sizing_study.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/io/sizing_study.hpp"
#include "simspace/trajopt/mission_nlp.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = simspace::io;
namespace hste = simspace::hste;
namespace trajopt = simspace::trajopt;
namespace sim = simspace::sim;

fs::path example(const std::string& name) {
  return fs::path(SIMSPACE_SOURCE_DIR) / "examples" / "optimize" / name;
}

std::shared_ptr<io::MissionProblem> problem(const std::string& name) {
  const fs::path file = example(name);
  const io::ConfigNode root = io::load_config(file);
  return io::load_mission_problem(root, file);
}

std::shared_ptr<io::MissionProblem> slv3_problem() { return problem("slv3_max_payload.yaml"); }

std::vector<double> initial_values(const io::MissionProblem& p) {
  std::vector<double> v;
  for (const trajopt::DesignVariable& d : p.nlp.variables) v.push_back(d.initial);
  return v;
}

/// Building the mission from its tree with the design values written in (per NLP evaluation).
void BM_Level2_BuildMission(benchmark::State& state) {
  const auto p = slv3_problem();
  const std::vector<double> v = initial_values(*p);
  for (auto _ : state) {
    benchmark::DoNotOptimize(io::build_with_values(*p, v));
  }
}
BENCHMARK(BM_Level2_BuildMission)->Unit(benchmark::kMillisecond);

/// Applying a design vector through the parameter handles (io::MissionParameters), as a
/// finite-difference step of one variable does: `arg` is the variable perturbed (1: the kick
/// angle, a phase key: that phase is built again; 0: the payload, a vehicle key: the mission is
/// built again from its tree).
void BM_Level2_ApplyDesignVector(benchmark::State& state) {
  const auto p = slv3_problem();
  std::vector<double> a = initial_values(*p);
  std::vector<double> b = a;
  b[static_cast<std::size_t>(state.range(0))] *= 1.0 + 1e-6;
  bool flip = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p->parameters->apply(flip ? a : b));
    flip = !flip;
  }
}
BENCHMARK(BM_Level2_ApplyDesignVector)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

/// Flying it once in 3-DOF with the problem's run settings (per NLP evaluation).
void BM_Level2_FlyMission(benchmark::State& state) {
  const auto p = slv3_problem();
  const sim::FlightModel model(io::build_with_values(*p, initial_values(*p)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::run_mission(model));
  }
}
BENCHMARK(BM_Level2_FlyMission)->Unit(benchmark::kMillisecond);

void solve(benchmark::State& state, const std::string& method,
           const std::string& name = "slv3_max_payload.yaml") {
  const auto p = problem(name);
  trajopt::MissionNlpOptions o = p->options;
  o.method = method;
  o.threads = static_cast<int>(state.range(0));
  trajopt::MissionNlpResult r;
  for (auto _ : state) {
    r = trajopt::solve_mission_nlp(p->nlp, o);
  }
  state.counters["runs"] = r.simulations;
  state.counters["resumed_runs"] = r.resumed_simulations;
  state.counters["threads"] = o.threads;
  state.counters["payload_kg"] = r.best.objective;
  state.counters["converged"] = r.converged ? 1 : 0;
}

/// The SLV-3 maximum-payload NLP by the method of multipliers (inner BFGS). The argument of
/// each solve is its thread count.
void BM_Level2_Slv3_Multipliers(benchmark::State& state) { solve(state, "multipliers"); }
BENCHMARK(BM_Level2_Slv3_Multipliers)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

/// The same problem by NLopt's SLSQP directly (the problem file's own solver).
void BM_Level2_Slv3_Slsqp(benchmark::State& state) { solve(state, "nlopt:LD_SLSQP"); }
BENCHMARK(BM_Level2_Slv3_Slsqp)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

/// Level 3's start (paper §3.3 i): the method of multipliers from the SLSQP optimum, with the
/// multipliers estimated there by least squares (arg 1) or started at zero (arg 0), inner
/// BFGS or (second arg 1) the sensitivity-directed search of §3.3.
void BM_Level3_Slv3_FromTheSlsqpOptimum(benchmark::State& state) {
  const auto p = slv3_problem();
  trajopt::MissionNlpOptions slsqp = p->options;
  slsqp.method = "nlopt:LD_SLSQP";
  const trajopt::MissionNlpResult start = trajopt::solve_mission_nlp(p->nlp, slsqp);
  trajopt::MissionNlp from = p->nlp;
  for (std::size_t i = 0; i < from.variables.size(); ++i) {
    from.variables[i].initial = start.values_si[i];
  }
  trajopt::MissionNlpOptions o = p->options;
  o.method = "multipliers";
  o.multipliers.least_squares_start = state.range(0) == 1;
  o.minimiser = state.range(1) == 1 ? "sensitivity_directed" : "bfgs";
  o.threads = 1;
  trajopt::MissionNlpResult r;
  for (auto _ : state) r = trajopt::solve_mission_nlp(from, o);
  state.counters["runs"] = r.simulations;
  state.counters["payload_kg"] = r.best.objective;
  state.counters["converged"] = r.converged ? 1 : 0;
}
BENCHMARK(BM_Level3_Slv3_FromTheSlsqpOptimum)
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

/// Strap-on boosters, two burns, a, e, i and RAAN targets: the Delta II 7920-class problem
/// (eleven variables) by SLSQP, its own solver.
void BM_Level2_Delta2_Slsqp(benchmark::State& state) {
  solve(state, "nlopt:LD_SLSQP", "delta2_max_payload.yaml");
}
BENCHMARK(BM_Level2_Delta2_Slsqp)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

/// 35 variables: a 17-node yaw and pitch table of the Delta II second stage's first burn and
/// its duration (delta2_steering_table.yaml), by SLSQP.
void BM_Level2_Delta2_SteeringTable_Slsqp(benchmark::State& state) {
  solve(state, "nlopt:LD_SLSQP", "delta2_steering_table.yaml");
}
BENCHMARK(BM_Level2_Delta2_SteeringTable_Slsqp)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

/// One 3-DOF run of the Delta II mission with the problem's run settings.
void BM_Level2_Delta2_FlyMission(benchmark::State& state) {
  const auto p = problem("delta2_max_payload.yaml");
  const sim::FlightModel model(io::build_with_values(*p, initial_values(*p)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::run_mission(model));
  }
}
BENCHMARK(BM_Level2_Delta2_FlyMission)->Unit(benchmark::kMillisecond);

void sizing(benchmark::State& state, const std::string& name, int level) {
  const fs::path file = example(name);
  const fs::path out = fs::temp_directory_path() / "simspace_bench_sizing";
  std::ostream discard(nullptr);
  for (auto _ : state) {
    const io::ConfigNode root = io::load_config(file);
    const hste::SizingStudy study = io::read_sizing_study(root.at("staging"), level);
    benchmark::DoNotOptimize(
        io::write_sizing_study(study, hste::run_sizing_study(study), out, discard));
  }
}

/// Level 1: analytic minimum-lift-off-mass staging (two stages).
void BM_Level1_Staging(benchmark::State& state) { sizing(state, "staging_two_stage.yaml", 1); }
BENCHMARK(BM_Level1_Staging)->Unit(benchmark::kMicrosecond);

/// Level 2: staging with losses iterated with the HSTE trajectory.
void BM_Level2_StagingWithLosses(benchmark::State& state) {
  sizing(state, "sizing_level2.yaml", 2);
}
BENCHMARK(BM_Level2_StagingWithLosses)->Unit(benchmark::kMillisecond);

}  // namespace
