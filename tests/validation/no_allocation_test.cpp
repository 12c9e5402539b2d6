// No heap allocation inside a step of a flight: the right-hand side (every block of a phase)
// and the integrators' steps, counted by a replacement of the global operator new in this
// executable. Measured in a phase of the SLV-3 example (the gravity turn: US76, wind, rocket
// aerodynamics, solid motor, attitude control) in 6-DOF and 3-DOF, with rk4 and dopri5.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "simspace/io/mission_loader.hpp"
#include "simspace/ode/stepper.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace_testing.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer brings its own allocator, which a replaced operator new would bypass for
// part of the program: the count is taken in the other builds only.
constexpr bool k_counting_available = false;
#else
constexpr bool k_counting_available = true;

// Out of line: inlined into its callers, GCC's -Wmismatched-new-delete would see free() of a
// pointer from operator new (which is malloc here: the pair matches).
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace simspace {
namespace {

/// Allocations made by `work`.
template <typename Work>
long allocations_of(Work&& work) {
  g_allocations = 0;
  g_counting = true;
  work();
  g_counting = false;
  return g_allocations.load();
}

constexpr double k_eval_time_s = 30.0;  // in the gravity turn (phase 3), near max q

struct Slv3AtThirtySeconds {
  explicit Slv3AtThirtySeconds(std::vector<std::string> overrides) {
    const auto source = testing::source_dir() / "examples/slv3/mission.yaml";
    std::vector<std::string> stop = overrides;
    stop.push_back("simulation.max_time=30 s");
    const sim::RunResult r = sim::run_mission(sim::FlightModel(io::load_mission(source, stop)));
    EXPECT_EQ(r.reason, sim::StopReason::max_time) << r.message;
    x = r.final_state;
    phase_start_s = r.events.at(1).t_s;
    model = std::make_unique<sim::FlightModel>(io::load_mission(source, overrides));
    ds = std::make_unique<sim::DiscreteState>(*model->mission().vehicle);
    ds->begin_phase(2, phase_start_s, Mat3::Identity());
    ds->ignite(model->mission().vehicle->motor_index("stage1_motor"), 0.0);
    phase = std::make_unique<sim::PhaseComputation>(*model, model->mission().phases[2], *ds);
  }
  VecX x;
  double phase_start_s = 0.0;
  std::unique_ptr<sim::FlightModel> model;
  std::unique_ptr<sim::DiscreteState> ds;
  std::unique_ptr<sim::PhaseComputation> phase;
};

/// Where the counted allocation goes, so that the compiler cannot elide it.
std::vector<double>* volatile g_sink = nullptr;

TEST(NoAllocation, TheCounterCountsAnAllocation) {
  if (!k_counting_available) GTEST_SKIP() << "AddressSanitizer build: allocations not counted";
  const long n = allocations_of([] { g_sink = new std::vector<double>(16, 1.0); });
  delete g_sink;
  EXPECT_EQ(n, 2);  // the vector object and its buffer
}

TEST(NoAllocation, RightHandSideAndStepsOfAFlightPhase) {
  if (!k_counting_available) GTEST_SKIP() << "AddressSanitizer build: allocations not counted";
  for (const std::vector<std::string>& overrides :
       {std::vector<std::string>{}, std::vector<std::string>{"simulation.dof=3"}}) {
    const Slv3AtThirtySeconds f(overrides);
    sim::FlightSystem system(*f.model);
    system.set_phase(f.phase.get(), f.phase_start_s);
    VecX dxdt = VecX::Zero(system.dimension());
    system.derivatives(k_eval_time_s, f.x, dxdt);  // first use: anything lazy is built
    const long rhs = allocations_of([&] {
      for (int i = 0; i < 100; ++i) system.derivatives(k_eval_time_s + 1e-3 * i, f.x, dxdt);
    });
    EXPECT_EQ(rhs, 0) << "derivatives, " << (overrides.empty() ? "6-DOF" : "3-DOF");
    for (const char* method : {"rk4", "dopri5"}) {
      ode::StepperOptions opts;
      opts.step_s = 0.01;
      opts.abs_tol = 1e-6;
      opts.rel_tol = 1e-6;
      auto stepper = ode::make_stepper(method, opts);
      stepper->initialize(system, k_eval_time_s, f.x);
      const double t_limit = k_eval_time_s + 2.0;  // within the gravity turn
      stepper->step(system, t_limit);
      const long steps = allocations_of([&] {
        for (int i = 0; i < 50 && stepper->t() < t_limit; ++i) stepper->step(system, t_limit);
      });
      EXPECT_EQ(steps, 0) << method << ", " << (overrides.empty() ? "6-DOF" : "3-DOF");
    }
  }
}

}  // namespace
}  // namespace simspace
