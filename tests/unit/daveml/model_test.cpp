// daveml::Model: reading DAVE-ML, the compiled program against values worked out by hand,
// check data, the NESC models, and the errors of malformed files (file, line, element).

#include "simspace/daveml/model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "simspace/daveml/document_reader.hpp"
#include "simspace_testing.hpp"

namespace simspace::daveml {
namespace {

/// Results that are one or two roundings from the hand value.
constexpr double k_rounding = 1e-14;

std::string dave(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
         "<fileHeader name=\"test model\"><creationDate date=\"2026-01-01\"/>"
         "<fileVersion>1</fileVersion><description>A test</description></fileHeader>\n" +
         body + "</DAVEfunc>\n";
}

std::string math(const std::string& expression) {
  return "<calculation><math xmlns=\"http://www.w3.org/1998/Math/MathML\">" + expression +
         "</math></calculation>";
}

std::string var(const std::string& id, const std::string& units, const std::string& inner = "",
                const std::string& initial = "") {
  return "<variableDef name=\"" + id + "\" varID=\"" + id + "\" units=\"" + units + "\"" +
         (initial.empty() ? "" : " initialValue=\"" + initial + "\"") + ">" + inner +
         "</variableDef>\n";
}

Model compile_text(const std::string& xml) {
  return Model::compile(parse_document(xml, "t.dml"));
}

/// The 1-based line of the first occurrence of `marker` in `text`.
int line_of(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

double value_of(const Model& m, const std::string& id,
                const std::vector<std::pair<std::string, double>>& inputs) {
  std::vector<std::pair<std::uint32_t, double>> in;
  for (const auto& [name, v] : inputs) in.emplace_back(m.find(name)->slot, v);
  return m.evaluate(in)[m.find(id)->slot];
}

TEST(DaveMlModel, CalculationsFollowMathMl) {
  const std::string ci = "<ci>x</ci><ci>y</ci>";
  const auto apply = [&](const std::string& op) {
    return "<apply><" + op + "/>" + ci + "</apply>";
  };
  const std::string xml =
      dave(var("x", "nd") + var("y", "nd") +
           var("sum", "nd", math("<apply><plus/><ci>x</ci><ci>y</ci><cn>1</cn></apply>")) +
           var("neg", "nd", math("<apply><minus/><ci>x</ci></apply>")) +
           var("diff", "nd", math(apply("minus"))) + var("prod", "nd", math(apply("times"))) +
           var("quot", "nd", math(apply("divide"))) + var("pow", "nd", math(apply("power"))) +
           var("root", "nd", math("<apply><sqrt/><apply><abs/><ci>neg</ci></apply></apply>")) +
           var("trig", "nd",
               math("<apply><plus/><apply><sin/><ci>x</ci></apply><apply><cos/><ci>x</ci></apply>"
                    "<apply><tan/><ci>y</ci></apply></apply>")) +
           var("angle", "rad", math(apply("arctan"))) + var("lo", "nd", math(apply("min"))) +
           var("hi", "nd", math(apply("max"))) + var("alias", "nd", math("<ci>hi</ci>")) +
           var("seven", "nd", math("<cn>7</cn>")) +
           var("pick", "nd",
               math("<piecewise><piece><cn>10</cn><apply><and/>" + apply("lt") + apply("geq") +
                    "</apply></piece><piece><cn>20</cn><apply><or/>" + apply("gt") + apply("eq") +
                    "</apply></piece><otherwise><cn>30</cn></otherwise></piecewise>")));
  const Model m = compile_text(xml);
  const double x = 2.5, y = -0.75;
  const auto at = [&](const std::string& id, double xv, double yv) {
    return value_of(m, id, {{"x", xv}, {"y", yv}});
  };
  EXPECT_DOUBLE_EQ(at("sum", x, y), x + y + 1.0);
  EXPECT_DOUBLE_EQ(at("neg", x, y), -x);
  EXPECT_DOUBLE_EQ(at("diff", x, y), x - y);
  EXPECT_DOUBLE_EQ(at("prod", x, y), x * y);
  EXPECT_DOUBLE_EQ(at("quot", x, y), x / y);
  EXPECT_DOUBLE_EQ(at("pow", x, y), std::pow(x, y));
  EXPECT_DOUBLE_EQ(at("root", x, y), std::sqrt(x));
  EXPECT_NEAR(at("trig", x, y), std::sin(x) + std::cos(x) + std::tan(y), k_rounding);
  EXPECT_DOUBLE_EQ(at("angle", x, y),
                   std::atan2(x, y));  // arctan of two operands is atan2(first, second)
  EXPECT_DOUBLE_EQ(at("lo", x, y), y);
  EXPECT_DOUBLE_EQ(at("hi", x, y), x);
  EXPECT_DOUBLE_EQ(at("alias", x, y), x);  // a variable defined as another shares its value
  EXPECT_EQ(at("seven", x, y), 7.0);
  // x < y && x >= y never holds; x > y -> 20; x == y -> 20; x < y -> 30.
  EXPECT_EQ(at("pick", 3.0, 1.0), 20.0);
  EXPECT_EQ(at("pick", 1.0, 1.0), 20.0);
  EXPECT_EQ(at("pick", 1.0, 3.0), 30.0);
}

/// A model with a 1-D table (clamped to [min, max] inside its breakpoints), a 2-D table and,
/// optionally, check data.
std::string table_model(const std::string& cl_data, const std::string& checks) {
  return dave(
      var("alpha", "deg") + var("mach", "nd") + var("CL", "nd") + var("CD", "nd") +
      "<breakpointDef bpID=\"A\" units=\"deg\"><bpVals>-10, 0, 10, 20</bpVals></breakpointDef>\n"
      "<breakpointDef bpID=\"M\" units=\"nd\"><bpVals>0.5 1.5</bpVals></breakpointDef>\n"
      "<griddedTableDef gtID=\"CL_t\"><breakpointRefs><bpRef bpID=\"A\"/></breakpointRefs>"
      "<dataTable>" +
      cl_data +
      "</dataTable></griddedTableDef>\n"
      "<function name=\"CL_fn\"><independentVarRef varID=\"alpha\" min=\"-5\" max=\"15\" "
      "extrapolate=\"neither\"/><dependentVarRef varID=\"CL\"/><functionDefn>"
      "<griddedTableRef gtID=\"CL_t\"/></functionDefn></function>\n"
      "<function name=\"CD_fn\"><independentVarRef varID=\"mach\" extrapolate=\"both\"/>"
      "<independentVarRef varID=\"alpha\"/><dependentVarRef varID=\"CD\"/><functionDefn>"
      "<griddedTableDef><breakpointRefs><bpRef bpID=\"M\"/><bpRef bpID=\"A\"/></breakpointRefs>"
      "<dataTable>0.1 0.2 0.3 0.4\n 0.5 0.6 0.7 0.8</dataTable></griddedTableDef>"
      "</functionDefn></function>\n" +
      checks);
}

const std::string k_cl_data = "-1.0, 0.0, 1.0, 1.5";

TEST(DaveMlModel, TablesInterpolateClampAndExtrapolateAsDeclared) {
  const Model m = compile_text(table_model(k_cl_data, ""));
  const auto cl = [&](double a) { return value_of(m, "CL", {{"alpha", a}, {"mach", 1.0}}); };
  EXPECT_NEAR(cl(5.0), 0.5, k_rounding);
  EXPECT_NEAR(cl(-7.0), -0.5, k_rounding);  // min = -5 limits the input
  EXPECT_NEAR(cl(30.0), 1.25, k_rounding);  // max = 15
  const auto cd = [&](double mach, double a) {
    return value_of(m, "CD", {{"alpha", a}, {"mach", mach}});
  };
  // Bilinear: at mach 1 (midway) and alpha 5 (midway between 0.2/0.3 and 0.6/0.7).
  EXPECT_NEAR(cd(1.0, 5.0), 0.45, k_rounding);
  // Mach extrapolates (both): slope 0.4 per unit Mach at alpha 5 -> 0.65 + 0.4 * 0.5.
  EXPECT_NEAR(cd(2.0, 5.0), 0.85, k_rounding);
  // Alpha does not (neither): held at the 20 deg column, 0.4 / 0.8.
  EXPECT_NEAR(cd(0.5, 40.0), 0.4, k_rounding);
}

std::string check_shot(const std::string& name, double alpha, double cl) {
  return "<staticShot name=\"" + name +
         "\"><checkInputs>"
         "<signal><signalName>alpha</signalName><signalUnits>deg</signalUnits><signalValue>" +
         std::to_string(alpha) +
         "</signalValue></signal>"
         "<signal><signalName>mach</signalName><signalUnits>nd</signalUnits>"
         "<signalValue>1.0</signalValue></signal></checkInputs><checkOutputs>"
         "<signal><signalName>CL</signalName><signalUnits>nd</signalUnits><signalValue>" +
         std::to_string(cl) +
         "</signalValue><tol>1e-6</tol></signal>"
         "</checkOutputs></staticShot>\n";
}

const std::string k_checks = "<checkData>\n" + check_shot("zero alpha", 0.0, 0.0) +
                             check_shot("five degrees", 5.0, 0.5) +
                             check_shot("clamped", 30.0, 1.25) + "</checkData>\n";

TEST(DaveMlModel, CheckDataPass) {
  const Model m = compile_text(table_model(k_cl_data, k_checks));
  EXPECT_EQ(m.check_shot_count(), 3u);
}

TEST(DaveMlModel, ChangedTableEntryFailsItsCheckShotNamingIt) {
  // The 10 deg entry 1.0 -> 1.1 moves CL(5 deg) to 0.55 and CL(15 deg) to 1.3: the first
  // failing shot is "five degrees".
  const std::string xml = table_model("-1.0, 0.0, 1.1, 1.5", k_checks);
  try {
    (void)compile_text(xml);
    FAIL() << "a changed table passed its check data";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "t.dml");
    EXPECT_EQ(e.where().line, line_of(xml, "<staticShot name=\"five degrees\""));
    EXPECT_NE(e.message().find("five degrees"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("CL"), std::string::npos) << e.what();
  }
}

/// Compiling `xml` throws an InputError at t.dml, at the line of `marker`, whose text has
/// `what`.
void expect_error(const std::string& xml, const std::string& marker, const std::string& what) {
  try {
    (void)compile_text(xml);
    FAIL() << "no error for " << what;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "t.dml") << e.what();
    EXPECT_EQ(e.where().line, line_of(xml, marker)) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(DaveMlModel, MissingBreakpointsAreAnErrorAtTheTable) {
  std::string xml = table_model(k_cl_data, "");
  xml.replace(xml.find("<bpRef bpID=\"A\"/></breakpointRefs><dataTable>-1"), 17,
              "<bpRef bpID=\"Q\"/>");
  expect_error(xml, "<griddedTableDef gtID=\"CL_t\"", "unknown breakpoint set (bpID) 'Q'");
}

TEST(DaveMlModel, TableOfTheWrongSizeIsAnErrorAtTheTable) {
  const std::string xml = table_model("-1.0, 0.0, 1.0", "");
  expect_error(xml, "<griddedTableDef gtID=\"CL_t\"", "has 3 value(s) but its breakpoints make 4");
}

TEST(DaveMlModel, UnknownMathMlElementIsAnErrorAtTheElement) {
  const std::string xml =
      dave(var("x", "nd") + var("y", "nd",
                                math("<apply><plus/><ci>x</ci>\n<csymbol>g</csymbol>"
                                     "</apply>")));
  expect_error(xml, "<csymbol>", "unknown MathML element <csymbol>");
  const std::string op =
      dave(var("x", "nd") + var("y", "nd", math("<apply>\n<cot/><ci>x</ci></apply>")));
  expect_error(op, "<cot/>", "unknown MathML operator <cot/>");
}

TEST(DaveMlModel, VarIdCycleIsAnErrorNamingTheCycle) {
  const std::string xml = dave(var("a", "nd", math("<apply><plus/><ci>b</ci><cn>1</cn></apply>")) +
                               var("b", "nd", math("<apply><times/><ci>a</ci><cn>2</cn></apply>")));
  expect_error(xml, "varID=\"a\"", "a cycle of varIDs: a -> b -> a");
}

TEST(DaveMlModel, UnknownVarIdAndMalformedXmlAreErrors) {
  expect_error(dave(var("y", "nd", math("<apply><abs/><ci>nowhere</ci></apply>"))), "<ci>nowhere",
               "unknown varID 'nowhere'");
  try {
    (void)compile_text(dave(var("y", "nd") + "<variableDef varID=\"z\" units=\"nd\">"));
    ADD_FAILURE() << "no error for malformed XML";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "t.dml");
    EXPECT_GT(e.where().line, 0);
    EXPECT_NE(e.message().find("malformed XML"), std::string::npos) << e.what();
  }
  const std::string ungridded = dave("<ungriddedTableDef utID=\"u\"/>\n");
  expect_error(ungridded, "<ungriddedTableDef", "ungridded tables are not supported");
}

TEST(DaveMlModel, FileHeaderIsKept) {
  const Model m = compile_text(table_model(k_cl_data, ""));
  EXPECT_EQ(m.header().name, "test model");
  EXPECT_EQ(m.header().creation_date, "2026-01-01");
  EXPECT_EQ(m.header().description, "A test");
}

// ---- The NESC models -----------------------------------------------------------------------

std::filesystem::path nesc(const std::string& file) {
  return testing::validation_dir() / "nesc/models" / file;
}

TEST(DaveMlNescModels, BrickDampingIsClpTimesPbOver2V) {
  SIMSPACE_REQUIRE_VALIDATION_FILE(nesc("brick_aero.dml"));
  const Model m = Model::load(nesc("brick_aero.dml"));
  EXPECT_EQ(m.header().name, "Example brick aerodynamic model");
  // Cl = CLP p b / 2V + CLR r b / 2V with CLP = -1, CLR = 0, b = 0.33333 ft.
  const std::vector<std::pair<std::string, double>> in{
      {"VRW", 100.0}, {"PB", 0.3}, {"QB", -0.2}, {"RB", 0.5}};
  EXPECT_NEAR(value_of(m, "Cl", in), -0.3 * 0.33333 / 200.0, k_rounding);
  EXPECT_NEAR(value_of(m, "Cm", in), 0.2 * 0.66667 / 200.0, k_rounding);
  EXPECT_NEAR(value_of(m, "Cn", in), -0.5 * 0.33333 / 200.0, k_rounding);
  EXPECT_EQ(value_of(m, "CD", in), 0.01);
  // Three divisions by 2 VRW, one product: 3 x (times, divide) + 1 shared product + Cl (3) +
  // Cm (1) + Cn (3) = 14 instructions, no copies.
  EXPECT_EQ(m.program().instructions().size(), 14u);
}

TEST(DaveMlNescModels, TwoStageModelsGiveTheirTablesAndStraightLines) {
  const std::string dir = "two-stage_package/";
  SIMSPACE_REQUIRE_VALIDATION_FILE(nesc(dir + "twostage_aero.dml"));
  const Model aero = Model::load(nesc(dir + "twostage_aero.dml"));
  // CL(3 deg) between 0.24 (2 deg) and 0.49 (4 deg); held at 1.6 beyond 10 deg.
  EXPECT_NEAR(value_of(aero, "totalCoefficientOfLift", {{"alpha", 3.0}, {"beta", 0.0}}), 0.365,
              k_rounding);
  EXPECT_NEAR(value_of(aero, "totalCoefficientOfLift", {{"alpha", 14.0}, {"beta", 0.0}}), 1.6,
              k_rounding);
  // CD of alphaT = sqrt(3^2 + 4^2) = 5 deg: between 0.25 (4) and 0.31 (6).
  EXPECT_NEAR(value_of(aero, "totalCoefficientOfDrag", {{"alpha", 3.0}, {"beta", 4.0}}), 0.28,
              k_rounding);

  const Model inertia = Model::load(nesc(dir + "twostage_inertia.dml"));
  const std::vector<std::pair<std::string, double>> half{
      {"stagedFlag", 0.0}, {"stg1fuelUsed", 90000.0}, {"stg2fuelUsed", 0.0}};
  EXPECT_NEAR(value_of(inertia, "XMASS", half), 224000.0, 1e-9);
  EXPECT_NEAR(value_of(inertia, "DXCG", half), 16.91879 - (9.421642 + 0.5 * (16.91879 - 9.421642)),
              k_rounding * 20.0);
  const std::vector<std::pair<std::string, double>> staged{
      {"stagedFlag", 1.0}, {"stg1fuelUsed", 0.0}, {"stg2fuelUsed", 80000.0}};
  EXPECT_NEAR(value_of(inertia, "XMASS", staged), 19000.0, 1e-9);

  const Model prop = Model::load(nesc(dir + "twostage_prop.dml"));
  const std::vector<std::pair<std::string, double>> first{{"stg1firing", 1.0}, {"stg2firing", 0.0}};
  EXPECT_EQ(value_of(prop, "thrust", first), 17e6);
  EXPECT_DOUBLE_EQ(value_of(prop, "mdot", first), 17e6 / (360.0 * 9.8066));
  EXPECT_EQ(value_of(prop, "thrust", {{"stg1firing", 0.0}, {"stg2firing", 0.0}}), 0.0);
}

}  // namespace
}  // namespace simspace::daveml
