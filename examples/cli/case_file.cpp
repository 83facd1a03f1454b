// Strict reader of drop case files: every key is checked for its type,
// unknown keys and missing required keys are errors that name the key, and
// only the documented defaults are applied (examples/cases/README.md).
#include "case_file.hpp"

#include "chutedyn/port/host/text_file.hpp"
#include "decimal.hpp"
#include "limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace chutedyn::host {
namespace {

using nlohmann::json;

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::binary:
      return "binary data";
    case json::value_t::discarded:
      return "nothing";
    default:
      return "a number";
  }
}

// Reads the members of one JSON object; the first problem is kept in error.
class Reader {
 public:
  Reader(const json& object, std::string prefix, std::string& error)
      : object_(object), prefix_(std::move(prefix)), error_(error) {}

  // Every member must be one of these.
  bool only(std::initializer_list<const char*> allowed, const char* context = nullptr) {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      bool known = false;
      for (const char* a : allowed)
        known = known || it.key() == a;
      if (!known) {
        error_ = key(it.key().c_str()) + ": unknown key";
        if (context != nullptr) error_ += std::string(" (") + context + ")";
        return false;
      }
    }
    return true;
  }

  bool has(const char* name) const { return object_.contains(name); }

  bool number(const char* name, double& out, bool required) {
    if (!object_.contains(name)) return !required || missing(name);
    const json& v = object_.at(name);
    if (!v.is_number()) return wrong(name, "a number", v);
    out = v.get<double>();
    if (!std::isfinite(out)) {
      error_ = key(name) + ": must be a finite number";
      return false;
    }
    return true;
  }

  bool boolean(const char* name, bool& out, bool required) {
    if (!object_.contains(name)) return !required || missing(name);
    const json& v = object_.at(name);
    if (!v.is_boolean()) return wrong(name, "true or false", v);
    out = v.get<bool>();
    return true;
  }

  bool degrees(const char* name, double& out_rad) {
    double deg = 0;
    if (!number(name, deg, false)) return false;
    out_rad = deg * (kPi<double> / 180.0);
    return true;
  }

  bool text(const char* name, std::string& out, bool required) {
    if (!object_.contains(name)) return !required || missing(name);
    const json& v = object_.at(name);
    if (!v.is_string()) return wrong(name, "a string", v);
    out = v.get<std::string>();
    return true;
  }

  bool vector3(const char* name, std::array<double, 3>& out, bool required) {
    if (!object_.contains(name)) return !required || missing(name);
    const json& v = object_.at(name);
    if (!v.is_array() || v.size() != 3) return wrong(name, "an array of 3 numbers", v);
    for (size_t i = 0; i < 3; ++i) {
      if (!v[i].is_number()) return wrong(name, "an array of 3 numbers", v);
      out[i] = v[i].get<double>();
      if (!std::isfinite(out[i])) {
        error_ = key(name) + ": must hold finite numbers";
        return false;
      }
    }
    return true;
  }

  // A nested object; returns null (and sets the error if required) if absent.
  const json* object(const char* name, bool required) {
    if (!object_.contains(name)) {
      if (required) missing(name);
      return nullptr;
    }
    const json& v = object_.at(name);
    if (!v.is_object()) {
      wrong(name, "an object", v);
      return nullptr;
    }
    return &v;
  }

  std::string key(const char* name) const { return prefix_.empty() ? name : prefix_ + "." + name; }

 private:
  bool missing(const char* name) {
    error_ = key(name) + ": missing required key";
    return false;
  }
  bool wrong(const char* name, const char* expected, const json& got) {
    error_ = key(name) + ": expected " + expected + ", got " + type_name(got);
    return false;
  }

  const json& object_;
  std::string prefix_;
  std::string& error_;
};

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// The keys of the parameter list (model/parameter_list.h).
std::vector<std::string> parameter_keys() {
  std::vector<std::string> keys;
  Parameters<double> p;
  for_each_parameter([&](const ParameterField& f, const auto& /*value*/) { keys.push_back(f.key); },
                     p);
  return keys;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

// The members an object of the parameters may have: the next part of every
// parameter key under it, and the given others.
std::vector<std::string> members_of(const std::string& object,
                                    std::initializer_list<const char*> others) {
  std::vector<std::string> members(others.begin(), others.end());
  for (const std::string& key : parameter_keys()) {
    if (!starts_with(key, object + ".")) continue;
    const std::string rest = key.substr(object.size() + 1);
    const std::string member = rest.substr(0, rest.find('.'));
    if (std::find(members.begin(), members.end(), member) == members.end())
      members.push_back(member);
  }
  return members;
}

// A flag whose key names an object is that object's presence.
bool names_an_object(const std::string& key) {
  for (const std::string& k : parameter_keys())
    if (starts_with(k, key + ".")) return true;
  return false;
}

// Checks that the parameters' object at `path` (if the document has it)
// holds only known members, and so the objects under it.
bool check_members(const json& root, const std::string& path,
                   std::initializer_list<const char*> others, std::string& err) {
  const json* at = &root;
  std::string rest = path;
  while (!rest.empty()) {
    const std::string part = rest.substr(0, rest.find('.'));
    rest = rest.find('.') == std::string::npos ? "" : rest.substr(rest.find('.') + 1);
    if (!at->is_object() || !at->contains(part)) return true;  // absent: nothing to check
    at = &at->at(part);
  }
  if (!at->is_object()) {
    err = path + ": expected an object, got " + type_name(*at);
    return false;
  }
  std::vector<std::string> allowed = members_of(path, others);
  for (auto it = at->begin(); it != at->end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      err = path + "." + it.key() + ": unknown key";
      return false;
    }
    if (it.value().is_object() && names_an_object(path + "." + it.key()) &&
        !check_members(root, path + "." + it.key(), {}, err))
      return false;
  }
  return true;
}

