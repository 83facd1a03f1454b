// Every check of Parameters::validate() and AeroTableData::validate(), each
// giving the status that names its field.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <limits>
#include <vector>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class ParametersTest : public ::testing::Test {};
TYPED_TEST_SUITE(ParametersTest, Scalars, );

template <typename Scalar>
struct Mutation {
  const char* what;
  std::function<void(Parameters<Scalar>&)> apply;
  Status expected;
};

TYPED_TEST(ParametersTest, ReferenceParametersAreValid) {
  EXPECT_EQ(plain_parameters<TypeParam>().validate(), Status::ok);
}

TYPED_TEST(ParametersTest, EachBadFieldIsNamed) {
  using S = TypeParam;
  using P = Parameters<S>;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  const std::vector<Mutation<S>> cases = {
      {"zero nominal diameter", [](P& p) { p.canopy.nominal_diameter_m = 0; },
       Status::canopy_nominal_diameter_invalid},
      {"NaN nominal diameter", [&](P& p) { p.canopy.nominal_diameter_m = nan; },
       Status::canopy_nominal_diameter_invalid},
      {"zero inflated diameter", [](P& p) { p.canopy.inflated_diameter_m = 0; },
       Status::canopy_inflated_diameter_invalid},
      {"negative apex distance", [](P& p) { p.canopy.apex_to_centroid_m = -1; },
       Status::canopy_apex_to_centroid_invalid},
      {"beta zero", [](P& p) { p.canopy.ellipsoid_axis_ratio = 0; },
       Status::canopy_axis_ratio_invalid},
      {"beta above one", [](P& p) { p.canopy.ellipsoid_axis_ratio = S(1.01); },
       Status::canopy_axis_ratio_invalid},
      {"negative canopy mass", [](P& p) { p.canopy.mass_kg = -1; }, Status::canopy_mass_invalid},
      {"infinite canopy mass", [&](P& p) { p.canopy.mass_kg = inf; }, Status::canopy_mass_invalid},
      {"negative canopy inertia", [](P& p) { p.canopy.inertia_equatorial_kg_m2 = -1; },
       Status::canopy_inertia_equatorial_invalid},
      {"negative canopy axial inertia", [](P& p) { p.canopy.inertia_axial_kg_m2 = -1; },
       Status::canopy_inertia_axial_invalid},
      {"negative override coefficient",
       [](P& p) {
         p.canopy.override_apparent_mass = true;
         p.canopy.apparent_mass = {S(0.3), S(-1), S(0.3), S(0)};
       },
       Status::apparent_mass_override_invalid},
      {"negative payload mass", [](P& p) { p.payload.mass_kg = -100; },
       Status::payload_mass_invalid},
      {"negative payload distance", [](P& p) { p.payload.distance_m = -1; },
       Status::payload_distance_invalid},
      {"negative payload CD", [](P& p) { p.payload.drag_coefficient = -1; },
       Status::payload_drag_coefficient_invalid},
      {"NaN payload area", [&](P& p) { p.payload.reference_area_m2 = nan; },
       Status::payload_reference_area_invalid},
      {"negative payload inertia", [](P& p) { p.payload.inertia_equatorial_kg_m2 = -1; },
       Status::payload_inertia_equatorial_invalid},
      {"negative payload axial inertia", [](P& p) { p.payload.inertia_axial_kg_m2 = -1; },
       Status::payload_inertia_axial_invalid},
      {"negative density", [](P& p) { p.environment.air_density_kg_m3 = -1; },
       Status::air_density_invalid},
      {"NaN gravity", [&](P& p) { p.environment.gravity_m_s2 = nan; }, Status::gravity_invalid},
      {"no mass at all",
       [](P& p) {
         p.canopy.mass_kg = 0;
         p.payload.mass_kg = 0;
       },
       Status::total_mass_not_positive},
      // A point payload far from a canopy with no inertia and no air: the
      // (U, Q) block m*I - A3^2 = m_c*m_p*l^2 + ... vanishes when m_c = 0 and
      // every own inertia is zero, i.e. M1 I2 = A3^2.
      {"M1 I2 <= A3^2",
       [](P& p) {
         p.environment.air_density_kg_m3 = 0;
         p.canopy.mass_kg = 0;
         p.canopy.inertia_equatorial_kg_m2 = 0;
         p.payload.inertia_equatorial_kg_m2 = 0;
       },
       Status::pitch_coupling_singular},
      {"I3 = 0",
       [](P& p) {
         p.environment.air_density_kg_m3 = 0;
         p.canopy.inertia_axial_kg_m2 = 0;
         p.payload.inertia_axial_kg_m2 = 0;
       },
       Status::axial_inertia_not_positive},
  };
  for (const auto& c : cases) {
    Parameters<S> p = plain_parameters<S>();
    c.apply(p);
    EXPECT_EQ(p.validate(), c.expected) << c.what << ": got " << status_name(p.validate());
    // And the model refuses them with the same status.
    Model<S> m;
    EXPECT_EQ(m.init(p, plain_table<S>()), c.expected) << c.what;
    EXPECT_FALSE(m.initialised());
  }
}

