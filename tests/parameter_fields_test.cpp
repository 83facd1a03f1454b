// One list behind every parameter (model/parameter_list.h): each field,
// changed alone, is seen by the snapshot fingerprint (a snapshot taken
// before the change is refused after it), is reached through the C API's
// struct, and is read from its case-file key. And the same for the wind
// sources: every configuration is in the fingerprint, and a mix forwards
// every hook to a source type it has never heard of.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "chutedyn/c_api.h"
#include "chutedyn/port/sensor_wind.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

// The reference case with every option switched on, so that changing any
// one field alone still gives valid parameters (table_includes_munk_moment
// needs Kirchhoff's equations).
Parameters<double> base_parameters() {
  Parameters<double> p = load_reference<double>("flat-circular-still-air.json").params;
  p.equations_of_motion = EquationsOfMotion::kirchhoff;
  return p;
}

// Another valid value of a field.
void change(double& v) {
  v = v * 1.25 + 0.125;
}
void change(bool& v) {
  v = !v;
}
template <typename E>
std::enable_if_t<std::is_enum_v<E>> change(E& v) {
  const auto next = (static_cast<std::size_t>(v) + 1) % EnumInfo<E>::count;
  v = static_cast<E>(next);
}

// Calls f(k, key) for each field, with `changed` holding the base with
// field k changed.
template <class F>
void for_each_changed_field(F f) {
  std::size_t k = 0;
  Parameters<double> walk = base_parameters();
  for_each_parameter(
      [&](const ParameterField& field, auto& /*value*/) {
        Parameters<double> changed = base_parameters();
        std::size_t i = 0;
        for_each_parameter(
            [&](const ParameterField& /*f*/, auto& value) {
              if (i++ == k) change(value);
            },
            changed);
        f(k, std::string(field.key), changed);
        ++k;
      },
      walk);
  EXPECT_EQ(k, kParameterCount);
}

// Whether field k of a and b differ (and all others are equal).
bool only_field_differs(const Parameters<double>& a, const Parameters<double>& b, std::size_t k) {
  std::size_t i = 0;
  bool only = true;
  for_each_parameter(
      [&](const ParameterField& /*f*/, const auto& x, const auto& y) {
        const bool same = std::memcmp(&x, &y, sizeof x) == 0;
        only = only && (i == k ? !same : same);
        ++i;
      },
      a, b);
  return only;
}

TEST(ParameterFields, TheListHasEveryFieldOnce) {
  std::vector<std::string> keys;
  Parameters<double> p;
  for_each_parameter([&](const ParameterField& f, const auto&) { keys.push_back(f.key); }, p);
  ASSERT_EQ(keys.size(), kParameterCount);
  for (std::size_t i = 0; i < keys.size(); ++i)
    for (std::size_t j = i + 1; j < keys.size(); ++j)
      EXPECT_NE(keys[i], keys[j]);
  // Every member of Parameters is in the list: their sizes add up to the
  // struct (less its padding, which only the bools and enums leave).
  std::size_t bytes = 0;
  for_each_parameter([&](const ParameterField&, const auto& v) { bytes += sizeof v; }, p);
  EXPECT_LE(bytes, sizeof(Parameters<double>));
  EXPECT_GE(bytes + 8 * sizeof(double), sizeof(Parameters<double>));
  // The C struct has a field for each, of the scalar or an int32_t.
  EXPECT_LE(sizeof(chutedyn_params), kParameterCount * sizeof(double));
}

TEST(ParameterFields, EachFieldChangedRefusesASnapshotTakenBeforeTheChange) {
  const auto ref = load_reference<double>("flat-circular-still-air.json");
  const Parameters<double> base = base_parameters();
  AnySimulator<double> original;
  ASSERT_EQ(original.init(base, ref.table, ref.initial, 0.01), Status::ok);
  for (int i = 0; i < 20; ++i)
    ASSERT_TRUE(original.step().ok());
  std::vector<unsigned char> snapshot(original.snapshot_size());
  ASSERT_EQ(original.snapshot(snapshot.data(), snapshot.size()), Status::ok);
  AnySimulator<double> same;
  ASSERT_EQ(same.init(base, ref.table, ref.initial, 0.01), Status::ok);
  EXPECT_EQ(same.restore(snapshot.data(), snapshot.size()), Status::ok);

  for_each_changed_field([&](std::size_t k, const std::string& key, const Parameters<double>& p) {
    ASSERT_TRUE(only_field_differs(base, p, k)) << key;
    AnySimulator<double> other;
    ASSERT_EQ(other.init(p, ref.table, ref.initial, 0.01), Status::ok) << key;
    EXPECT_EQ(other.restore(snapshot.data(), snapshot.size()), Status::snapshot_config_mismatch)
        << key;
  });
}