// One parameter by its key: the object holding it is looked for along the
// key's parts; a missing object (an optional one such as
// canopy.apparent_mass_coefficients) leaves the field at its default.
template <typename T>
bool read_parameter(const json& root, const ParameterField& field, T& value, std::string& err) {
  const std::string key = field.key;
  const std::string parent = key.substr(0, key.rfind('.'));
  const std::string leaf = key.substr(key.rfind('.') + 1);
  const json* at = &root;
  std::string rest = parent;
  while (!rest.empty()) {
    const std::string part = rest.substr(0, rest.find('.'));
    rest = rest.find('.') == std::string::npos ? "" : rest.substr(rest.find('.') + 1);
    if (!at->contains(part)) return true;
    at = &at->at(part);
    if (!at->is_object()) return true;  // check_members named it
  }
  Reader r(*at, parent, err);
  const bool required = field.presence == ParameterPresence::REQUIRED;
  if constexpr (std::is_same_v<T, bool>) {
    if (names_an_object(key)) {
      value = r.has(leaf.c_str());
      return !value || r.object(leaf.c_str(), true) != nullptr;
    }
    return r.boolean(leaf.c_str(), value, required);
  } else if constexpr (std::is_enum_v<T>) {
    std::string text;
    if (!r.has(leaf.c_str())) return !required || r.text(leaf.c_str(), text, true);
    if (!r.text(leaf.c_str(), text, true)) return false;
    const auto& names = EnumInfo<T>::names;
    std::string choices;
    for (std::size_t i = 0; i < EnumInfo<T>::count; ++i) {
      if (text == names[i]) {
        value = static_cast<T>(i);
        return true;
      }
      choices += std::string(i == 0 ? "" : " or ") + names[i];
    }
    err = key + ": \"" + text + "\" is not " + choices;
    return false;
  } else {
    return r.number(leaf.c_str(), value, required);
  }
}

// Every parameter of the list, then the rules between keys.
bool read_parameters(const json& root, Case& c, std::string& err) {
  if (!(check_members(root, "canopy", {"aero_table", "aero_grid"}, err) &&
        check_members(root, "payload", {}, err) &&
        check_members(root, "environment", {"origin_altitude"}, err) &&
        check_members(root, "model", {"attitude"}, err)))
    return false;
  bool ok = true;
  for_each_parameter([&](const ParameterField& field,
                         auto& value) { ok = ok && read_parameter(root, field, value, err); },
                     c.params);
  if (!ok) return false;
  const Parameters<double>& p = c.params;
  if (p.environment.atmosphere == AtmosphereModel::constant_density &&
      root.contains("environment") && root.at("environment").contains("origin_altitude_msl")) {
    err = "environment.origin_altitude_msl: only with \"atmosphere\": \"us1976\"";
    return false;
  }
  if (p.table_includes_munk_moment && p.equations_of_motion != EquationsOfMotion::kirchhoff) {
    err = "model.table_includes_munk_moment: only with \"equations_of_motion\": \"kirchhoff\"";
    return false;
  }
  return true;
}

// The canopy's aerodynamic data: exactly one of the table and the grid.
bool read_aero_paths(const json& j, Case& c, std::string& err) {
  Reader r(j, "canopy", err);
  std::string table, grid;
  if (r.has("aero_table") == r.has("aero_grid")) {
    err = "canopy: give exactly one of aero_table and aero_grid";
    return false;
  }
  if (!(r.text("aero_table", table, false) && r.text("aero_grid", grid, false))) return false;
  const auto resolve = [&](const std::string& f) {
    return f.empty() ? f : (f[0] == '/' ? f : folder_of(c.path) + f);
  };
  c.aero_table_path = resolve(table);
  c.aero_grid_path = resolve(grid);
  return true;
}

bool read_initial(const json& j, Case& c, std::string& err) {
  Reader r(j, "initial", err);
  auto& x = c.initial;
  if (!(r.only({"u", "v", "w", "p_deg_s", "q_deg_s", "r_deg_s", "theta_deg", "phi_deg", "psi_deg",
                "x1", "y1", "z1"}) &&
        r.number("u", x[state::u], false) && r.number("v", x[state::v], false) &&
        r.number("w", x[state::w], false) && r.degrees("p_deg_s", x[state::p]) &&
        r.degrees("q_deg_s", x[state::q]) && r.degrees("r_deg_s", x[state::r]) &&
        r.degrees("theta_deg", x[state::theta]) && r.degrees("phi_deg", x[state::phi]) &&
        r.degrees("psi_deg", x[state::psi]) && r.number("x1", x[state::x1], false) &&
        r.number("y1", x[state::y1], false) && r.number("z1", x[state::z1], false)))
    return false;
  // The core's plausibility limits (core/state_limits.hpp), named by key.
  struct Limit {
    const char* key;
    int index;
    double limit;
    const char* what;
  };
  const Limit limits[] = {
      {"u", state::u, kMaxVelocity_m_s, "1e4 m/s"},
      {"v", state::v, kMaxVelocity_m_s, "1e4 m/s"},
      {"w", state::w, kMaxVelocity_m_s, "1e4 m/s"},
      {"p_deg_s", state::p, kMaxRate_rad_s, "1e3 rad/s"},
      {"q_deg_s", state::q, kMaxRate_rad_s, "1e3 rad/s"},
      {"r_deg_s", state::r, kMaxRate_rad_s, "1e3 rad/s"},
      {"theta_deg", state::theta, kMaxAngle_rad, "1e6 rad"},
      {"phi_deg", state::phi, kMaxAngle_rad, "1e6 rad"},
      {"psi_deg", state::psi, kMaxAngle_rad, "1e6 rad"},
      {"x1", state::x1, kMaxPosition_m, "1e7 m"},
      {"y1", state::y1, kMaxPosition_m, "1e7 m"},
      {"z1", state::z1, kMaxPosition_m, "1e7 m"},
  };
  for (const Limit& l : limits) {
    if (std::abs(x[static_cast<std::size_t>(l.index)]) > l.limit) {
      err = std::string("initial.") + l.key + ": beyond the plausibility limit of " + l.what;
      return false;
    }
  }
  return true;
}

