#include "simspace/daveml/writer.hpp"

#include <fmt/format.h>

#include <fstream>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/core/text.hpp"

namespace simspace::daveml {
namespace {

std::string numbers(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += fmt::format("{}{}", i == 0 ? "" : ", ", values[i]);
  }
  return out;
}

}  // namespace

std::string ci(std::string_view var_id) {
  return fmt::format("<ci>{}</ci>", var_id);
}

std::string cn(double value) {
  return fmt::format("<cn>{}</cn>", value);
}

std::string apply(std::string_view op, std::initializer_list<std::string> args) {
  std::string out = fmt::format("<apply><{}/>", op);
  for (const std::string& a : args) out += a;
  return out + "</apply>";
}

Writer::Writer(std::string name, std::string description)
    : name_(std::move(name)), description_(std::move(description)) {}

void Writer::constant(const std::string& var_id, std::string_view units, double value) {
  variables_ += fmt::format(
      "  <variableDef name=\"{0}\" varID=\"{0}\" units=\"{1}\" initialValue=\"{2}\">"
      "<isOutput/></variableDef>\n",
      var_id, units, value);
}

void Writer::input(const std::string& var_id, std::string_view units) {
  variables_ += fmt::format(
      "  <variableDef name=\"{0}\" varID=\"{0}\" units=\"{1}\"><isInput/></variableDef>\n", var_id,
      units);
}

void Writer::calculation(const std::string& var_id, std::string_view units,
                         const std::string& mathml) {
  variables_ += fmt::format(
      "  <variableDef name=\"{0}\" varID=\"{0}\" units=\"{1}\">\n    <calculation><math "
      "xmlns=\"http://www.w3.org/1998/Math/MathML\">{2}</math></calculation>\n"
      "    <isOutput/>\n  </variableDef>\n",
      var_id, units, mathml);
}

void Writer::table(const std::string& var_id, std::string_view units,
                   const std::vector<WrittenAxis>& axes, const std::vector<double>& data) {
  variables_ += fmt::format(
      "  <variableDef name=\"{0}\" varID=\"{0}\" units=\"{1}\"><isOutput/></variableDef>\n", var_id,
      units);
  std::string refs;
  std::string independents;
  for (const WrittenAxis& a : axes) {
    const std::string bp_id = fmt::format("BP{}", ++breakpoint_sets_);
    breakpoints_ += fmt::format(
        "  <breakpointDef name=\"{0}\" bpID=\"{0}\" units=\"{1}\"><bpVals>{2}</bpVals>"
        "</breakpointDef>\n",
        bp_id, a.units, numbers(a.breakpoints));
    refs += fmt::format("<bpRef bpID=\"{}\"/>", bp_id);
    independents += fmt::format(
        "    <independentVarRef varID=\"{}\" extrapolate=\"{}\" interpolationType=\"{}\"/>\n",
        a.var_id, a.extrapolate ? "both" : "neither", a.floor ? "floor" : "linear");
  }
  functions_ += fmt::format(
      "  <function name=\"{0}_fn\">\n{1}    <dependentVarRef varID=\"{0}\"/>\n"
      "    <functionDefn name=\"{0}_defn\"><griddedTableDef name=\"{0}_table\">"
      "<breakpointRefs>{2}</breakpointRefs>\n      <dataTable>{3}</dataTable>"
      "</griddedTableDef></functionDefn>\n  </function>\n",
      var_id, independents, refs, numbers(data));
}

std::string Writer::xml() const {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
      "  <fileHeader name=\"{}\">\n    <author name=\"simspace export-dml\"/>\n"
      "    <fileVersion>1</fileVersion>\n    <description>{}</description>\n  </fileHeader>\n"
      "{}{}{}</DAVEfunc>\n",
      xml_escaped(name_), xml_escaped(description_), variables_, breakpoints_, functions_);
}

void Writer::save(const std::filesystem::path& file) const {
  std::ofstream out(file);
  out << xml();
  if (!out) throw InputError(SourceLocation{file.string(), 0, ""}, "cannot write the file");
}

}  // namespace simspace::daveml
