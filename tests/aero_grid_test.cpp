// The two-angle aerodynamic grid (aero_grid.hpp). Limiting cases: the
// axisymmetric table sampled on the grid gives, at the grid's azimuths, the
// single-angle table's forces and moments to rounding (any incidence,
// mirrored range included), and between azimuths differs by no more than
// linear interpolation of cos and sin allows; a drop in the x-z plane, and
// one in the vertical plane at 45 deg (rotational invariance of the
// axisymmetric canopy), fly as with the single-angle table; mirror-image
// starts fly mirror-image drops with side-force data; a drive force along
// body x makes the stable canopy glide, at the trim the stability analysis
// predicts, with the aerodynamic force carrying the weight.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "chutedyn/analysis/stability.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename T>
class AeroGridTest : public ::testing::Test {};
TYPED_TEST_SUITE(AeroGridTest, Scalars, );

// The caller-owned arrays of a grid built from a single-angle table, with
// azimuth_count uniform azimuths from 0 to 180 deg.
template <typename S>
struct OwnedGrid {
  std::vector<S> alpha, azimuth;
  std::vector<AeroGridPoint<S>> points;

  OwnedGrid(const AeroTableData<S>& table, std::size_t azimuth_count)
      : alpha(table.alpha_rad, table.alpha_rad + table.count),
        azimuth(azimuth_count),
        points(table.count * azimuth_count) {
    for (std::size_t j = 0; j < azimuth_count; ++j)
      azimuth[j] = kPi<S> * static_cast<S>(j) / static_cast<S>(azimuth_count - 1);
    azimuth.back() = kPi<S>;
    EXPECT_EQ(axisymmetric_grid_points(table, azimuth.data(), azimuth_count, points.data()),
              Status::ok);
  }
  AeroGrid<S> view() const {
    return {alpha.data(), alpha.size(), azimuth.data(), azimuth.size(), points.data()};
  }
  AeroGridPoint<S>& at(std::size_t i, std::size_t j) { return points[i * azimuth.size() + j]; }
};

template <typename S>
S tolerance(double float_tol, double double_tol) {
  return static_cast<S>(is_float<S> ? float_tol : double_tol);
}

TYPED_TEST(AeroGridTest, InvalidGridsAreNamed) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  const OwnedGrid<S> good(ref.table, 13);
  EXPECT_EQ(good.view().validate(), Status::ok);
  const auto check = [&](auto change, Status expected, const char* what) {
    OwnedGrid<S> g = good;
    AeroGrid<S> v = g.view();
    change(g, v);
    EXPECT_EQ(v.validate(), expected) << what;
    Model<S, SelectableModel> model;
    EXPECT_EQ(model.init(ref.params, v), expected) << what;
    EXPECT_FALSE(model.initialised());
  };
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.points = nullptr; }, Status::aero_grid_shape_invalid,
        "no points");
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.azimuth_count = 1; }, Status::aero_grid_shape_invalid,
        "one azimuth");
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.alpha_count = kAeroGridAxisLimit + 1; },
        Status::aero_grid_shape_invalid, "too many angles");
  check([](OwnedGrid<S>& g,
           AeroGrid<S>&) { g.at(4, 5).cm_apex = std::numeric_limits<S>::quiet_NaN(); },
        Status::aero_grid_value_not_finite, "NaN coefficient");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.azimuth[3] = S(INFINITY); },
        Status::aero_grid_value_not_finite, "infinite azimuth");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.alpha[0] = deg_to_rad(S(1)); },
        Status::aero_grid_alpha_invalid, "alpha starts at 1 deg");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.alpha[6] = g.alpha[5]; },
        Status::aero_grid_alpha_invalid, "alpha repeated");
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.alpha_count = 10; },  // ends at 45 deg
        Status::aero_grid_alpha_invalid, "alpha ends below 90 deg");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.azimuth.back() = deg_to_rad(S(170)); },
        Status::aero_grid_azimuth_invalid, "azimuth ends at 170 deg");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { std::swap(g.azimuth[2], g.azimuth[3]); },
        Status::aero_grid_azimuth_invalid, "azimuth not increasing");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.at(0, 4).cx = S(0.01); },
        Status::aero_grid_pole_not_unique, "axial flow depends on the azimuth");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.at(7, 0).cy = S(0.01); },
        Status::aero_grid_not_plane_symmetric, "side force in the plane of symmetry");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.at(7, 12).cn_apex = S(0.01); },
        Status::aero_grid_not_plane_symmetric, "yawing moment at 180 deg");
  // Each condition of the shape, the values and the angles on its own.
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.alpha_rad = nullptr; },
        Status::aero_grid_shape_invalid, "no incidences");
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.azimuth_rad = nullptr; },
        Status::aero_grid_shape_invalid, "no azimuths");
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.alpha_count = 1; }, Status::aero_grid_shape_invalid,
        "one incidence");
  check([](OwnedGrid<S>&, AeroGrid<S>& v) { v.azimuth_count = kAeroGridAxisLimit + 1; },
        Status::aero_grid_shape_invalid, "too many azimuths");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.alpha[3] = std::numeric_limits<S>::quiet_NaN(); },
        Status::aero_grid_value_not_finite, "NaN incidence");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.alpha.back() = deg_to_rad(S(181)); },
        Status::aero_grid_alpha_invalid, "alpha ends beyond 180 deg");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.azimuth[0] = deg_to_rad(S(-1)); },
        Status::aero_grid_azimuth_invalid, "azimuth starts at -1 deg");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.at(0, 2).cn_apex = S(0.01); },
        Status::aero_grid_pole_not_unique, "yawing moment at alpha = 0 depends on the azimuth");
  check([](OwnedGrid<S>& g, AeroGrid<S>&) { g.at(5, 0).cl_apex = S(0.01); },
        Status::aero_grid_not_plane_symmetric, "rolling moment in the plane of symmetry");
  // A yawing moment off the plane of symmetry is what drive slots give.
  OwnedGrid<S> slots = good;
  slots.at(7, 3).cn_apex = S(0.01);
  EXPECT_EQ(slots.view().validate(), Status::ok);
  // The status names say what is wrong.
  EXPECT_NE(std::string(status_name(Status::aero_grid_pole_not_unique)).find("alpha = 0"),
            std::string::npos);
}