// A gust's direction is normalised by the core: one of 1e-320 would not
// survive it (its square is zero), so too short a vector is the reader's
// error, named, not the core's.
constexpr double kMinDirectionLength = 1e-9;
double length(const std::array<double, 3>& v) {
  const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (!(m > 0)) return 0;
  const double a = v[0] / m, b = v[1] / m, c = v[2] / m;
  return m * std::sqrt(a * a + b * b + c * c);
}

// A sounding file: '#' lines and blank lines skipped; a header naming the
// columns and their units, then one row per height (examples/cases/README.md).
bool read_sounding(const std::string& path, double ground_msl, bool have_ground, WindSourceSpec& w,
                   std::string& err) {
  std::string text;
  if (!port::host::read_text_file(path, text, err)) return false;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool msl = false, knots = false, header = false;
  const auto bad = [&](const std::string& why) {
    err = path + ":" + std::to_string(line_no) + ": " + why;
    return false;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');)
      cells.push_back(cell);
    if (!header) {
      if (cells.size() != 3 || (cells[0] != "height_agl_m" && cells[0] != "height_msl_m") ||
          cells[1] != "direction_from_deg" || (cells[2] != "speed_m_s" && cells[2] != "speed_kt"))
        return bad(
            "expected the header height_agl_m|height_msl_m,direction_from_deg,speed_m_s|speed_kt");
      msl = cells[0] == "height_msl_m";
      knots = cells[2] == "speed_kt";
      if (msl && !have_ground)
        return bad(
            "heights above sea level need the source's ground_elevation (m above sea level)");
      header = true;
      continue;
    }
    std::array<double, 3> row{};
    bool ok = cells.size() == 3;
    for (std::size_t k = 0; ok && k < 3; ++k) {
      char* end = nullptr;
      row[k] = std::strtod(cells[k].c_str(), &end);
      ok = !cells[k].empty() && end == cells[k].c_str() + cells[k].size() && std::isfinite(row[k]);
    }
    if (!ok) return bad("expected three finite numbers");
    if (msl) row[0] -= ground_msl;
    if (knots) row[2] *= 1852.0 / 3600.0;  // the international knot
    if (!(row[1] >= 0 && row[1] <= 360)) return bad("direction_from_deg must be in [0, 360]");
    if (!(row[2] >= 0 && row[2] <= 200)) return bad("the speed must be in [0, 200] m/s");
    if (!w.sounding.empty() && !(row[0] > w.sounding.back()[0]))
      return bad("heights must be strictly increasing");
    if (w.sounding.size() >= kWindProfileCapacity)
      return bad("more rows than CHUTEDYN_WIND_PROFILE_CAPACITY (" +
                 std::to_string(kWindProfileCapacity) + ")");
    w.sounding.push_back(row);
  }
  if (!header) return bad("no header: not a sounding");
  if (w.sounding.size() < 2) return bad("a sounding needs at least 2 rows");
  return true;
}

// One source object; `where` is its dotted name (wind, wind.sources[2]);
// folder: the case file's, for a sounding's file.
bool read_wind_source(const json& j, const std::string& where, const std::string& folder,
                      WindSourceSpec& w, std::string& err) {
  Reader r(j, where, err);
  std::string type;
  if (!r.text("type", type, true)) return false;
  const std::string context = where + ".type is " + type;
  const auto fail = [&](const char* key, const char* what) {
    err = r.key(key) + ": " + what;
    return false;
  };
  if (type == "still") {
    w.type = WindType::still;
    return r.only({"type"}, context.c_str());
  }
  if (type == "steady") {
    w.type = WindType::steady;
    return r.only({"type", "velocity"}, context.c_str()) && r.vector3("velocity", w.velocity, true);
  }
  if (type == "half_sine_gust") {
    w.type = WindType::half_sine_gust;
    if (!(r.only({"type", "amplitude", "duration", "start", "direction", "steady"},
                 context.c_str()) &&
          r.number("amplitude", w.amplitude, true) && r.number("duration", w.duration, true) &&
          r.number("start", w.start, true) && r.vector3("direction", w.direction, true) &&
          r.vector3("steady", w.steady, false)))
      return false;
    if (!(w.duration > 0)) return fail("duration", "must be > 0");
    if (!(length(w.direction) >= kMinDirectionLength))
      return fail("direction", "must have a length of at least 1e-9 (it gives only a direction)");
    return true;
  }
  if (type == "one_minus_cosine_gust") {
    w.type = WindType::one_minus_cosine_gust;
    std::string shape = "ramp";
    if (!(r.only({"type", "amplitude", "rise_time", "start", "direction", "shape"},
                 context.c_str()) &&
          r.number("amplitude", w.amplitude, true) && r.number("rise_time", w.rise_time, true) &&
          r.number("start", w.start, true) && r.vector3("direction", w.direction, true) &&
          r.text("shape", shape, false)))
      return false;
    if (!(w.rise_time > 0)) return fail("rise_time", "must be > 0");
    if (!(length(w.direction) >= kMinDirectionLength))
      return fail("direction", "must have a length of at least 1e-9 (it gives only a direction)");
    if (shape != "ramp" && shape != "pulse") return fail("shape", "expected \"ramp\" or \"pulse\"");
    w.pulse = shape == "pulse";
    return true;
  }
  if (type == "sounding") {
    w.type = WindType::profile;
    std::string file;
    double ground = 0;
    if (!(r.only({"type", "file", "ground_elevation"}, context.c_str()) &&
          r.text("file", file, true) && r.number("ground_elevation", ground, false)))
      return false;
    if (file.empty()) return fail("file", "an empty path");
    w.sounding_path = file[0] == '/' ? file : folder + file;
    if (!read_sounding(w.sounding_path, ground, r.has("ground_elevation"), w, err)) {
      err = r.key("file") + ": " + err;
      return false;
    }
    apply_sounding(w);
    return true;
  }
  if (type == "profile") {
    w.type = WindType::profile;
    if (!r.only({"type", "points"}, context.c_str())) return false;
    if (!j.contains("points")) return fail("points", "missing required key");
    const json& pts = j.at("points");
    if (!pts.is_array()) return fail("points", "expected an array of [altitude, vx, vy, vz]");
    for (size_t i = 0; i < pts.size(); ++i) {
      const json& p = pts[i];
      const std::string at = r.key("points") + "[" + std::to_string(i) + "]";
      bool ok = p.is_array() && p.size() == 4;
      std::array<double, 4> row{};
      for (size_t k = 0; ok && k < 4; ++k) {
        ok = p[k].is_number() && std::isfinite(p[k].get<double>());
        if (ok) row[k] = p[k].get<double>();
      }
      if (!ok) {
        err = at + ": expected [altitude, vx, vy, vz] as 4 finite numbers";
        return false;
      }
      if (i > 0 && !(row[0] > w.points.back()[0])) {
        err = at + ": altitudes must be strictly increasing";
        return false;
      }
      w.points.push_back(row);
    }
    if (w.points.size() < 2) return fail("points", "needs at least 2 points");
    if (w.points.size() > kWindProfileCapacity)
      return fail("points", ("more points than CHUTEDYN_WIND_PROFILE_CAPACITY (" +
                             std::to_string(kWindProfileCapacity) + ")")
                                .c_str());
    return true;
  }
  if (type == "dryden") {
    w.type = WindType::dryden;
    if (!r.only({"type", "seed", "intensity", "w20", "heading_deg", "airspeed_floor"},
                context.c_str()))
      return false;
    if (!j.contains("seed")) return fail("seed", "missing required key");
    const json& seed = j.at("seed");
    if (!seed.is_number_unsigned()) return fail("seed", "expected a non-negative integer");
    w.seed = seed.get<std::uint64_t>();
    const bool has_intensity = r.has("intensity"), has_w20 = r.has("w20");
    if (has_intensity == has_w20)
      return fail("intensity", "give exactly one of intensity (light, moderate, severe) and w20");
    if (has_intensity) {
      std::string level;
      if (!r.text("intensity", level, true)) return false;
      if (level == "light") {
        w.w20 = dryden_w20_m_s<double>(TurbulenceLevel::light);
      } else if (level == "moderate") {
        w.w20 = dryden_w20_m_s<double>(TurbulenceLevel::moderate);
      } else if (level == "severe") {
        w.w20 = dryden_w20_m_s<double>(TurbulenceLevel::severe);
      } else {
        return fail("intensity", "expected \"light\", \"moderate\" or \"severe\"");
      }
    } else if (!r.number("w20", w.w20, true)) {
      return false;
    }
    if (!(w.w20 >= 0)) return fail("w20", "must be >= 0");
    if (!(r.degrees("heading_deg", w.heading) &&
          r.number("airspeed_floor", w.airspeed_floor, false)))
      return false;
    if (!(w.airspeed_floor > 0)) return fail("airspeed_floor", "must be > 0");
    return true;
  }
  err = r.key("type") + ": unknown wind type '" + type +
        "' (still, steady, half_sine_gust, one_minus_cosine_gust, profile, dryden, sum)";
  return false;
}

