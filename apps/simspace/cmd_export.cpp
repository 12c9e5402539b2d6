/// `simspace export-dml`: a vehicle's aerodynamic models and mass properties as DAVE-ML.

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/dave_ml_export.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/io/vehicle_loader.hpp"

namespace simspace::app {
namespace {

struct ExportOptions {
  std::string file;
  std::string dir;
};

}  // namespace

void register_export_command(CLI::App& app) {
  auto opts = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export-dml",
      "Write a vehicle's aerodynamic models and mass properties as DAVE-ML files "
      "and a vehicle file that reads them (docs/dave-ml.md)");
  cmd->add_option("vehicle", opts->file, "Vehicle or mission file with a vehicle: section")
      ->required();
  cmd->add_option("-o,--output", opts->dir, "Output folder")->required();
  cmd->callback([opts] {
    const io::ConfigNode root = io::load_config(opts->file);
    const io::VehicleModels models = io::read_vehicle(root.at("vehicle", "the vehicle section"));
    io::prepare_output_dir(opts->dir, "-o");
    io::export_dave_ml(models, opts->dir);
    fmt::print("{}: wrote {}\n", opts->file,
               (std::filesystem::path(opts->dir) / "vehicle.yaml").string());
  });
}

}  // namespace simspace::app