// The single-angle lookup's force and moment per q S0 (and D0), body axes.
template <typename S>
void single_angle(const AeroCoefficients<S>& aero, S alpha, S az, Vector3<S>& f, Vector3<S>& m) {
  const AeroSample<S> c = aero.lookup(alpha);
  const S ex = std::cos(az), ey = std::sin(az);
  f = Vector3<S>(-c.cn * ex, -c.cn * ey, -c.ct);
  m = Vector3<S>(c.cm * ey, -c.cm * ex, 0);
}

TYPED_TEST(AeroGridTest, AtItsAzimuthsTheAxisymmetricGridIsTheSingleAngleTable) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("flat-circular-still-air.json");
  const OwnedGrid<S> g(ref.table, 13);  // every 15 deg
  const S k = ref.params.canopy.apex_to_centroid_m / ref.params.canopy.nominal_diameter_m;
  AeroGridLookup<S> grid;
  ASSERT_EQ(grid.build(g.view(), k), Status::ok);
  AeroCoefficients<S> aero;
  ASSERT_EQ(aero.build(ref.table, k), Status::ok);
  const S tol = tolerance<S>(2e-6, 4e-15);
  double worst_between = 0, bound_between = 0;
  for (int ia = 0; ia <= 360; ++ia) {
    const S alpha = kPi<S> * static_cast<S>(ia) / S(360);  // 0..180 deg: mirrored beyond 90
    for (int iz = -48; iz <= 48; ++iz) {
      const S az = kPi<S> * static_cast<S>(iz) / S(48);  // every 3.75 deg, both signs
      Vector3<S> f, m;
      single_angle(aero, alpha, az, f, m);
      const AeroGridSample<S> c = grid.lookup(alpha, std::cos(az), std::sin(az));
      EXPECT_EQ(c.beyond_table, alpha > ref.table.alpha_rad[ref.table.count - 1]);
      const double err =
          d(std::max((c.force - f).cwiseAbs().maxCoeff(), (c.moment - m).cwiseAbs().maxCoeff()));
      if (iz % 4 == 0) {  // a grid azimuth
        EXPECT_LE(err, tol) << "alpha " << d(alpha) << " azimuth " << d(az);
      } else {
        // Linear interpolation of (cos, sin) across a 15 deg cell: the
        // chord lies within 1 - cos(7.5 deg) of the unit circle, so each
        // component is off by at most that times the amplitude (CN, or CM
        // about C).
        const AeroSample<S> s = aero.lookup(alpha);
        const double amplitude = std::max(std::abs(d(s.cn)), std::abs(d(s.cm)));
        const double bound = (1 - std::cos(d(kPi<S>) / 24)) * amplitude + d(tol);
        EXPECT_LE(err, bound) << "alpha " << d(alpha) << " azimuth " << d(az);
        worst_between = std::max(worst_between, err);
        bound_between = std::max(bound_between, bound);
      }
    }
  }
  // And the interpolation error is really there (the test can tell).
  EXPECT_GT(worst_between, 0.2 * bound_between);
}