bool read_wind(const json& j, Case& c, std::string& err) {
  Reader r(j, "wind", err);
  std::string type;
  if (!r.text("type", type, true)) return false;
  c.wind.sources.clear();
  if (type != "sum") {
    WindSourceSpec w;
    if (!read_wind_source(j, "wind", folder_of(c.path), w, err)) return false;
    c.wind.sources.push_back(w);
    return true;
  }
  if (!r.only({"type", "sources"}, "wind.type is sum")) return false;
  if (!j.contains("sources")) {
    err = "wind.sources: missing required key";
    return false;
  }
  const json& list = j.at("sources");
  if (!list.is_array() || list.empty()) {
    err = "wind.sources: expected a non-empty array of wind objects";
    return false;
  }
  size_t profiles = 0, drydens = 0, half_sines = 0, one_minus_cosines = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "wind.sources[" + std::to_string(i) + "]";
    if (!list[i].is_object()) {
      err = where + ": expected an object, got " + type_name(list[i]);
      return false;
    }
    if (list[i].contains("type") && list[i].at("type") == "sum") {
      err = where + ".type: a sum cannot hold a sum";
      return false;
    }
    WindSourceSpec w;
    if (!read_wind_source(list[i], where, folder_of(c.path), w, err)) return false;
    profiles += w.type == WindType::profile ? 1 : 0;
    drydens += w.type == WindType::dryden ? 1 : 0;
    half_sines += w.type == WindType::half_sine_gust ? 1 : 0;
    one_minus_cosines += w.type == WindType::one_minus_cosine_gust ? 1 : 0;
    if (profiles > 1 || drydens > 1) {
      err = where + ": a sum holds at most one profile and one dryden source";
      return false;
    }
    if (half_sines > WindMix<double>::kMaxGusts || one_minus_cosines > WindMix<double>::kMaxGusts) {
      err = where + ": a sum holds at most " + std::to_string(WindMix<double>::kMaxGusts) +
            " gusts of each kind";
      return false;
    }
    c.wind.sources.push_back(w);
  }
  return true;
}

bool read_integration(const json& j, Case& c, std::string& err) {
  Reader r(j, "integration", err);
  if (!(r.only({"step", "duration", "output_interval"}) && r.number("step", c.step, true) &&
        r.number("duration", c.duration, true) &&
        r.number("output_interval", c.output_interval, true)))
    return false;
  std::int64_t k = 0;
  if (!(c.step > 0)) {
    err = "integration.step: must be > 0";
    return false;
  }
  if (!(c.output_interval > 0) || !whole_multiple(c.output_interval, c.step, k) || k < 1) {
    err = "integration.output_interval: must be a positive multiple of integration.step";
    return false;
  }
  // The limits first: a duration of 1e300 is too long, not a bad multiple.
  if (c.duration >= 0) {
    err = beyond_limit("integration.duration", c.duration / c.step, kMaxStepsPerRun,
                       "steps of integration.step");
    if (err.empty())
      err = beyond_limit("integration.duration", c.duration / c.output_interval + 1, kMaxOutputRows,
                         "rows of integration.output_interval");
    if (!err.empty()) return false;
  }
  if (!(c.duration >= 0) || !whole_multiple(c.duration, c.output_interval, k)) {
    err = "integration.duration: must be a non-negative multiple of integration.output_interval";
    return false;
  }
  return true;
}

