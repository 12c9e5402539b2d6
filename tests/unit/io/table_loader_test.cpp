/// Tables read from CSV files (io/table_loader.hpp): parsed columns are kept for the process,
/// keyed on the file's text, so that a rebuilt mission reads its tables once and a file that
/// changed on disk is read again.

#include "simspace/io/table_loader.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::trunc);
  out << text;
}

std::vector<Column> read_curve(const std::filesystem::path& yaml) {
  const ConfigNode root = load_config(yaml);
  const std::array<ColumnSpec, 2> specs{ColumnSpec{"time", Dim::time},
                                        ColumnSpec{"thrust", Dim::force}};
  return read_columns(root.at("curve"), specs);
}

TEST(CsvTable, AFileChangedOnDiskIsReadAgainAndTheSameFileGivesTheSameColumns) {
  const std::filesystem::path dir = testing::test_scratch_dir("simspace_table_loader");
  const std::filesystem::path yaml = dir / "table.yaml";
  write(yaml, "curve: {file: curve.csv}\n");
  write(dir / "curve.csv", "time [s],thrust [kN]\n0,10\n2,20\n");
  const std::vector<Column> first = read_curve(yaml);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[1].values_si, (std::vector<double>{10e3, 20e3}));
  EXPECT_EQ(first[1].where[1].line, 3);
  const std::vector<Column> again = read_curve(yaml);
  EXPECT_EQ(again[1].values_si, first[1].values_si);
  EXPECT_EQ(again[0].units, first[0].units);
  // The same size, another value: read again, not the kept columns.
  write(dir / "curve.csv", "time [s],thrust [kN]\n0,10\n2,30\n");
  EXPECT_EQ(read_curve(yaml)[1].values_si, (std::vector<double>{10e3, 30e3}));
  // A bad file is reported every time, not kept.
  write(dir / "curve.csv", "time [s],thrust [kN]\n0,10\n2,-5 x\n");
  EXPECT_THROW(read_curve(yaml), InputError);
  EXPECT_THROW(read_curve(yaml), InputError);
}

}  // namespace
}  // namespace simspace::io