// Evenly spaced angles are indexed directly, others searched: the same
// grid with a row and a column inserted at cell midpoints (values
// interpolated, so the bilinear surface is unchanged) makes both axes
// uneven, and every lookup agrees with the direct one to rounding.
TYPED_TEST(AeroGridTest, DirectAndSearchedIndexingAgree) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("flat-circular-still-air.json");
  const OwnedGrid<S> even(ref.table, 13);
  OwnedGrid<S> uneven = even;
  const std::size_t na = even.alpha.size(), nz = even.azimuth.size();
  uneven.alpha.insert(uneven.alpha.begin() + 2, (even.alpha[1] + even.alpha[2]) / S(2));
  uneven.azimuth.insert(uneven.azimuth.begin() + 5, (even.azimuth[4] + even.azimuth[5]) / S(2));
  uneven.points.assign((na + 1) * (nz + 1), AeroGridPoint<S>{});
  const auto source = [&](std::size_t i, std::size_t j) {  // even's point, or a midpoint
    const auto mid = [](const AeroGridPoint<S>& a, const AeroGridPoint<S>& b) {
      return AeroGridPoint<S>{(a.cx + b.cx) / S(2),           (a.cy + b.cy) / S(2),
                              (a.cz + b.cz) / S(2),           (a.cl_apex + b.cl_apex) / S(2),
                              (a.cm_apex + b.cm_apex) / S(2), (a.cn_apex + b.cn_apex) / S(2)};
    };
    const auto column = [&](std::size_t ei) {
      if (j < 5) return even.points[ei * nz + j];
      if (j > 5) return even.points[ei * nz + j - 1];
      return mid(even.points[ei * nz + 4], even.points[ei * nz + 5]);
    };
    if (i < 2) return column(i);
    if (i > 2) return column(i - 1);
    return mid(column(1), column(2));
  };
  for (std::size_t i = 0; i <= na; ++i)
    for (std::size_t j = 0; j <= nz; ++j)
      uneven.at(i, j) = source(i, j);
  AeroGridLookup<S> a, b;
  ASSERT_EQ(a.build(even.view(), S(0.17)), Status::ok);
  ASSERT_EQ(b.build(uneven.view(), S(0.17)), Status::ok);
  EXPECT_TRUE(a.uniform_alpha() && a.uniform_azimuth());
  EXPECT_FALSE(b.uniform_alpha() || b.uniform_azimuth());
  const S tol = tolerance<S>(5e-6, 1e-14);
  for (int ia = 0; ia <= 180; ++ia)
    for (int iz = -40; iz <= 40; ++iz) {
      const S alpha = kPi<S> * static_cast<S>(ia) / S(180);
      const S az = kPi<S> * static_cast<S>(iz) / S(40) + S(0.01);
      const AeroGridSample<S> p = a.lookup(alpha, std::cos(az), std::sin(az));
      const AeroGridSample<S> q = b.lookup(alpha, std::cos(az), std::sin(az));
      EXPECT_LE(d(std::max((p.force - q.force).cwiseAbs().maxCoeff(),
                           (p.moment - q.moment).cwiseAbs().maxCoeff())),
                d(tol))
          << "alpha " << d(alpha) << " azimuth " << d(az);
    }
}

template <typename S, class AeroData>
std::vector<StateVector<S>> fly(const Parameters<S>& p, const AeroData& data,
                                const InitialState<S>& x0, int steps, int every) {
  AnySimulator<S> sim;
  EXPECT_EQ(sim.init(p, data, x0, S(0.01)), Status::ok);
  std::vector<StateVector<S>> out{sim.state()};
  for (int i = 1; i <= steps; ++i) {
    const StepResult<S> r = sim.step();
    EXPECT_TRUE(r.ok()) << status_name(r.status);
    if (i % every == 0) out.push_back(sim.state());
  }
  return out;
}