bool is_channel_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char ch : name)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  return true;
}

// A finite number in [-1, 1] at `where`.
bool unit_number(const json& v, const std::string& where, double& out, std::string& err) {
  if (!v.is_number()) {
    err = where + ": expected a number, got " + type_name(v);
    return false;
  }
  out = v.get<double>();
  if (!(out >= -1 && out <= 1)) {
    err = where + ": must be a finite number in [-1, 1]";
    return false;
  }
  return true;
}

// controls (MODEL.md section 8): channels, schedule, initial. Needs
// integration.step (read first).
bool read_controls(const json& j, Case& c, std::string& err) {
  Reader r(j, "controls", err);
  if (!r.only({"channels", "schedule", "initial"})) return false;
  ControlsSpec& k = c.controls;
  if (!j.contains("channels")) {
    err = "controls.channels: missing required key";
    return false;
  }
  const json& list = j.at("channels");
  if (!list.is_array() || list.empty()) {
    err = "controls.channels: expected a non-empty array of channel objects";
    return false;
  }
  if (list.size() > static_cast<size_t>(kMaxCaseControlChannels)) {
    err = "controls.channels: " + std::to_string(list.size()) + " channels, more than the " +
          std::to_string(kMaxCaseControlChannels) + " the tools have room for";
    return false;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "controls.channels[" + std::to_string(i) + "]";
    if (!list[i].is_object()) {
      err = where + ": expected an object, got " + type_name(list[i]);
      return false;
    }
    Reader rc(list[i], where, err);
    ControlChannelSpec ch;
    if (!(rc.only({"name", "time_constant", "cx", "cy", "cz", "cl_apex", "cm_apex", "cn_apex"}) &&
          rc.text("name", ch.name, true) && rc.number("time_constant", ch.time_constant, true) &&
          rc.number("cx", ch.cx, false) && rc.number("cy", ch.cy, false) &&
          rc.number("cz", ch.cz, false) && rc.number("cl_apex", ch.cl_apex, false) &&
          rc.number("cm_apex", ch.cm_apex, false) && rc.number("cn_apex", ch.cn_apex, false)))
      return false;
    if (!is_channel_name(ch.name)) {
      err = where + ".name: \"" + ch.name + "\" is not a name of [a-z0-9_]+";
      return false;
    }
    for (const ControlChannelSpec& other : k.channels)
      if (other.name == ch.name) {
        err = where + ".name: \"" + ch.name + "\" names another channel too";
        return false;
      }
    if (!(ch.time_constant >= 0)) {
      err = where + ".time_constant: must be >= 0";
      return false;
    }
    k.channels.push_back(ch);
  }
  const size_t n = k.channels.size();
  if (!j.contains("schedule")) {
    err = "controls.schedule: missing required key";
    return false;
  }
  const json& rows = j.at("schedule");
  if (!rows.is_array() || rows.empty()) {
    err = "controls.schedule: expected a non-empty array of rows [t, c_1, ..., c_n]";
    return false;
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string where = "controls.schedule[" + std::to_string(i) + "]";
    const json& row = rows[i];
    if (!row.is_array() || row.size() != n + 1) {
      err = where + ": expected a row of " + std::to_string(n + 1) +
            " numbers (t and one command per channel)";
      return false;
    }
    ControlScheduleRow out;
    if (!row[0].is_number()) {
      err = where + "[0]: expected a number (the time, s), got " + type_name(row[0]);
      return false;
    }
    out.t = row[0].get<double>();
    if (!std::isfinite(out.t)) {
      err = where + "[0]: must be a finite number";
      return false;
    }
    if (i == 0 && out.t != 0) {
      err = where + "[0]: the first row must be at t = 0";
      return false;
    }
    if (i > 0 && !(out.t > k.schedule.back().t)) {
      err = where + "[0]: times must increase strictly";
      return false;
    }
    if (!whole_multiple(out.t, c.step, out.step)) {
      err = where + "[0]: t must be a whole number of integration.step";
      return false;
    }
    for (size_t ch = 0; ch < n; ++ch) {
      double cmd = 0;
      if (!unit_number(row[ch + 1], where + "[" + std::to_string(ch + 1) + "]", cmd, err))
        return false;
      out.commands.push_back(cmd);
    }
    k.schedule.push_back(out);
  }
  k.initial.assign(n, 0.0);
  if (j.contains("initial")) {
    const json& a = j.at("initial");
    if (!a.is_array() || a.size() != n) {
      err = "controls.initial: expected an array of " + std::to_string(n) +
            " positions (one per channel)";
      return false;
    }
    for (size_t ch = 0; ch < n; ++ch)
      if (!unit_number(a[ch], "controls.initial[" + std::to_string(ch) + "]", k.initial[ch], err))
        return false;
  }
  return true;
}