// The C struct from Parameters, as a caller would fill it, through the list.
chutedyn_params to_c_params(const Parameters<double>& p) {
  chutedyn_params c{};
  const auto put = [](auto& out, const auto& in) {
    using T = std::remove_reference_t<decltype(out)>;
    out = static_cast<T>(in);
  };
#define CHUTEDYN_TEST_TO_C(path, c_type, c_name, key, check, status, presence) \
  put(c.c_name, p.path);
  CHUTEDYN_PARAMETER_LIST(CHUTEDYN_TEST_TO_C)
#undef CHUTEDYN_TEST_TO_C
  return c;
}

TEST(ParameterFields, EachFieldIsReachedThroughTheCApi) {
  const auto ref = load_reference<chutedyn_real>("flat-circular-still-air.json");
  std::vector<chutedyn_real> alpha, cl, cd, cm;
  for (std::size_t i = 0; i < ref.table.count; ++i) {
    alpha.push_back(ref.table.alpha_rad[i]);
    cl.push_back(ref.table.cl[i]);
    cd.push_back(ref.table.cd[i]);
    cm.push_back(ref.table.cm_apex[i]);
  }
  const chutedyn_table table{alpha.size(), alpha.data(), cl.data(), cd.data(), cm.data()};
  const chutedyn_config config{chutedyn_real(0.01), 0, CHUTEDYN_WIND_RAMP, {0, 0, 0}};
  chutedyn_real y[CHUTEDYN_STATE_SIZE];
  for (int i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
    y[i] = ref.initial.to_vector()(i);

  const chutedyn_params base = to_c_params(base_parameters());
  chutedyn_sim original;
  ASSERT_EQ(chutedyn_init(&original, &base, &table, y, &config), CHUTEDYN_STATUS_OK);
  const chutedyn_real calm[3] = {0, 0, 0};
  for (int i = 0; i < 20; ++i)
    ASSERT_EQ(chutedyn_step(&original, calm, nullptr), CHUTEDYN_STATUS_OK);
  std::vector<unsigned char> snapshot(CHUTEDYN_SNAPSHOT_MAX_BYTES);
  std::size_t written = 0;
  ASSERT_EQ(chutedyn_snapshot(&original, snapshot.data(), snapshot.size(), &written),
            CHUTEDYN_STATUS_OK);

  for_each_changed_field(
      [&](std::size_t /*k*/, const std::string& key, const Parameters<double>& p) {
        const chutedyn_params c = to_c_params(p);
        chutedyn_sim other;
        ASSERT_EQ(chutedyn_init(&other, &c, &table, y, &config), CHUTEDYN_STATUS_OK) << key;
        EXPECT_EQ(chutedyn_restore(&other, snapshot.data(), written),
                  CHUTEDYN_STATUS_SNAPSHOT_CONFIG_MISMATCH)
            << key;
      });
  // An enumeration's field takes only the enumeration's values.
  chutedyn_params bad = base;
  bad.atmosphere = 7;
  chutedyn_sim other;
  EXPECT_EQ(chutedyn_init(&other, &bad, &table, y, &config), CHUTEDYN_STATUS_ATMOSPHERE_INVALID);
  bad = base;
  bad.equations_of_motion = -1;
  EXPECT_EQ(chutedyn_init(&other, &bad, &table, y, &config),
            CHUTEDYN_STATUS_EQUATIONS_OF_MOTION_INVALID);
  // The defaults are the C++ ones.
  chutedyn_params defaults;
  ASSERT_EQ(chutedyn_params_defaults(&defaults), CHUTEDYN_STATUS_OK);
  const chutedyn_params expected = to_c_params(Parameters<double>{});
  EXPECT_EQ(std::memcmp(&defaults, &expected, sizeof defaults), 0);
}

// Whether a key names an object of other keys (a flag's object).
bool names_an_object(const std::string& key) {
  bool found = false;
  Parameters<double> p;
  for_each_parameter(
      [&](const ParameterField& f, const auto&) {
        const std::string k = f.key;
        found = found || k.compare(0, key.size() + 1, key + ".") == 0;
      },
      p);
  return found;
}

// Sets the JSON value at a dotted key, making the objects on the way.
void set_key(nlohmann::json& j, const std::string& key, const nlohmann::json& value) {
  nlohmann::json* at = &j;
  std::string rest = key;
  for (std::size_t dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    at = &(*at)[rest.substr(0, dot)];
    rest = rest.substr(dot + 1);
  }
  (*at)[rest] = value;
}

TEST(ParameterFields, EachFieldIsReadFromItsCaseFileKey) {
  // The reference case with every key given, its table by absolute path.
  nlohmann::json doc;
  std::ifstream(case_path("flat-circular-still-air.json")) >> doc;
  doc["canopy"]["aero_table"] = case_path("flat-circular.csv");
  const Parameters<double> base = base_parameters();
  // The document for p: every value at its key; a flag whose key names an
  // object is that object's presence (removed when false); the origin's
  // altitude above sea level only with the standard atmosphere.
  const auto json_of = [](const Parameters<double>& p, nlohmann::json j) {
    std::vector<std::string> absent;
    for_each_parameter(
        [&](const ParameterField& f, const auto& value) {
          using T = std::decay_t<decltype(value)>;
          const std::string key = f.key;
          if constexpr (std::is_same_v<T, bool>) {
            if (!names_an_object(key)) {
              set_key(j, key, value);
            } else if (!value) {
              absent.push_back(key);
            }
          } else if constexpr (std::is_enum_v<T>) {
            set_key(j, key, EnumInfo<T>::names[static_cast<std::size_t>(value)]);
          } else {
            set_key(j, key, value);
          }
        },
        p);
    if (p.environment.atmosphere != AtmosphereModel::us1976)
      absent.push_back("environment.origin_altitude_msl");
    for (const std::string& key : absent) {
      nlohmann::json* at = &j;
      std::string rest = key;
      for (std::size_t dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
        at = &(*at)[rest.substr(0, dot)];
        rest = rest.substr(dot + 1);
      }
      at->erase(rest);
    }
    return j;
  };
  // Both optional objects given (and standard atmosphere, so that its
  // origin altitude may be given): every key is in the base document.
  Parameters<double> all = base;
  all.canopy.override_apparent_mass = true;
  all.canopy.plane_symmetry.enabled = true;
  all.environment.atmosphere = AtmosphereModel::us1976;
  const auto load = [&](const nlohmann::json& j, Parameters<double>& out) {
    const std::string path = std::string(CHUTEDYN_TEST_SCRATCH) + "/parameter_fields_case.json";
    std::ofstream(path) << j.dump(2);
    host::Case c;
    std::string error;
    const bool ok = host::load_case(path, c, error);
    EXPECT_TRUE(ok) << error;
    out = c.params;
    return ok;
  };
  Parameters<double> read_all;
  ASSERT_TRUE(load(json_of(all, doc), read_all));
  EXPECT_TRUE(only_field_differs(all, read_all, kParameterCount));  // none differs

  std::size_t k = 0;
  Parameters<double> walk = all;
  for_each_parameter(
      [&](const ParameterField& field, auto& /*value*/) {
        Parameters<double> changed = all;
        std::size_t i = 0;
        for_each_parameter(
            [&](const ParameterField& /*f*/, auto& value) {
              if (i++ == k) change(value);
            },
            changed);
        // origin_altitude_msl is only given with the standard atmosphere.
        if (std::string(field.key) == "environment.atmosphere")
          changed.environment.origin_altitude_msl_m = 0;
        Parameters<double> read;
        if (load(json_of(changed, doc), read)) {
          std::size_t j = 0;
          for_each_parameter(
              [&](const ParameterField& f, const auto& x, const auto& y) {
                if (j++ == k) {
                  EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << f.key;
                }
              },
              changed, read);
          EXPECT_FALSE(only_field_differs(all, read, kParameterCount)) << field.key;
        }
        ++k;
      },
      walk);
}

// A wind source this library has never seen, with state and configuration:
// it counts the hooks it is given.
struct CountingSource {
  double gain = 1;
  int* validations = nullptr;  // validate() is const: it counts through this
  int resets = 0, steps = 0;
  Vector3<double> operator()(double /*t*/, const Vector3<double>& /*x*/) const {
    return Vector3<double>(gain * steps, 0, 0);
  }
  Status validate() const {
    if (validations != nullptr) ++*validations;
    return gain > 0 ? Status::ok : Status::wind_parameter_invalid;
  }
  void reset() {
    ++resets;
    steps = 0;
  }
  std::uint32_t begin_step(double, double, const WindStepContext<double>&) {
    ++steps;
    return 0u;
  }
  void end_step(bool step_succeeded) {
    if (!step_succeeded) --steps;
  }
  template <class Archive>
  void serialize_state(Archive& a) {
    a(steps);
  }
  template <class Archive>
  void configuration(Archive& a) const {
    a(gain);
  }
};

using CountingMix =
    WindMixOf<double, WindSlots<SteadyWind<double>, 1>, WindSlots<CountingSource, 2>>;

TEST(WindMixHooks, ANewStatefulSourceInAMixGetsEveryHook) {
  const auto ref = load_reference<double>("flat-circular-still-air.json");
  int validations = 0;
  CountingMix mix;
  CountingSource a, b;
  a.validations = b.validations = &validations;
  b.gain = 0.5;
  ASSERT_EQ(mix.slot<1>().add(a), Status::ok);
  ASSERT_EQ(mix.slot<1>().add(b), Status::ok);
  Simulator<double, CountingMix> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, 0.01, mix), Status::ok);
  EXPECT_EQ(validations, 2);                     // validate(), each part
  EXPECT_EQ(sim.wind().slot<1>()[0].resets, 1);  // reset() at init
  EXPECT_EQ(sim.wind().slot<1>()[1].resets, 1);
  for (int i = 0; i < 30; ++i)
    ASSERT_TRUE(sim.step().ok());
  EXPECT_EQ(sim.wind().slot<1>()[0].steps, 30);  // begin_step() once per step
  EXPECT_EQ(sim.wind().slot<1>()[1].steps, 30);
  // serialize_state(): the counts come back with a snapshot.
  std::vector<unsigned char> snapshot(sim.snapshot_size());
  ASSERT_EQ(sim.snapshot(snapshot.data(), snapshot.size()), Status::ok);
  for (int i = 0; i < 10; ++i)
    ASSERT_TRUE(sim.step().ok());
  ASSERT_EQ(sim.restore(snapshot.data(), snapshot.size()), Status::ok);
  EXPECT_EQ(sim.wind().slot<1>()[1].steps, 30);
  // configuration(): another gain is another configuration.
  CountingMix other_mix;
  CountingSource c = a;
  c.gain = 0.75;
  ASSERT_EQ(other_mix.slot<1>().add(a), Status::ok);
  ASSERT_EQ(other_mix.slot<1>().add(c), Status::ok);
  Simulator<double, CountingMix> other;
  ASSERT_EQ(other.init(ref.params, ref.table, ref.initial, 0.01, other_mix), Status::ok);
  EXPECT_EQ(other.restore(snapshot.data(), snapshot.size()), Status::snapshot_config_mismatch);
  // reset() again for every part.
  ASSERT_EQ(sim.reset(), Status::ok);
  EXPECT_EQ(sim.wind().slot<1>()[0].resets, 2);
  EXPECT_EQ(sim.wind().slot<1>()[1].steps, 0);
  // A refused part's validate() refuses the mix.
  CountingMix bad;
  CountingSource zero;
  zero.gain = 0;
  ASSERT_EQ(bad.slot<1>().add(zero), Status::ok);
  Simulator<double, CountingMix> refused;
  EXPECT_EQ(refused.init(ref.params, ref.table, ref.initial, 0.01, bad),
            Status::wind_parameter_invalid);
}