TYPED_TEST(AeroGridTest, APlanarDropFliesAsWithTheSingleAngleTable) {
  using S = TypeParam;
  for (const char* file : {"aeroconical-still-air.json", "flat-circular-still-air.json"}) {
    const ReferenceCase<S> ref = load_reference<S>(file);
    const OwnedGrid<S> g(ref.table, 13);
    const auto a = fly(ref.params, ref.table, ref.initial, 3000, 100);
    const auto b = fly(ref.params, g.view(), ref.initial, 3000, 100);
    ASSERT_EQ(a.size(), b.size());
    const S tol = tolerance<S>(2e-3, 1e-9);
    for (std::size_t n = 0; n < a.size(); ++n)
      for (int i = 0; i < kStateSize; ++i)
        EXPECT_NEAR(d(a[n](i)), d(b[n](i)), d(tol) * (1 + std::abs(d(a[n](i)))))
            << file << " sample " << n << " state " << i;
  }
}

// The axisymmetric canopy swinging in the vertical plane at 45 deg to its
// x axis is the planar drop turned about the vertical: the same speeds,
// height and horizontal distance. With the grid (45 deg is one of its
// azimuths) and with the single-angle table alike.
TYPED_TEST(AeroGridTest, TheSwingAt45DegreesIsThePlanarSwingTurned) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  const OwnedGrid<S> g(ref.table, 5);  // 0, 45, 90, 135, 180 deg
  InitialState<S> planar = ref.initial;
  planar.theta_rad = 0;
  planar.u_m_s = S(6);  // a sideslip start from the vertical
  planar.w_m_s = S(20);
  InitialState<S> turned = planar;
  turned.u_m_s = planar.u_m_s * std::sqrt(S(0.5));
  turned.v_m_s = planar.u_m_s * std::sqrt(S(0.5));
  const auto a = fly(ref.params, ref.table, planar, 2000, 50);
  const auto b = fly(ref.params, g.view(), turned, 2000, 50);
  const auto c = fly(ref.params, ref.table, turned, 2000, 50);
  const S tol = tolerance<S>(2e-3, 1e-9);
  double swing = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    const StateVector<S>& p = a[n];
    for (const StateVector<S>* t : {&b[n], &c[n]}) {
      const StateVector<S>& y = *t;
      EXPECT_NEAR(d(y(state::u)), d(y(state::v)), d(tol) * 10) << n;  // stays at 45 deg
      EXPECT_NEAR(d(std::hypot(y(state::u), y(state::v))), std::abs(d(p(state::u))), d(tol) * 10)
          << n;
      EXPECT_NEAR(d(y(state::w)), d(p(state::w)), d(tol) * 20) << n;
      EXPECT_NEAR(d(std::hypot(y(state::p), y(state::q))), std::abs(d(p(state::q))), d(tol)) << n;
      EXPECT_NEAR(d(y(state::z1)), d(p(state::z1)), d(tol) * (1 + std::abs(d(p(state::z1))))) << n;
      EXPECT_NEAR(d(std::hypot(y(state::x1), y(state::y1))), std::abs(d(p(state::x1))),
                  d(tol) * (1 + std::abs(d(p(state::x1)))))
          << n;
    }
    swing = std::max(swing, std::abs(d(p(state::theta))));
  }
  EXPECT_GT(swing, 0.05);  // it really swings
}

// Side-force and yawing-moment data (odd in the azimuth, as drive slots
// give): a start mirrored in the x-z plane flies the mirrored drop.
TYPED_TEST(AeroGridTest, MirroredStartsFlyMirroredDrops) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  OwnedGrid<S> g(ref.table, 13);
  for (std::size_t i = 1; i < g.alpha.size(); ++i)
    for (std::size_t j = 0; j < g.azimuth.size(); ++j) {
      const S s = std::sin(g.azimuth[j]) * std::sin(g.alpha[i]);
      g.at(i, j).cy += S(0.05) * s;
      g.at(i, j).cn_apex += S(0.01) * s;
    }
  g.at(0, 0).cy = 0;  // sin(180 deg) rounding
  for (std::size_t i = 0; i < g.alpha.size(); ++i) {
    g.at(i, g.azimuth.size() - 1).cy = 0;
    g.at(i, g.azimuth.size() - 1).cn_apex = 0;
  }
  ASSERT_EQ(g.view().validate(), Status::ok);
  InitialState<S> right = ref.initial;
  right.phi_rad = deg_to_rad(S(20));
  right.v_m_s = S(3);
  right.r_rad_s = S(0.1);
  InitialState<S> left = right;
  left.phi_rad = -right.phi_rad;
  left.v_m_s = -right.v_m_s;
  left.r_rad_s = -right.r_rad_s;
  const auto a = fly(ref.params, g.view(), right, 2000, 100);
  const auto b = fly(ref.params, g.view(), left, 2000, 100);
  const S tol = tolerance<S>(1e-4, 1e-12);
  for (std::size_t n = 0; n < a.size(); ++n)
    for (int i = 0; i < kStateSize; ++i) {
      const bool odd = i == state::v || i == state::p || i == state::r || i == state::phi ||
                       i == state::psi || i == state::y1;
      EXPECT_NEAR(d(b[n](i)), (odd ? -1 : 1) * d(a[n](i)), d(tol) * (1 + std::abs(d(a[n](i)))))
          << "sample " << n << " state " << i;
    }
  // The side data turn the canopy: the heading changes by more than 5 deg.
  EXPECT_GT(std::abs(d(a.back()(state::psi) - a.front()(state::psi))), 0.087);
}