TYPED_TEST(ParametersTest, StatusNamesNameTheField) {
  EXPECT_NE(std::strstr(status_name(Status::canopy_mass_invalid), "canopy.mass"), nullptr);
  EXPECT_NE(std::strstr(status_name(Status::payload_distance_invalid), "payload.distance"),
            nullptr);
  EXPECT_NE(std::strstr(status_name(Status::pitch_coupling_singular), "M1*I2 <= A3^2"), nullptr);
  EXPECT_NE(std::strstr(status_name(Status::table_not_monotonic), "canopy.aero_table"), nullptr);
  // Every enumerator has its own text.
  for (int i = 0; i <= static_cast<int>(Status::time_not_on_grid); ++i) {
    EXPECT_STRNE(status_name(static_cast<Status>(i)), "unknown status") << i;
  }
}

template <typename Scalar>
AeroTableData<Scalar> table_from_degrees(std::initializer_list<double> alphas) {
  AeroTableData<Scalar> t;
  for (double a : alphas)
    EXPECT_EQ(t.add_point(deg_to_rad(static_cast<Scalar>(a)), Scalar(0), Scalar(0.5), Scalar(0)),
              Status::ok);
  return t;
}

TYPED_TEST(ParametersTest, TableChecks) {
  using S = TypeParam;
  EXPECT_EQ(table_from_degrees<S>({0, 45, 90}).validate(), Status::ok);
  EXPECT_EQ(table_from_degrees<S>({0, 90, 180}).validate(), Status::ok);
  EXPECT_EQ(table_from_degrees<S>({0}).validate(), Status::table_too_short);
  EXPECT_EQ(table_from_degrees<S>({}).validate(), Status::table_too_short);
  EXPECT_EQ(table_from_degrees<S>({5, 45, 90}).validate(), Status::table_start_not_zero);
  EXPECT_EQ(table_from_degrees<S>({0, 50, 45, 90}).validate(), Status::table_not_monotonic);
  EXPECT_EQ(table_from_degrees<S>({0, 45, 45, 90}).validate(), Status::table_not_monotonic);
  EXPECT_EQ(table_from_degrees<S>({0, 45, 80}).validate(), Status::table_end_below_90_deg);
  EXPECT_EQ(table_from_degrees<S>({0, 90, 200}).validate(), Status::table_end_above_180_deg);
  auto t = table_from_degrees<S>({0, 45, 90});
  t.cd[1] = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(t.validate(), Status::table_value_not_finite);
  // Each column on its own: a non-finite angle, lift and moment too.
  for (int column = 0; column < 4; ++column) {
    auto u = table_from_degrees<S>({0, 45, 90});
    S* values[] = {u.alpha_rad, u.cl, u.cd, u.cm_apex};
    values[column][2] = std::numeric_limits<S>::infinity();
    EXPECT_EQ(u.validate(), Status::table_value_not_finite) << "column " << column;
  }
  // A count beyond the capacity (a caller's write) is refused before any
  // array is read.
  auto long_count = table_from_degrees<S>({0, 45, 90});
  long_count.count = kTableCapacity + 1;
  EXPECT_EQ(long_count.validate(), Status::table_too_long);
  // Finite points whose derived coefficients overflow the scalar: a drag
  // coefficient near its largest value (CN = CL cos + CD sin adds two such
  // terms), and a steep segment (the slope divides by the angle step).
  const S top = std::numeric_limits<S>::max();
  AeroTableData<S> overflowing;  // CN at 45 deg: (CL + CD) / sqrt(2) = 1.41 top
  ASSERT_EQ(overflowing.add_point(S(0), S(0), S(1), S(0)), Status::ok);
  ASSERT_EQ(overflowing.add_point(deg_to_rad(S(45)), top, top, S(0)), Status::ok);
  ASSERT_EQ(overflowing.add_point(deg_to_rad(S(90)), S(0), S(1), S(0)), Status::ok);
  EXPECT_EQ(overflowing.validate(), Status::table_value_not_finite);
  AeroTableData<S> steep;  // CD from 0 to a quarter of the largest value in 5 deg
  ASSERT_EQ(steep.add_point(S(0), S(0), S(0), S(0)), Status::ok);
  ASSERT_EQ(steep.add_point(deg_to_rad(S(5)), S(0), top / S(4), S(0)), Status::ok);
  ASSERT_EQ(steep.add_point(deg_to_rad(S(90)), S(0), S(1), S(0)), Status::ok);
  EXPECT_EQ(steep.validate(), Status::table_value_not_finite);
  AeroTableData<S> full;
  for (std::size_t i = 0; i < kTableCapacity; ++i)
    ASSERT_EQ(full.add_point(S(i), S(0), S(1), S(0)), Status::ok);
  EXPECT_EQ(full.add_point(S(0), S(0), S(1), S(0)), Status::table_too_long);
  // The paper's 19 points fit.
  EXPECT_GE(kTableCapacity, 19u);
  // The model refuses a bad table with its status.
  Model<S> m;
  const AeroTableData<S> unordered = table_from_degrees<S>({0, 50, 45, 90});
  EXPECT_EQ(m.init(plain_parameters<S>(), unordered), Status::table_not_monotonic);
}

