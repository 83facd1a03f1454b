// Shared helpers of the test suite: the scalar list, tolerances per scalar,
// and the reference cases read from examples/cases through the host reader.
#ifndef CHUTEDYN_TESTS_TEST_SUPPORT_HPP
#define CHUTEDYN_TESTS_TEST_SUPPORT_HPP

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>
#include <type_traits>

#include "case_file.hpp"
#include "chutedyn/analysis.hpp"

namespace chutedyn::test {

using Scalars = ::testing::Types<float, double>;
// TYPED_TEST_SUITE(Name, Scalars, ): the empty third argument keeps clang's
// -Wpedantic quiet about an empty variadic macro argument list.

template <typename Scalar>
constexpr bool is_float = std::is_same_v<Scalar, float>;

// True if two scalars, or two states, hold the same bits (a NaN equals
// itself, -0 is not 0).
template <typename S, typename = std::enable_if_t<std::is_floating_point_v<S>>>
bool same_bits(S a, S b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
template <typename S>
bool same_bits(const StateVector<S>& a, const StateVector<S>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(S) * kStateSize) == 0;
}

inline std::string case_path(const std::string& name) {
  return std::string(CHUTEDYN_SOURCE_DIR) + "/examples/cases/" + name;
}

// The parameters, table and initial state of a reference case, for Scalar.
template <typename Scalar>
struct ReferenceCase {
  host::Case spec;
  Parameters<Scalar> params;
  AeroTableData<Scalar> table;
  InitialState<Scalar> initial;
};

template <typename Scalar>
ReferenceCase<Scalar> load_reference(const std::string& file) {
  ReferenceCase<Scalar> r;
  std::string error;
  if (!host::load_case(case_path(file), r.spec, error)) {
    ADD_FAILURE() << error;
    return r;
  }
  r.params = host::make_parameters<Scalar>(r.spec);
  EXPECT_EQ(host::make_table<Scalar>(r.spec, r.table), Status::ok);
  r.initial = host::make_initial_state<Scalar>(r.spec);
  return r;
}

// The same, loaded once for the program's life: for a model or simulator
// that outlives the function that initialised it (they keep a view of the
// table).
template <typename Scalar>
const ReferenceCase<Scalar>& lasting_reference(const std::string& file) {
  static std::map<std::string, ReferenceCase<Scalar>> loaded;
  auto found = loaded.find(file);
  if (found == loaded.end()) found = loaded.emplace(file, load_reference<Scalar>(file)).first;
  return found->second;
}

// A physically plain set of parameters for analytic tests (no file).
template <typename Scalar>
Parameters<Scalar> plain_parameters() {
  Parameters<Scalar> p;
  p.canopy.nominal_diameter_m = Scalar(7.32);
  p.canopy.inflated_diameter_m = Scalar(4.9776);
  p.canopy.apex_to_centroid_m = Scalar(1.2444);
  p.canopy.mass_kg = Scalar(8);
  p.canopy.inertia_equatorial_kg_m2 = Scalar(12);
  p.canopy.inertia_axial_kg_m2 = Scalar(20);
  p.payload.mass_kg = Scalar(100);
  p.payload.distance_m = Scalar(4.5);
  p.payload.drag_coefficient = Scalar(0.9);
  p.payload.reference_area_m2 = Scalar(0.25);
  p.payload.inertia_equatorial_kg_m2 = Scalar(8);
  p.payload.inertia_axial_kg_m2 = Scalar(2);
  return p;
}

// A valid two-point table (for tests where aerodynamics do not matter).
// One for the program's life: a simulator keeps a view of its table.
template <typename Scalar>
const AeroTableData<Scalar>& plain_table() {
  static const AeroTableData<Scalar> table = [] {
    AeroTableData<Scalar> t;
    EXPECT_EQ(t.add_point(Scalar(0), Scalar(0), Scalar(0.8), Scalar(0)), Status::ok);
    EXPECT_EQ(t.add_point(kPi<Scalar> / Scalar(2), Scalar(0), Scalar(0.3), Scalar(0)), Status::ok);
    return t;
  }();
  return table;
}

// A simulator that takes any case: every option of the parameters and
// either kind of aerodynamic data (model/options.hpp's SelectableModel).
template <typename Scalar, class Wind = StillAir<Scalar>, AttitudeForm Form = AttitudeForm::euler>
using AnySimulator = Simulator<Scalar, Wind, Form, Abm4, SelectableModel>;

// The mass properties a model computes from p (the mass matrix's air at
// the origin's density, as the model's density policy takes it).
template <typename Scalar>
MassProperties<Scalar> mass_properties_of(const Parameters<Scalar>& p) {
  Parameters<Scalar> for_mass = p;
  for_mass.environment.air_density_kg_m3 = SelectableDensity<Scalar>::mass_density(p);
  MassProperties<Scalar> m;
  EXPECT_EQ(m.compute(for_mass), Status::ok);
  return m;
}

template <typename Scalar>
double d(Scalar x) {
  return static_cast<double>(x);
}

}  // namespace chutedyn::test

#endif  // CHUTEDYN_TESTS_TEST_SUPPORT_HPP