// guidance (examples/guidance/README.md). Needs controls, the ground and
// integration (read first).
bool read_guidance(const json& j, Case& c, std::string& err) {
  Reader r(j, "guidance", err);
  GuidanceSpec& g = c.guidance;
  g.enabled = true;
  if (!r.only({"target", "slip_channels", "authority", "gain", "wind_time_constant",
               "min_time_to_go", "predict_interval", "scratch_step", "gnss", "wind_speed_mean",
               "wind_speed_sigma"}))
    return false;
  const auto fail = [&](const std::string& key, const std::string& what) {
    err = "guidance." + key + ": " + what;
    return false;
  };
  if (c.controls.channels.empty())
    return fail("slip_channels", "the case has no controls.channels");
  if (!(c.origin_altitude > 0))
    return fail("target", "needs the ground: environment.origin_altitude > 0");
  if (c.controls.schedule.size() != 1)
    return fail("slip_channels",
                "controls.schedule must hold only its row at t = 0: the guidance commands");
  const auto pair = [&](const char* key, std::array<double, 2>& out) {
    if (!j.contains(key)) return fail(key, "missing required key");
    const json& v = j.at(key);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      return fail(key, "expected an array of 2 numbers");
    out = {v[0].get<double>(), v[1].get<double>()};
    if (!std::isfinite(out[0]) || !std::isfinite(out[1]))
      return fail(key, "must hold finite numbers");
    return true;
  };
  if (!pair("target", g.target) || !pair("authority", g.authority)) return false;
  if (!(g.authority[0] > 0 && g.authority[1] > 0)) return fail("authority", "must be > 0 (m/s)");
  if (!j.contains("slip_channels")) return fail("slip_channels", "missing required key");
  const json& names = j.at("slip_channels");
  if (!names.is_array() || names.size() != 2 || !names[0].is_string() || !names[1].is_string())
    return fail("slip_channels", "expected the names of 2 channels (along body x, along body y)");
  for (size_t i = 0; i < 2; ++i) {
    const std::string name = names[i].get<std::string>();
    int found = -1;
    for (size_t k = 0; k < c.controls.channels.size(); ++k)
      if (c.controls.channels[k].name == name) found = static_cast<int>(k);
    if (found < 0)
      return fail("slip_channels", "\"" + name + "\" is not a channel of controls.channels");
    g.slip_channels[i] = found;
  }
  if (g.slip_channels[0] == g.slip_channels[1])
    return fail("slip_channels", "two different channels");
  if (!(r.number("gain", g.gain, false) &&
        r.number("wind_time_constant", g.wind_time_constant, false) &&
        r.number("min_time_to_go", g.min_time_to_go, false) &&
        r.number("predict_interval", g.predict_interval, false) &&
        r.number("scratch_step", g.scratch_step, false) &&
        r.number("wind_speed_mean", g.wind_speed_mean, false) &&
        r.number("wind_speed_sigma", g.wind_speed_sigma, false)))
    return false;
  if (!(g.gain > 0 && g.gain <= 2)) return fail("gain", "must be in (0, 2]");
  if (!(g.wind_time_constant > 0)) return fail("wind_time_constant", "must be > 0 (s)");
  if (!(g.min_time_to_go >= 0)) return fail("min_time_to_go", "must be >= 0 (s)");
  if (!(g.wind_speed_mean >= 0 && g.wind_speed_mean <= 30))
    return fail("wind_speed_mean", "must be in [0, 30] m/s");
  if (!(g.wind_speed_sigma >= 0 && g.wind_speed_sigma <= 10))
    return fail("wind_speed_sigma", "must be in [0, 10] m/s");
  std::int64_t k = 0;
  if (!(g.scratch_step >= c.step && g.scratch_step <= 1) ||
      !whole_multiple(g.scratch_step, c.step, k))
    return fail("scratch_step", "must be a whole number of integration.step, at most 1 s");
  if (r.has("gnss")) {
    const json* gnss = r.object("gnss", false);
    if (gnss == nullptr) return false;
    Reader rg(*gnss, "guidance.gnss", err);
    if (!(rg.only({"interval", "sigma_position", "sigma_velocity", "seed"}) &&
          rg.number("interval", g.gnss_interval, false) &&
          rg.number("sigma_position", g.gnss_sigma_position, false) &&
          rg.number("sigma_velocity", g.gnss_sigma_velocity, false)))
      return false;
    if (gnss->contains("seed")) {
      const json& seed = gnss->at("seed");
      if (!seed.is_number_unsigned()) return fail("gnss.seed", "expected a non-negative integer");
      g.gnss_seed = seed.get<std::uint64_t>();
    }
  }
  if (!(g.gnss_interval > 0 && g.gnss_interval <= 10) ||
      !whole_multiple(g.gnss_interval, c.step, k) || k < 1)
    return fail("gnss.interval", "must be a whole number of integration.step, at most 10 s");
  if (!(g.predict_interval > 0 && g.predict_interval <= 60) ||
      !whole_multiple(g.predict_interval, g.gnss_interval, k) || k < 1)
    return fail("predict_interval", "must be a whole number of gnss.interval, at most 60 s");
  if (!(g.gnss_sigma_position >= 0 && g.gnss_sigma_position <= 100))
    return fail("gnss.sigma_position", "must be in [0, 100] m");
  if (!(g.gnss_sigma_velocity >= 0 && g.gnss_sigma_velocity <= 10))
    return fail("gnss.sigma_velocity", "must be in [0, 10] m/s");
  return true;
}

