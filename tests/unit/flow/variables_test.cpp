#include "simspace/flow/variables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"

namespace simspace::flow {
namespace {

/// A small flight-like registry: a scalar, a vector, a quaternion and a matrix.
VariableRegistry make_registry() {
  VariableRegistry r;
  r.add("alt_m", 1, "m", "geodetic altitude");
  r.add("v_rel_body_m_s", 3, "m/s", "air-relative velocity, body axes");
  r.add("q_body_wrt_eci", 4, "1", "attitude quaternion, scalar first");
  r.add("inertia_body_kg_m2", 9, "kg m^2", "inertia tensor about the centre of mass, body axes");
  return r;
}

TEST(VariableRegistry, OffsetsAreContiguousInDeclarationOrder) {
  const VariableRegistry r = make_registry();
  ASSERT_EQ(r.count(), 4u);
  EXPECT_EQ(r.total_size(), 1u + 3u + 4u + 9u);
  const std::vector<std::size_t> expected_offsets{0, 1, 4, 8};
  for (std::size_t i = 0; i < r.count(); ++i) {
    EXPECT_EQ(r.offset(VarId{i}), expected_offsets[i]) << i;
  }
  EXPECT_EQ(r.size(VarId{2}), 4u);
  EXPECT_EQ(r.name(VarId{1}), "v_rel_body_m_s");
  EXPECT_EQ(r.unit(VarId{3}), "kg m^2");
  EXPECT_EQ(r.description(VarId{0}), "geodetic altitude");
}

TEST(VariableRegistry, IterationVisitsVariablesInDeclarationOrder) {
  const VariableRegistry r = make_registry();
  std::vector<std::string> names;
  for (const VariableInfo& v : r) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"alt_m", "v_rel_body_m_s", "q_body_wrt_eci",
                                             "inertia_body_kg_m2"}));
}

TEST(VariableRegistry, FindReturnsTheDeclaredId) {
  const VariableRegistry r = make_registry();
  EXPECT_EQ(r.find("q_body_wrt_eci"), VarId{2});
  EXPECT_TRUE(r.contains("alt_m"));
  EXPECT_FALSE(r.contains("alt"));
}

TEST(VariableRegistry, UnknownNameSuggestsTheClosest) {
  const VariableRegistry r = make_registry();
  try {
    r.find("v_rel_bdy_m_s");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "v_rel_bdy_m_s");
    EXPECT_NE(e.message().find("did you mean 'v_rel_body_m_s'"), std::string::npos) << e.message();
  }
}

TEST(VariableRegistry, UnknownNameInEmptyRegistryHasNoSuggestion) {
  const VariableRegistry r;
  try {
    r.find("alt_m");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message().find("did you mean"), std::string::npos) << e.message();
  }
}

TEST(VariableRegistry, RejectsDuplicateNamesBadSizesAndBadNames) {
  VariableRegistry r = make_registry();
  try {
    r.add("alt_m", 1, "m", "again");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "alt_m");
  }
  EXPECT_THROW(r.add("mass_kg", 0, "kg", "vehicle mass"), InputError);
  EXPECT_THROW(r.add("mass_kg", -3, "kg", "vehicle mass"), InputError);
  EXPECT_THROW(r.add("", 1, "kg", "no name"), InputError);
  EXPECT_THROW(r.add("mass kg", 1, "kg", "white space"), InputError);
  EXPECT_EQ(r.count(), 4u) << "a rejected declaration must not be added";
}

TEST(VariableRegistry, ForeignIdIsAnError) {
  const VariableRegistry r = make_registry();
  EXPECT_THROW(r.name(VarId{4}), InputError);
  EXPECT_THROW(r.offset(VarId{}), InputError);
}

TEST(Workspace, SizedFromTheRegistryAndStartsAsNaN) {
  const VariableRegistry r = make_registry();
  const Workspace ws(r);
  EXPECT_EQ(ws.count(), r.count());
  ASSERT_EQ(ws.total_size(), r.total_size());
  for (const double x : ws.values()) EXPECT_TRUE(std::isnan(x));
}

TEST(Workspace, ViewsAliasTheirSlotsOfTheFlatArray) {
  const VariableRegistry r = make_registry();
  Workspace ws(r);
  const double* const data = ws.values().data();
  ws.scalar(r.find("alt_m")) = 1234.5;
  const std::span<double> v = ws.view(r.find("v_rel_body_m_s"));
  ASSERT_EQ(v.size(), 3u);
  v[0] = 1.0;
  v[1] = 2.0;
  v[2] = 3.0;
  const std::span<double> q = ws.view(r.find("q_body_wrt_eci"));
  ASSERT_EQ(q.size(), 4u);
  q[3] = 0.5;
  EXPECT_EQ(ws.values()[0], 1234.5);
  EXPECT_EQ(ws.values()[1], 1.0);
  EXPECT_EQ(ws.values()[3], 3.0);
  EXPECT_EQ(ws.values()[7], 0.5);
  EXPECT_TRUE(std::isnan(ws.values()[8])) << "writing one variable must not touch the next";
  EXPECT_EQ(v.data(), data + 1);
  EXPECT_EQ(ws.values().data(), data) << "accessors must not reallocate the array";
  const Workspace& cws = ws;
  EXPECT_EQ(cws.scalar(VarId{0}), 1234.5);
  EXPECT_EQ(cws.view(VarId{1})[1], 2.0);
}

TEST(Workspace, ScalarAccessToAVectorOrForeignIdIsAnError) {
  const VariableRegistry r = make_registry();
  Workspace ws(r);
  EXPECT_THROW(ws.scalar(r.find("v_rel_body_m_s")), InputError);
  EXPECT_THROW(ws.view(VarId{17}), InputError);
}

TEST(Workspace, OutlivesItsRegistryAndCopiesIndependently) {
  Workspace a = [] { return Workspace(make_registry()); }();
  a.scalar(VarId{0}) = 7.0;
  Workspace b = a;
  b.scalar(VarId{0}) = 8.0;
  EXPECT_EQ(a.scalar(VarId{0}), 7.0);
  EXPECT_EQ(b.scalar(VarId{0}), 8.0);
}

}  // namespace
}  // namespace simspace::flow