// A snapshot of a simulator with wind `a` is refused by one with wind `b`
// (same type, another configuration) and taken by one with `a` again.
template <class Wind>
void expect_configuration_seen(const Wind& a, const Wind& b, const char* what) {
  const auto ref = load_reference<double>("flat-circular-still-air.json");
  Simulator<double, Wind> sim, same, other;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, 0.01, a), Status::ok) << what;
  ASSERT_EQ(same.init(ref.params, ref.table, ref.initial, 0.01, a), Status::ok) << what;
  ASSERT_EQ(other.init(ref.params, ref.table, ref.initial, 0.01, b), Status::ok) << what;
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(sim.step().ok()) << what;
  std::vector<unsigned char> snapshot(sim.snapshot_size());
  ASSERT_EQ(sim.snapshot(snapshot.data(), snapshot.size()), Status::ok);
  EXPECT_EQ(same.restore(snapshot.data(), snapshot.size()), Status::ok) << what;
  EXPECT_EQ(other.restore(snapshot.data(), snapshot.size()), Status::snapshot_config_mismatch)
      << what;
}

chutedyn_wind_read_result no_data(void*, std::uint64_t, chutedyn_wind_sample*) {
  return CHUTEDYN_WIND_READ_NO_DATA;
}

TEST(WindConfiguration, EveryWindSourcesConfigurationIsInTheFingerprint) {
  using V = Vector3<double>;
  expect_configuration_seen(SteadyWind<double>{V(1, 0, 0)}, SteadyWind<double>{V(1, 0.5, 0)},
                            "steady");
  const auto gust = [](double amplitude, double start) {
    return HalfSineGust<double>::make(amplitude, 4, start, V(0, 1, 0));
  };
  expect_configuration_seen(gust(12, 10), gust(12.5, 10), "half-sine amplitude");
  expect_configuration_seen(gust(12, 10), gust(12, 11), "half-sine start");
  expect_configuration_seen(OneMinusCosineGust<double>::make(3, 1, 2, V(1, 0, 0), GustShape::ramp),
                            OneMinusCosineGust<double>::make(3, 1, 2, V(1, 0, 0), GustShape::pulse),
                            "1-cos shape");
  WindProfile<double> p1, p2;
  ASSERT_EQ(p1.add_point(0, V(0, 0, 0)), Status::ok);
  ASSERT_EQ(p1.add_point(500, V(3, 0, 0)), Status::ok);
  p2 = p1;
  p2.set_origin_altitude_m(10);
  expect_configuration_seen(p1, p2, "profile origin");
  DrydenConfig<double> d1;
  d1.w20_m_s = 7;
  d1.origin_altitude_m = 300;
  DrydenConfig<double> d2 = d1;
  d2.seed = 2;
  expect_configuration_seen(DrydenTurbulence<double>(d1), DrydenTurbulence<double>(d2),
                            "dryden seed");
  expect_configuration_seen(InputWind<double>(WindInputMode::ramp),
                            InputWind<double>(WindInputMode::hold), "input wind mode");
  WindMix<double> m1, m2;
  m1.add_steady(V(1, 0, 0));
  m2.add_steady(V(1, 0, 0));
  ASSERT_EQ(m2.add_half_sine_gust(gust(12, 10)), Status::ok);
  expect_configuration_seen(m1, m2, "mix with one more gust");
  const chutedyn_wind_sensor sensor{nullptr, &no_data, nullptr};
  port::SensorWindConfig<double> c1, c2;
  c2.hold_time_s = 3;
  expect_configuration_seen(port::SensorWind<double>(sensor, c1),
                            port::SensorWind<double>(sensor, c2), "sensor hold time");
  expect_configuration_seen(
      port::SensorWind<double, SteadyWind<double>>(sensor, c1, SteadyWind<double>{V(1, 0, 0)}),
      port::SensorWind<double, SteadyWind<double>>(sensor, c1, SteadyWind<double>{V(2, 0, 0)}),
      "sensor fallback");
}

}  // namespace
}  // namespace chutedyn::test