bool read_case_json(const json& root, Case& c, std::string& err) {
  if (!root.is_object()) {
    err = std::string("expected a JSON object at the top level, got ") + type_name(root);
    return false;
  }
  Reader r(root, "", err);
  if (!(r.only({"name", "description", "environment", "model", "canopy", "payload", "initial",
                "wind", "controls", "guidance", "release", "integration"}) &&
        r.text("name", c.name, true) && r.text("description", c.description, false)))
    return false;
  if (r.has("environment")) {
    const json* e = r.object("environment", false);
    if (e == nullptr) return false;
    Reader re(*e, "environment", err);
    if (!re.number("origin_altitude", c.origin_altitude, false)) return false;
  }
  if (r.has("release")) {
    const json* g = r.object("release", false);
    if (g == nullptr) return false;
    Reader rg(*g, "release", err);
    ReleaseSpec& rel = c.release;
    if (!(rg.only({"latitude_deg", "longitude_deg", "height"}) &&
          rg.number("latitude_deg", rel.latitude_deg, true) &&
          rg.number("longitude_deg", rel.longitude_deg, true) &&
          rg.number("height", rel.height_m, true)))
      return false;
    if (!(rel.latitude_deg >= -90 && rel.latitude_deg <= 90)) {
      err = "release.latitude_deg: must be in [-90, 90]";
      return false;
    }
    if (!(rel.longitude_deg >= -180 && rel.longitude_deg <= 180)) {
      err = "release.longitude_deg: must be in [-180, 180]";
      return false;
    }
    if (!(rel.height_m >= -1e4 && rel.height_m <= 1e6)) {
      err = "release.height: must be in [-10000, 1000000] m above the WGS84 ellipsoid";
      return false;
    }
    rel.given = true;
  }
  if (r.has("model")) {
    const json* m = r.object("model", false);
    if (m == nullptr) return false;
    Reader rm(*m, "model", err);
    if (!rm.text("attitude", c.attitude, false)) return false;
    if (c.attitude != "euler" && c.attitude != "quaternion") {
      err = "model.attitude: \"" + c.attitude + "\" is not euler or quaternion";
      return false;
    }
  }
  const json* canopy = r.object("canopy", true);
  if (canopy == nullptr) return false;
  const json* payload = r.object("payload", true);
  if (payload == nullptr || !read_parameters(root, c, err) || !read_aero_paths(*canopy, c, err))
    return false;
  if (r.has("initial")) {
    const json* initial = r.object("initial", false);
    if (initial == nullptr || !read_initial(*initial, c, err)) return false;
  }
  // The standard atmosphere's range at the start, named here by its keys
  // rather than by the simulator's init().
  if (c.params.environment.atmosphere == AtmosphereModel::us1976) {
    const double msl_m = c.params.environment.origin_altitude_msl_m - c.initial[state::z1];
    using Range = Us1976Atmosphere<double>;
    if (!(msl_m >= Range::min_altitude_m && msl_m <= Range::max_altitude_m)) {
      err = "initial.z1: the start is " + std::to_string(msl_m) +
            " m above mean sea level (environment.origin_altitude_msl - initial.z1), outside "
            "the standard atmosphere's -5 km to 20 km";
      return false;
    }
  }
  const json* wind = r.object("wind", true);
  if (wind == nullptr || !read_wind(*wind, c, err)) return false;
  const json* integration = r.object("integration", true);
  if (integration == nullptr || !read_integration(*integration, c, err)) return false;
  if (r.has("controls")) {
    const json* controls = r.object("controls", false);
    if (controls == nullptr || !read_controls(*controls, c, err)) return false;
  }
  if (!r.has("guidance")) return true;
  const json* guidance = r.object("guidance", false);
  return guidance != nullptr && read_guidance(*guidance, c, err);
}

}  // namespace

void apply_sounding(WindSourceSpec& w) {
  w.points.clear();
  for (const std::array<double, 3>& row : w.sounding) {
    const double speed = row[2] * w.sounding_speed_scale;
    const double from = deg_to_rad(row[1] + w.sounding_direction_offset_deg);
    w.points.push_back({row[0], -speed * std::cos(from), -speed * std::sin(from), 0.0});
  }
}

std::vector<std::string> case_input_files(const Case& c) {
  std::vector<std::string> files{c.path};
  if (!c.aero_table_path.empty()) files.push_back(c.aero_table_path);
  if (!c.aero_grid_path.empty()) files.push_back(c.aero_grid_path);
  for (const WindSourceSpec& w : c.wind.sources)
    if (!w.sounding_path.empty()) files.push_back(w.sounding_path);
  return files;
}

bool whole_multiple(double value, double base, std::int64_t& k) {
  const double q = value / base;
  const double r = std::round(q);
  // Beyond 2^53 a double holds no fraction to test, and the conversion
  // below would overflow: no such multiple is taken.
  constexpr double kLargestWhole = 9007199254740992.0;
  if (!(std::isfinite(q) && std::abs(q) <= kLargestWhole &&
        std::abs(q - r) <= 1e-9 * std::max(1.0, std::abs(q))))
    return false;
  k = static_cast<std::int64_t>(r);
  return true;
}

namespace {
// A CSV of finite numbers under a fixed header (spaces and tabs ignored,
// blank lines skipped); errors name the file and the line.
bool parse_numbers(const std::string& text, const std::string& path, const std::string& header,
                   std::size_t columns, std::vector<std::vector<double>>& rows,
                   std::string& error) {
  rows.clear();
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool header_seen = false;
  const std::string n = std::to_string(columns);
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank line
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (!header_seen) {
      std::string compact;
      for (char ch : line)
        if (ch != ' ' && ch != '\t') compact += ch;
      if (compact != header) {
        error = where + "expected the header '" + header + "'";
        return false;
      }
      header_seen = true;
      continue;
    }
    std::vector<double> v(columns);
    const char* p = line.c_str();
    for (std::size_t i = 0; i < columns; ++i) {
      const char* end = parse_decimal(p, v[i]);
      if (end == nullptr) {
        error = where + "expected " + n + " finite decimal numbers (" + header + ")";
        return false;
      }
      p = end;
      while (*p == ' ' || *p == '\t')
        ++p;
      if (i + 1 < columns) {
        if (*p != ',') {
          error = where + "expected " + n + " comma-separated numbers (" + header + ")";
          return false;
        }
        ++p;
      }
    }
    if (*p != '\0') {
      error = where + "unexpected text after the " + n + "th number";
      return false;
    }
    rows.push_back(std::move(v));
  }
  if (!header_seen) {
    error = path + ": empty table (expected the header '" + header + "')";
    return false;
  }
  return true;
}
}  // namespace

bool parse_aero_table(const std::string& text, const std::string& path, std::vector<TableRow>& rows,
                      std::string& error) {
  std::vector<std::vector<double>> numbers;
  if (!parse_numbers(text, path, "alpha_deg,CL,CD,CM_apex", 4, numbers, error)) return false;
  rows.clear();
  for (const auto& v : numbers)
    rows.push_back({v[0], v[1], v[2], v[3]});
  // The core checks the shape (monotonic, range, size) for each scalar; check
  // it here once in double so the message can name the file and the row.
  AeroTableData<double> table;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (table.add_point(deg_to_rad(rows[i].alpha_deg), rows[i].cl, rows[i].cd, rows[i].cm_apex) !=
        Status::ok) {
      error = path + ": " + status_name(Status::table_too_long) + " (" +
              std::to_string(kTableCapacity) + ")";
      return false;
    }
  }
  const Status s = table.validate();
  if (s != Status::ok) {
    error = path + ": " + status_name(s);
    return false;
  }
  return true;
}

