/// _montecarlo, which simspace.montecarlo wraps: a campaign file flown on the threads of this
/// process (docs/montecarlo.md), its samples.csv, statistics.json and maps written as
/// `simspace montecarlo` writes them.

#include <pybind11/stl.h>

#include <filesystem>
#include <string>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "simspace/campaign/campaign_loader.hpp"
#include "simspace/campaign/campaign_outputs.hpp"
#include "simspace/campaign/campaign_runner.hpp"
#include "simspace/campaign/cluster.hpp"
#include "simspace/core/error.hpp"

namespace py = pybind11;

namespace simspace::python {
namespace {

py::dict montecarlo(const std::string& file, const std::string& out_dir, long long samples,
                    long long seed, int threads, bool resume) {
  campaign::CampaignOverrides overrides;
  if (samples >= 0) overrides.samples = samples;
  if (seed >= 0) overrides.seed = static_cast<unsigned long long>(seed);
  const campaign::Campaign c = campaign::load_campaign(file, overrides);
  const campaign::Cluster cluster;  // one process: Python is not started by mpirun
  const campaign::RunnerOptions options{out_dir, threads, resume, true};
  campaign::CampaignRun run;
  {
    py::gil_scoped_release release;
    run = campaign::run_campaign(c, options, cluster);
  }
  const campaign::CampaignFiles files =
      campaign::write_campaign_outputs(out_dir, c, run, cluster.size());
  py::dict out;
  out["statistics"] = to_python(files.statistics);
  out["flown"] = run.flown;
  out["resumed"] = run.resumed;
  out["wall_time_s"] = run.wall_time_s;
  py::list paths;
  for (const std::filesystem::path& p : files.paths) paths.append(p.string());
  out["paths"] = paths;
  return out;
}

}  // namespace

void bind_montecarlo(py::module_& m) {
  m.def("_montecarlo", &montecarlo, py::arg("campaign"), py::arg("out_dir"),
        py::arg("samples") = -1, py::arg("seed") = -1, py::arg("threads") = 0,
        py::arg("resume") = false,
        "Flies a campaign file's samples on this process's threads (0: all cores) and writes "
        "its outputs into out_dir; returns its statistics (the content of statistics.json), "
        "the samples flown and resumed, the wall time and the paths written.");
}

}  // namespace simspace::python