// A drive force along body x (the slots' jet, 0.04 q S0 at every
// incidence): the stable canopy, which descends vertically with the
// axisymmetric data, trims in a glide. The trim from the stability analysis
// (Newton on the steady equations) is where the simulated drop settles, and
// there the aerodynamic forces carry the weight.
TEST(AeroGrid, ADriveForceMakesTheStableCanopyGlideAtItsTrim) {
  const ReferenceCase<double> ref = load_reference<double>("aeroconical-still-air.json");
  OwnedGrid<double> g(ref.table, 13);
  for (auto& c : g.points)
    c.cx += 0.04;
  const auto trim_of = [&](const AeroGrid<double>& grid) {
    StabilityModel<double> model;
    EXPECT_EQ(model.init(ref.params, grid), Status::ok);
    Trim<double> trim;
    EXPECT_EQ(find_trim(model, 0.05, trim), Status::ok);
    return trim;
  };
  const Trim<double> vertical = trim_of(OwnedGrid<double>(ref.table, 13).view());
  EXPECT_NEAR(vertical.state(state::u), 0.0, 1e-9);
  const Trim<double> glide = trim_of(g.view());
  // Gliding toward body +x (the drive's direction), a few degrees off.
  EXPECT_GT(glide.state(state::u), 0.3);
  const double glide_angle = std::atan2(glide.horizontal_speed_m_s, glide.descent_rate_m_s);
  EXPECT_GT(glide_angle, 0.02);
  EXPECT_LT(glide_angle, 0.5);

  AnySimulator<double> sim;
  InitialState<double> x0 = ref.initial;
  ASSERT_EQ(sim.init(ref.params, g.view(), x0, 0.01), Status::ok);
  for (int i = 0; i < 6000; ++i)
    ASSERT_TRUE(sim.step().ok());  // 60 s
  const StateVector<double>& y = sim.state();
  for (int i : {state::u, state::w, state::q, state::theta})
    EXPECT_NEAR(y(i), glide.state(i), 1e-4 * (1 + std::abs(glide.state(i)))) << i;
  // Steady: the canopy's and the payload's air forces balance the weight
  // (the net force in the diagnostics is weight plus air forces).
  const Diagnostics<double>& diag = sim.diagnostics();
  const double weight = mass_properties_of(ref.params).body_mass_kg * 9.81;
  EXPECT_LT(diag.force_body_n.norm(), 1e-4 * weight);
}

TYPED_TEST(AeroGridTest, SnapshotsNeedTheSameGridValues) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  const OwnedGrid<S> g(ref.table, 13);
  const OwnedGrid<S> copy = g;  // the same values elsewhere in memory
  OwnedGrid<S> other = g;
  other.at(5, 5).cz += S(0.01);
  AnySimulator<S> a, b, c, single;
  ASSERT_EQ(a.init(ref.params, g.view(), ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(b.init(ref.params, copy.view(), ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(c.init(ref.params, other.view(), ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(single.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(a.step().ok());
  std::vector<unsigned char> buf(4096);
  std::size_t n = 0;
  ASSERT_EQ(a.snapshot(buf.data(), buf.size(), &n), Status::ok);
  EXPECT_EQ(b.restore(buf.data(), n), Status::ok);
  EXPECT_EQ(b.state(), a.state());
  EXPECT_EQ(c.restore(buf.data(), n), Status::snapshot_config_mismatch);
  EXPECT_EQ(single.restore(buf.data(), n), Status::snapshot_config_mismatch);
}

}  // namespace
}  // namespace chutedyn::test