bool parse_aero_grid(const std::string& text, const std::string& path, std::vector<GridRow>& rows,
                     std::string& error) {
  std::vector<std::vector<double>> numbers;
  if (!parse_numbers(text, path, kAeroGridHeader, 8, numbers, error)) return false;
  rows.clear();
  for (const auto& v : numbers)
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
  // Alpha-major and rectangular: the first alpha's rows give the azimuths,
  // every alpha repeats them in order.
  std::size_t per_alpha = 0;
  while (per_alpha < rows.size() && rows[per_alpha].alpha_deg == rows[0].alpha_deg)
    ++per_alpha;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t i = k / (per_alpha ? per_alpha : 1), j = k % (per_alpha ? per_alpha : 1);
    if (rows[k].alpha_deg != rows[i * per_alpha].alpha_deg ||
        rows[k].azimuth_deg != rows[j].azimuth_deg || rows.size() % per_alpha != 0) {
      error = path + ": row " + std::to_string(k + 1) +
              ": expected every alpha_deg to list the first one's azimuth_deg values, in order "
              "(alpha-major grid)";
      return false;
    }
  }
  // The core's checks, once in double, so the message names the file.
  HostGrid<double> grid;
  const Status s = make_grid_from_rows(rows, grid);
  if (s != Status::ok) {
    error = path + ": " + status_name(s);
    return false;
  }
  return true;
}

bool load_aero_table(const std::string& path, std::vector<TableRow>& rows, std::string& error) {
  std::string text;
  return chutedyn::port::host::read_text_file(path, text, error) &&
         parse_aero_table(text, path, rows, error);
}

bool load_aero_grid(const std::string& path, std::vector<GridRow>& rows, std::string& error) {
  std::string text;
  return chutedyn::port::host::read_text_file(path, text, error) &&
         parse_aero_grid(text, path, rows, error);
}

namespace {

// JSON allows a key twice in one object and nlohmann's parser keeps the
// last: a case written that way would run with a value its author may not
// have meant. This walk of the parser's events finds the first repeat and
// its dotted path.
class RepeatedKeyFinder : public nlohmann::json_sax<json> {
 public:
  std::string repeated;  // the path of the first repeated key, or empty

  bool null() override { return value(); }
  bool boolean(bool /*val*/) override { return value(); }
  bool number_integer(number_integer_t /*val*/) override { return value(); }
  bool number_unsigned(number_unsigned_t /*val*/) override { return value(); }
  bool number_float(number_float_t /*val*/, const string_t& /*s*/) override { return value(); }
  bool string(string_t& /*val*/) override { return value(); }
  bool binary(binary_t& /*val*/) override { return value(); }
  bool start_object(std::size_t /*elements*/) override {
    levels_.push_back(Level{true, {}, path_of_value()});
    return true;
  }
  bool key(string_t& val) override {
    Level& level = levels_.back();
    const std::string path = level.path.empty() ? val : level.path + "." + val;
    if (std::find(level.keys.begin(), level.keys.end(), val) != level.keys.end()) {
      repeated = path;
      return false;  // stops the walk
    }
    level.keys.push_back(val);
    pending_ = path;
    return true;
  }
  bool end_object() override { return end(); }
  bool start_array(std::size_t /*elements*/) override {
    levels_.push_back(Level{false, {}, path_of_value()});
    return true;
  }
  bool end_array() override { return end(); }
  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& /*ex*/) override {
    return false;
  }

 private:
  struct Level {
    bool object;
    std::vector<std::string> keys;
    std::string path;
  };
  // The path of the value about to start: its key's, or its array's.
  std::string path_of_value() {
    if (levels_.empty()) return {};
    const Level& level = levels_.back();
    return level.object ? pending_ : level.path + "[]";
  }
  bool value() { return true; }
  bool end() {
    levels_.pop_back();
    return true;
  }
  std::vector<Level> levels_;
  std::string pending_;
};

}  // namespace

bool parse_case(const std::string& text, const std::string& path, Case& out, std::string& error) {
  json root;
  // Every error of the parser is caught, not only a syntax error: a number
  // beyond double's range (1e400, a 400-digit integer) is its out_of_range,
  // anywhere in the file.
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    error = path + ": not valid JSON: " + e.what();
    return false;
  } catch (const json::out_of_range& e) {
    error = path + ": a number out of range (beyond a double's): " + e.what();
    return false;
  } catch (const json::exception& e) {
    error = path + ": cannot read the JSON: " + e.what();
    return false;
  }
  RepeatedKeyFinder finder;
  (void)json::sax_parse(text, &finder);  // the text parsed above: only a repeat stops it
  if (!finder.repeated.empty()) {
    error = path + ": " + finder.repeated +
            ": given twice in one object (JSON would keep the last silently)";
    return false;
  }
  Case c;
  c.path = path;
  std::string err;
  // The reader checks each value's type before it takes it; a library
  // error it did not foresee is still a reader's error, not an abort.
  bool read = false;
  try {
    read = read_case_json(root, c, err);
  } catch (const json::exception& e) {
    err = std::string("cannot read the case: ") + e.what();
  }
  if (!read) {
    error = path + ": " + err;
    return false;
  }
  // The physical checks of the core, in double, so they are reported here
  // with the file name before anything runs (and before any table is read).
  const Status s = c.params.validate();
  if (s != Status::ok) {
    error = path + ": " + status_name(s);
    return false;
  }
  out = std::move(c);
  return true;
}

bool load_case(const std::string& path, Case& out, std::string& error) {
  std::string text;
  Case c;
  if (!(chutedyn::port::host::read_text_file(path, text, error) &&
        parse_case(text, path, c, error)))
    return false;
  if (!load_case_tables(c, error)) return false;
  out = std::move(c);
  return true;
}

bool load_case_tables(Case& c, std::string& error) {
  if (!c.aero_grid_path.empty()) {
    if (!load_aero_grid(c.aero_grid_path, c.grid, error)) {
      error = c.path + ": canopy.aero_grid: " + error;
      return false;
    }
  } else if (!load_aero_table(c.aero_table_path, c.table, error)) {
    error = c.path + ": canopy.aero_table: " + error;
    return false;
  }
  return true;
}

}  // namespace chutedyn::host
