// Zero heap allocations in the core: every malloc and operator new of the
// process is counted while a window is open, around initialisation and
// 10^5 steps, for both scalars.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "chutedyn/analysis/stability.hpp"
#include "chutedyn/c_api.h"
#include "chutedyn/port/nmea_mwv.h"
#include "chutedyn/port/sensor_wind.hpp"
#include "chutedyn/port/wind_log_replay.hpp"
#include "test_support.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
volatile bool g_counting = false;
volatile long g_allocations = 0;
void note() {
  if (g_counting) g_allocations = g_allocations + 1;
}
}  // namespace

// glibc lets a program replace malloc and friends; these count and forward.
extern "C" {
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note();
  *out = __libc_memalign(alignment, n);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
void free(void* p) {
  __libc_free(p);
}
}

void* operator new(std::size_t n) {
  note();
  void* p = __libc_malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  note();
  void* p = __libc_memalign(static_cast<std::size_t>(a), n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  __libc_free(p);
}

namespace chutedyn::test {
namespace {

// Opens the counting window for its lifetime. No gtest macro may run inside
// it (a failing assertion allocates its message).
class CountingWindow {
 public:
  CountingWindow() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountingWindow() { g_counting = false; }
  long count() const { return g_allocations; }
};

TEST(NoAllocationTest, TheCounterSeesAllocations) {
  long seen = 0;
  {
    CountingWindow w;
    int* p = new int(3);
    void* q = std::malloc(16);
    seen = w.count();
    std::free(q);
    delete p;
  }
  EXPECT_GE(seen, 2);
}

template <typename Scalar>
class NoAllocationTest : public ::testing::Test {};
TYPED_TEST_SUITE(NoAllocationTest, Scalars, );

TYPED_TEST(NoAllocationTest, InitialisationAndOneHundredThousandSteps) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-gust.json");  // read before the window
  const auto gust = HalfSineGust<S>::make(S(12.192), S(4), S(10), Vector3<S>(0, 1, 0));
  long allocations = -1;
  int failures = 0;
  S final_y1 = 0;
  {
    CountingWindow window;
    Simulator<S, HalfSineGust<S>> sim;
    failures += sim.init(ref.params, ref.table, ref.initial, S(0.01), gust) == Status::ok ? 0 : 1;
    for (int i = 0; i < 100000; ++i)
      failures += sim.step().ok() ? 0 : 1;
    failures += sim.reset() == Status::ok ? 0 : 1;
    failures += sim.set_state(sim.state()) == Status::ok ? 0 : 1;
    final_y1 = sim.state()(state::y1);
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(d(final_y1), 0.0);  // after reset
}

TYPED_TEST(NoAllocationTest, StandardAtmosphere) {
  using S = TypeParam;
  auto ref = load_reference<S>("aeroconical-still-air.json");
  ref.params.environment.atmosphere = AtmosphereModel::us1976;
  ref.params.environment.origin_altitude_msl_m = S(10000);
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    Simulator<S, StillAir<S>, AttitudeForm::euler, Abm4,
              ModelOf<TableCanopy, PaperEquations, StandardAtmosphere>>
        sim;
    failures += sim.init(ref.params, ref.table, ref.initial, S(0.01)) == Status::ok ? 0 : 1;
    for (int i = 0; i < 10000; ++i)
      failures += sim.step().ok() ? 0 : 1;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

TYPED_TEST(NoAllocationTest, StabilityAnalysis) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  long allocations = -1;
  int failures = 0;
  int modes = 0;
  {
    CountingWindow window;
    StabilityModel<S> model;
    failures += model.init(ref.params, ref.table) == Status::ok ? 0 : 1;
    Trim<S> trim;
    failures += find_trim(model, deg_to_rad(S(30)), trim) == Status::ok ? 0 : 1;
    StateMatrix<S> jac;
    failures += linearise(model, trim.state, jac) == Status::ok ? 0 : 1;
    ModeSet<S> set;
    failures += modes_of(jac, S(7), S(4.5), set) == Status::ok ? 0 : 1;
    modes = set.count;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(modes, 4);
  EXPECT_EQ(allocations, 0);
}

// Kirchhoff's equations in a gust (the wind's rate evaluated per
// evaluation) with the quaternion attitude.
TYPED_TEST(NoAllocationTest, KirchhoffAndQuaternionAttitude) {
  using S = TypeParam;
  const auto ref = load_reference<S>("aeroconical-still-air.json");
  Parameters<S> p = ref.params;
  p.equations_of_motion = EquationsOfMotion::kirchhoff;
  const auto gust = HalfSineGust<S>::make(S(3), S(4), S(1), Vector3<S>(S(0), S(1), S(0)));
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    Simulator<S, HalfSineGust<S>, AttitudeForm::quaternion, Abm4,
              ModelOf<TableCanopy, KirchhoffEquations, ConstantDensity>>
        sim;
    failures += sim.init(p, ref.table, ref.initial, S(0.01), gust) == Status::ok ? 0 : 1;
    for (int i = 0; i < 1000; ++i)
      failures += sim.step().ok() ? 0 : 1;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

// The two-angle grid: a view of the caller's arrays, never a copy.
TYPED_TEST(NoAllocationTest, TwoAngleGrid) {
  using S = TypeParam;
  const auto ref = load_reference<S>("aeroconical-still-air.json");
  std::vector<S> azimuth(13);
  for (std::size_t j = 0; j < azimuth.size(); ++j)
    azimuth[j] = kPi<S> * S(j) / S(12);
  std::vector<AeroGridPoint<S>> points(ref.table.count * azimuth.size());
  ASSERT_EQ(axisymmetric_grid_points(ref.table, azimuth.data(), azimuth.size(), points.data()),
            Status::ok);
  const AeroGrid<S> grid{ref.table.alpha_rad, ref.table.count, azimuth.data(), azimuth.size(),
                         points.data()};
  InitialState<S> x0 = ref.initial;
  x0.phi_rad = deg_to_rad(S(10));  // off the grid's azimuths
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    Simulator<S, StillAir<S>, AttitudeForm::euler, Abm4,
              ModelOf<GridCanopy, PaperEquations, ConstantDensity>>
        sim;
    failures += sim.init(ref.params, grid, x0, S(0.01)) == Status::ok ? 0 : 1;
    for (int i = 0; i < 1000; ++i)
      failures += sim.step().ok() ? 0 : 1;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

TYPED_TEST(NoAllocationTest, VariableStepMode) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  VariableStepOptions<S> o;
  o.absolute_tolerance = is_float<S> ? S(1e-5) : S(1e-8);
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    VariableStepSimulator<S> sim;
    failures += sim.init(ref.params, ref.table, ref.initial, o) == Status::ok ? 0 : 1;
    for (int k = 1; k <= 200; ++k)
      failures += sim.advance_to(S(k) * S(0.1)) == Status::ok ? 0 : 1;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

// Every wind model of the wind issue in one sum (Dryden, profile, both
// gusts, steady), and a sensor adapter fed with NMEA bytes whose fallback is
// that sum: 10^4 steps, resets, the parser and the log replay.
TYPED_TEST(NoAllocationTest, WindModelsSensorAdapterAndNmeaStream) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  // Prepared outside the window: the byte stream and a wind log.
  std::string stream;
  for (int k = 0; k < 1000; ++k) {
    char body[64], line[80];
    std::snprintf(body, sizeof body, "WIMWV,%03d.0,T,%d.5,M,A", 180 + (k * 7) % 60, 3 + k % 5);
    unsigned x = 0;
    for (const char* p = body; *p != '\0'; ++p)
      x ^= static_cast<unsigned char>(*p);
    std::snprintf(line, sizeof line, "$%s*%02X\r\n", body, x);
    stream += line;
    if (k % 97 == 0) stream += "$WIMWV,bad*00\r\n";  // a corrupt sentence now and then
  }
  std::vector<chutedyn_wind_sample> log(500);
  for (std::size_t k = 0; k < log.size(); ++k) {
    log[k] = chutedyn_wind_sample{};
    log[k].timestamp_us = k * 20000;
    log[k].velocity_earth_m_s[1] = static_cast<float>(k % 7);
    log[k].valid = 1;
  }
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    WindMix<S> mix;
    WindProfile<S> profile;
    profile.set_origin_altitude_m(S(320));
    if (profile.add_point(S(0), Vector3<S>(0, 0, 0)) != Status::ok ||
        profile.add_point(S(400), Vector3<S>(2, 8, 0)) != Status::ok)
      ++failures;
    DrydenConfig<S> dc;
    dc.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::moderate);
    dc.origin_altitude_m = S(320);
    mix.add_steady(Vector3<S>(1, 0, 0));
    failures += mix.set_profile(profile) == Status::ok ? 0 : 1;
    failures += mix.set_dryden(DrydenTurbulence<S>(dc)) == Status::ok ? 0 : 1;
    failures += mix.add_half_sine_gust(
                    HalfSineGust<S>::make(S(5), S(2), S(3), Vector3<S>(0, 1, 0))) == Status::ok
                    ? 0
                    : 1;
    failures += mix.add_one_minus_cosine_gust(OneMinusCosineGust<S>::make(
                    S(4), S(1), S(5), Vector3<S>(1, 0, 0))) == Status::ok
                    ? 0
                    : 1;
    chutedyn_nmea_wind_sensor nmea;
    chutedyn_nmea_wind_sensor_init(&nmea, 0.0f);
    using Wind = port::SensorWind<S, WindMix<S>>;
    Simulator<S, Wind> sim;
    failures += sim.init(ref.params, ref.table, ref.initial, S(0.01),
                         Wind(chutedyn_nmea_wind_sensor_hook(&nmea), port::SensorWindConfig<S>(),
                              mix)) == Status::ok
                    ? 0
                    : 1;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(stream.data());
    std::size_t fed = 0;
    for (int i = 0; i < 10000; ++i) {
      // About 4 sentences a second arrive in uneven chunks; a dropout from 20 to 25 s.
      const std::size_t chunk = (i >= 2000 && i < 2500) ? 0 : static_cast<std::size_t>(i % 23);
      if (fed + chunk <= stream.size()) {
        chutedyn_nmea_wind_sensor_feed(&nmea, bytes + fed, chunk,
                                       static_cast<std::uint64_t>(i) * 10000u);
        fed += chunk;
      }
      failures += sim.step().ok() ? 0 : 1;
    }
    failures += sim.reset() == Status::ok ? 0 : 1;
    port::WindLogReplay replay(log.data(), log.size());
    Simulator<S, port::SensorWind<S>> replayed;
    failures +=
        replayed.init(ref.params, ref.table, ref.initial, S(0.01),
                      port::SensorWind<S>(replay.hook(), port::SensorWindConfig<S>())) == Status::ok
            ? 0
            : 1;
    for (int i = 0; i < 2000; ++i)
      failures += replayed.step().ok() ? 0 : 1;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

// Snapshots, restores and telemetry of a turbulent run with the sensor
// adapter; the buffer is the caller's.
TYPED_TEST(NoAllocationTest, SnapshotRestoreAndTelemetry) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  static unsigned char buffer[8192];
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    WindMix<S> mix;
    DrydenConfig<S> dc;
    dc.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::severe);
    dc.origin_altitude_m = S(300);
    failures += mix.set_dryden(DrydenTurbulence<S>(dc)) == Status::ok ? 0 : 1;
    Simulator<S, WindMix<S>> sim;
    failures += sim.init(ref.params, ref.table, ref.initial, S(0.01), mix) == Status::ok ? 0 : 1;
    std::size_t written = 0;
    for (int i = 0; i < 2000; ++i) {
      failures += sim.step().ok() ? 0 : 1;
      const Telemetry<S> frame = sim.telemetry();
      failures += frame.step_count == sim.step_count() ? 0 : 1;
      if (i % 100 == 0)
        failures += sim.snapshot(buffer, sizeof buffer, &written) == Status::ok ? 0 : 1;
      if (i % 100 == 50) failures += sim.restore(buffer, written) == Status::ok ? 0 : 1;
    }
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

// The C API: init, 10^4 steps with a wind input, telemetry, snapshot, restore.
TEST(NoAllocationTest, CApi) {
  static chutedyn_sim sim;
  static unsigned char buffer[CHUTEDYN_SNAPSHOT_MAX_BYTES];
  const auto ref = load_reference<chutedyn_real>("flat-circular-still-air.json");
  // The C structs from the reference case, outside the window.
  chutedyn_params p;
  ASSERT_EQ(chutedyn_params_defaults(&p), CHUTEDYN_STATUS_OK);
  p.nominal_diameter_m = ref.params.canopy.nominal_diameter_m;
  p.inflated_diameter_m = ref.params.canopy.inflated_diameter_m;
  p.apex_to_centroid_m = ref.params.canopy.apex_to_centroid_m;
  p.canopy_mass_kg = ref.params.canopy.mass_kg;
  p.canopy_inertia_equatorial_kg_m2 = ref.params.canopy.inertia_equatorial_kg_m2;
  p.canopy_inertia_axial_kg_m2 = ref.params.canopy.inertia_axial_kg_m2;
  p.payload_mass_kg = ref.params.payload.mass_kg;
  p.payload_distance_m = ref.params.payload.distance_m;
  p.payload_drag_coefficient = ref.params.payload.drag_coefficient;
  p.payload_reference_area_m2 = ref.params.payload.reference_area_m2;
  p.payload_inertia_equatorial_kg_m2 = ref.params.payload.inertia_equatorial_kg_m2;
  p.payload_inertia_axial_kg_m2 = ref.params.payload.inertia_axial_kg_m2;
  const chutedyn_table t{ref.table.count, ref.table.alpha_rad, ref.table.cl, ref.table.cd,
                         ref.table.cm_apex};
  const StateVector<chutedyn_real> x0 = ref.initial.to_vector();
  chutedyn_config c{};
  c.step_s = chutedyn_real(0.01);
  c.wind_mode = static_cast<std::int32_t>(CHUTEDYN_WIND_RAMP);
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    failures += chutedyn_init(&sim, &p, &t, x0.data(), &c) == CHUTEDYN_STATUS_OK ? 0 : 1;
    chutedyn_telemetry frame;
    std::size_t written = 0;
    for (int i = 0; i < 10000; ++i) {
      const chutedyn_real wind[3] = {chutedyn_real(i % 50) * chutedyn_real(0.1), 1, 0};
      failures += chutedyn_step(&sim, wind, nullptr) == CHUTEDYN_STATUS_OK ? 0 : 1;
      failures += chutedyn_get_telemetry(&sim, &frame) == CHUTEDYN_STATUS_OK ? 0 : 1;
      if (i == 5000) failures += chutedyn_snapshot(&sim, buffer, sizeof buffer, &written);
    }
    failures += chutedyn_restore(&sim, buffer, written) == CHUTEDYN_STATUS_OK ? 0 : 1;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace chutedyn::test