// The simulator reads the coefficients add_point derived (AeroTableData is
// a view): an array written directly afterwards, in any of the four inputs
// or the count, is refused instead of flown with stale coefficients.
TYPED_TEST(ParametersTest, TableWrittenOutsideAddPointIsRefused) {
  using S = TypeParam;
  const AeroTableData<S> good = table_from_degrees<S>({0, 45, 90});
  ASSERT_EQ(good.validate(), Status::ok);
  for (int field = 0; field < 4; ++field) {
    AeroTableData<S> t = good;
    S* arrays[] = {t.alpha_rad, t.cl, t.cd, t.cm_apex};
    arrays[field][1] += S(0.01);
    EXPECT_EQ(t.validate(), Status::table_changed_outside_add_point) << field;
    Model<S> m;
    EXPECT_EQ(m.init(plain_parameters<S>(), t), Status::table_changed_outside_add_point) << field;
  }
  // A count raised over points never added (their coefficients all zero).
  AeroTableData<S> longer = good;
  longer.alpha_rad[3] = deg_to_rad(S(135));
  longer.cd[3] = S(0.5);
  longer.count = 4;
  EXPECT_EQ(longer.validate(), Status::table_changed_outside_add_point);
  // A count lowered keeps what add_point derived: still valid.
  AeroTableData<S> wide = table_from_degrees<S>({0, 90, 120});
  wide.count = 2;
  EXPECT_EQ(wide.validate(), Status::ok);
  // A copy is as good as the original.
  const AeroTableData<S> copy = good;
  EXPECT_EQ(copy.validate(), Status::ok);
}

}  // namespace
}  // namespace chutedyn::test
