// A drop on the map (examples/cli/map_output.hpp, `run` and `montecarlo`
// with --geojson and --kml): the release point where the case puts it, the
// trajectory's points back in metres where the CSV has them, the CEP
// circles at the report's radii, the sigma ellipses at Mahalanobis
// distance 1 and 2 of the landings' own covariance (computed here from the
// CSV), rings closed and counterclockwise, well-formed KML, and the
// refusals of the release keys; the KML's placemarks and coordinates are the
// GeoJSON's, with heights above the ground.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "chutedyn/earth/wgs84.hpp"
#include "cli_support.hpp"
#include "test_support.hpp"

namespace chutedyn {
namespace {

using json = nlohmann::json;
using test::case_path;
using test::CliResult;
using test::read_text;
using test::run_cli;
using test::scratch_dir;

std::string q(const std::string& s) {
  return "'" + s + "'";
}

earth::LocalTangentPlane<double> release_plane(double lat, double lon, double h) {
  earth::LocalTangentPlane<double> p;
  EXPECT_EQ(p.init({deg_to_rad(lat), deg_to_rad(lon), h}), Status::ok);
  return p;
}

// [lon, lat, h] back to north, east, down about the plane's origin.
Vector3<double> ned_of(const earth::LocalTangentPlane<double>& p, const json& c) {
  Vector3<double> ned;
  EXPECT_EQ(p.geodetic_to_ned({deg_to_rad(c[1].get<double>()), deg_to_rad(c[0].get<double>()),
                               c[2].get<double>()},
                              ned),
            Status::ok);
  return ned;
}

// A KML placemark as the file has it: its name, geometry element,
// altitude mode and coordinates (longitude, latitude, altitude each).
struct KmlPlacemark {
  std::string name, geometry, altitude_mode;
  std::vector<std::array<double, 3>> coordinates;
};

// The text between open and close after `from` (advanced past close).
std::string between(const std::string& s, const std::string& open, const std::string& close,
                    std::size_t& from) {
  const std::size_t a = s.find(open, from);
  if (a == std::string::npos) return {};
  const std::size_t b = s.find(close, a + open.size());
  if (b == std::string::npos) return {};
  from = b + close.size();
  return s.substr(a + open.size(), b - a - open.size());
}

std::vector<KmlPlacemark> kml_placemarks(const std::string& kml) {
  std::vector<KmlPlacemark> out;
  std::size_t at = 0;
  for (std::string pm; !(pm = between(kml, "<Placemark>", "</Placemark>", at)).empty();) {
    KmlPlacemark p;
    std::size_t k = 0;
    p.name = between(pm, "<name>", "</name>", k);
    const std::size_t g = pm.find('<', k);
    p.geometry = pm.substr(g + 1, pm.find('>', g) - g - 1);
    p.altitude_mode = between(pm, "<altitudeMode>", "</altitudeMode>", k);
    std::istringstream coords(between(pm, "<coordinates>", "</coordinates>", k));
    for (std::string t; coords >> t;) {
      std::array<double, 3> c{};
      EXPECT_EQ(std::sscanf(t.c_str(), "%lf,%lf,%lf", &c[0], &c[1], &c[2]), 3) << t;
      p.coordinates.push_back(c);
    }
    out.push_back(p);
  }
  return out;
}

// The KML of a layer against its GeoJSON, feature by feature: the names
// (KML's with the flight and run appended), the geometry, each vertex's
// longitude and latitude, and its altitude as KML's mode says: a ring's on
// the ground, a point or line's the height above the model's flat ground,
// release_above_ground_m - z1 with z1 the GeoJSON vertex's down coordinate
// on the release point's tangent plane (not the ellipsoid height less the
// ground's: the tangent plane leaves the ellipsoid by d^2 / 2R, 2 mm at
// 160 m).
void expect_kml_is_the_geojson(const std::string& kml, const json& fc,
                               const earth::LocalTangentPlane<double>& plane,
                               double release_above_ground_m) {
  const std::vector<KmlPlacemark> placemarks = kml_placemarks(kml);
  ASSERT_EQ(placemarks.size(), fc["features"].size());
  ASSERT_GT(placemarks.size(), 2u);
  for (std::size_t i = 0; i < placemarks.size(); ++i) {
    const KmlPlacemark& p = placemarks[i];
    const json& f = fc["features"][i];
    std::string name = f["properties"]["name"].get<std::string>();
    if (f["properties"].contains("flight"))
      name += " (" + f["properties"]["flight"].get<std::string>() + ")";
    if (f["properties"].contains("run"))
      name += " " + std::to_string(f["properties"]["run"].get<long>());
    EXPECT_EQ(p.name, name);
    const std::string type = f["geometry"]["type"].get<std::string>();
    json vertices = f["geometry"]["coordinates"];
    if (type == "Point") vertices = json::array({vertices});
    if (type == "Polygon") vertices = vertices[0];
    const bool ring = type == "Polygon";
    EXPECT_EQ(p.geometry, type) << name;
    EXPECT_EQ(p.altitude_mode, ring ? "clampToGround" : "relativeToGround") << name;
    ASSERT_EQ(p.coordinates.size(), vertices.size()) << name;
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      EXPECT_NEAR(p.coordinates[k][0], vertices[k][0].get<double>(), 1e-12) << name;
      EXPECT_NEAR(p.coordinates[k][1], vertices[k][1].get<double>(), 1e-12) << name;
      const double height = release_above_ground_m - ned_of(plane, vertices[k])(2);
      // Both files to 1 mm (1e-9 deg is 0.1 mm): 1.5 mm.
      EXPECT_NEAR(p.coordinates[k][2], ring ? 0.0 : height, ring ? 0.0 : 1.5e-3) << name;
    }
  }
}

const json& feature(const json& fc, const std::string& name) {
  for (const json& f : fc["features"])
    if (f["properties"]["name"] == name) return f;
  ADD_FAILURE() << "no feature " << name;
  static const json none;
  return none;
}

TEST(GeodeticMap, RunTrajectoryIsTheCsvOnTheTangentPlaneAtTheRelease) {
  const std::string dir = scratch_dir("run");
  const CliResult r =
      run_cli("run " + q(case_path("aeroconical-shear.json")) + " -o " + q(dir + "/r.csv") +
                  " --geojson " + q(dir + "/r.geojson") + " --kml " + q(dir + "/r.kml"),
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json fc = json::parse(read_text(dir + "/r.geojson"));
  EXPECT_EQ(fc["type"], "FeatureCollection");
  const json& release = feature(fc, "release")["geometry"]["coordinates"];
  EXPECT_NEAR(release[0].get<double>(), -1.8, 1e-9);  // the case's release.*
  EXPECT_NEAR(release[1].get<double>(), 51.2, 1e-9);
  EXPECT_NEAR(release[2].get<double>(), 440.0, 1e-3);
  const test::Csv csv = test::parse_csv(read_text(dir + "/r.csv"));
  const json& line = feature(fc, "trajectory")["geometry"]["coordinates"];
  ASSERT_EQ(line.size(), csv.rows.size());
  const auto plane = release_plane(51.2, -1.8, 440.0);
  double worst = 0;
  for (std::size_t i = 0; i < csv.rows.size(); i += 37) {
    const Vector3<double> ned = ned_of(plane, line[i]);
    // The file's digits: 1e-9 deg is 0.1 mm, heights to 1 mm.
    worst = std::max({worst, std::abs(ned(0) - csv.rows[i][test::Csv::x1]),
                      std::abs(ned(1) - csv.rows[i][test::Csv::y1]),
                      std::abs(ned(2) - csv.rows[i][test::Csv::z1])});
  }
  EXPECT_LT(worst, 1e-3);
  // And by the ellipsoid's radii: the last point's offsets in degrees are
  // its metres over the meridian and prime-vertical radii (to the second
  // order in the drift over the radius, 1e-4 here).
  const double e2 = earth::Wgs84<double>::e2, a = earth::Wgs84<double>::a_m;
  const double s2 = std::pow(std::sin(deg_to_rad(51.2)), 2);
  const double m = a * (1 - e2) / std::pow(1 - e2 * s2, 1.5), n = a / std::sqrt(1 - e2 * s2);
  const auto& last = csv.rows.back();
  const json& end = line.back();
  EXPECT_NEAR(deg_to_rad(end[1].get<double>() - 51.2) * m, last[test::Csv::x1],
              1e-4 * std::abs(last[test::Csv::x1]) + 1e-3);
  EXPECT_NEAR(deg_to_rad(end[0].get<double>() + 1.8) * n * std::cos(deg_to_rad(51.2)),
              last[test::Csv::y1], 1e-4 * std::abs(last[test::Csv::y1]) + 1e-3);
  EXPECT_GT(last[test::Csv::y1], 50.0);  // the shear carries it east
  // The KML: well-formed, the same placemarks.
  ASSERT_EQ(std::system(("xmllint --noout " + q(dir + "/r.kml")).c_str()), 0);
  const std::string kml = read_text(dir + "/r.kml");
  // Every placemark's coordinates are the GeoJSON's, its heights above the
  // ground (the release 340 m above it); the trajectory's are the CSV's
  // 340 - z1.
  expect_kml_is_the_geojson(kml, fc, plane, 340.0);
  const std::vector<KmlPlacemark> placemarks = kml_placemarks(kml);
  ASSERT_FALSE(placemarks.empty());
  ASSERT_EQ(placemarks.front().coordinates.size(), csv.rows.size());
  for (std::size_t i = 0; i < csv.rows.size(); i += 37)
    EXPECT_NEAR(placemarks.front().coordinates[i][2], 340.0 - csv.rows[i][test::Csv::z1], 2e-3);
  EXPECT_NE(kml.find("<name>trajectory</name><LineString>"), std::string::npos);
  EXPECT_NE(kml.find("relativeToGround"), std::string::npos);
  // The release point in the KML is 340 m above the ground.
  EXPECT_NE(kml.find("-1.800000000,51.200000000,340.000</coordinates>"), std::string::npos);
}

TEST(GeodeticMap, FootprintCirclesAndEllipsesAreTheCampaignsOwn) {
  const std::string dir = scratch_dir("footprint");
  const CliResult r =
      run_cli("montecarlo " + q(case_path("aeroconical-shear.json")) +
                  " --runs 60 --duration 40 -o " + q(dir + "/mc.csv") + " --geojson " +
                  q(dir + "/mc.geojson") + " --kml " + q(dir + "/mc.kml"),
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json fc = json::parse(read_text(dir + "/mc.geojson"));
  const auto plane = release_plane(51.2, -1.8, 440.0);
  // The landings from the CSV (columns landing_x_m, landing_y_m).
  std::istringstream in(read_text(dir + "/mc.csv"));
  std::string header, row;
  std::getline(in, header);
  std::vector<std::string> names;
  for (std::stringstream hs(header); std::getline(hs, row, ',');)
    names.push_back(row);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t cx = column("landing_x_m"), cy = column("landing_y_m");
  std::vector<double> x, y;
  while (std::getline(in, row)) {
    std::vector<std::string> cells;
    for (std::stringstream rs(row); std::getline(rs, header, ',');)
      cells.push_back(header);
    x.push_back(std::stod(cells[cx]));
    y.push_back(std::stod(cells[cy]));
  }
  ASSERT_EQ(x.size(), 60u);
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / 60.0;
    my += y[i] / 60.0;
  }
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx) / 59.0;
    sxy += (x[i] - mx) * (y[i] - my) / 59.0;
    syy += (y[i] - my) * (y[i] - my) / 59.0;
  }
  std::size_t landings = 0;
  for (const json& f : fc["features"])
    landings += f["properties"]["name"] == "landing";
  EXPECT_EQ(landings, 60u);
  const Vector3<double> mean =
      ned_of(plane, feature(fc, "mean landing point")["geometry"]["coordinates"]);
  EXPECT_NEAR(mean(0), mx, 2e-3);  // the CSV's 10 digits, the file's 0.1 mm
  EXPECT_NEAR(mean(1), my, 2e-3);
  EXPECT_NEAR(mean(2), 340.0, 1e-3);  // on the ground
  // CEP50's radius is the report's, and every vertex is that far from the mean.
  const json& cep50 = feature(fc, "CEP50");
  const double radius = cep50["properties"]["radius_m"].get<double>();
  const std::size_t at = r.out.find("CEP50 ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(radius, std::stod(r.out.substr(at + 6)), 5e-4);
  const auto ring_of = [&](const json& f) {
    std::vector<Vector3<double>> v;
    for (const json& c : f["geometry"]["coordinates"][0])
      v.push_back(ned_of(plane, c));
    return v;
  };
  const std::vector<Vector3<double>> circle = ring_of(cep50);
  ASSERT_EQ(circle.size(), 73u);
  EXPECT_LT((circle.front() - circle.back()).norm(), 1e-9);  // closed
  for (const Vector3<double>& v : circle)
    EXPECT_NEAR(std::hypot(v(0) - mean(0), v(1) - mean(1)), radius, 2e-3);
  // Counterclockwise in (east, north): the shoelace area is positive, and a
  // circle's is pi r^2 to the polygon's (1 - 0.13 %).
  const auto area = [](const std::vector<Vector3<double>>& v) {
    double s = 0;
    for (std::size_t i = 0; i + 1 < v.size(); ++i)
      s += v[i](1) * v[i + 1](0) - v[i + 1](1) * v[i](0);
    return s / 2;
  };
  EXPECT_NEAR(area(circle), kPi<double> * radius * radius, 2e-3 * kPi<double> * radius * radius);
  // The ellipses: every vertex at Mahalanobis distance 1 (and 2) of the
  // covariance of the CSV's landings.
  const double det = sxx * syy - sxy * sxy;
  for (const auto& [name, k] : {std::pair<const char*, double>{"1-sigma ellipse", 1.0},
                                std::pair<const char*, double>{"2-sigma ellipse", 2.0}}) {
    const std::vector<Vector3<double>> e = ring_of(feature(fc, name));
    ASSERT_EQ(e.size(), 73u);
    for (const Vector3<double>& v : e) {
      const double dx = v(0) - mx, dy = v(1) - my;
      const double d2 = (syy * dx * dx - 2 * sxy * dx * dy + sxx * dy * dy) / det;
      EXPECT_NEAR(std::sqrt(d2), k, 2e-3) << name;
    }
    EXPECT_GT(area(e), 0) << name;
    // Area pi k^2 sqrt(det), to the polygon's.
    EXPECT_NEAR(area(e), kPi<double> * k * k * std::sqrt(det),
                3e-3 * kPi<double> * k * k * std::sqrt(det));
  }
  ASSERT_EQ(std::system(("xmllint --noout " + q(dir + "/mc.kml")).c_str()), 0);
  EXPECT_NE(read_text(dir + "/mc.kml").find("<name>CEP95</name><Polygon>"), std::string::npos);
  expect_kml_is_the_geojson(read_text(dir + "/mc.kml"), fc, plane, 340.0);
}

TEST(GeodeticMap, GuidedFootprintHasBothFlightsAndTheTarget) {
  const std::string dir = scratch_dir("guided");
  const CliResult r =
      run_cli("montecarlo " + q(case_path("aeroconical-guided.json")) + " --runs 4 --geojson " +
                  q(dir + "/g.geojson") + " --kml " + q(dir + "/g.kml"),
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json fc = json::parse(read_text(dir + "/g.geojson"));
  int guided = 0, unguided = 0;
  for (const json& f : fc["features"])
    if (f["properties"]["name"] == "landing") {
      guided += f["properties"]["flight"] == "guided";
      unguided += f["properties"]["flight"] == "unguided";
    }
  EXPECT_EQ(guided, 4);
  EXPECT_EQ(unguided, 4);
  const Vector3<double> target =
      ned_of(release_plane(51.2, -1.8, 500.0), feature(fc, "target")["geometry"]["coordinates"]);
  EXPECT_NEAR(target(0), 0.0, 1e-3);  // guidance.target: below the release
  EXPECT_NEAR(target(1), 0.0, 1e-3);
  EXPECT_NEAR(target(2), 400.0, 1e-3);
  // The KML's placemarks, "landing (guided) 3" and the like, are the GeoJSON's.
  expect_kml_is_the_geojson(read_text(dir + "/g.kml"), fc, release_plane(51.2, -1.8, 500.0), 400.0);
}

TEST(GeodeticMap, ReleaseKeysAreCheckedAndMapsNeedThem) {
  const std::string dir = scratch_dir("keys");
  const std::string text = read_text(case_path("aeroconical-shear.json"));
  const auto with_release = [&](const std::string& release) {
    std::string t = text;
    const std::size_t a = t.find("\"release\"");
    const std::size_t b = t.find("},", a) + 2;
    t.replace(a, b - a, release.empty() ? "" : "\"release\": " + release + ",");
    // The table next to the case.
    std::ofstream(dir + "/case.json") << t;
    std::ofstream(dir + "/aeroconical.csv") << read_text(case_path("aeroconical.csv"));
    return dir + "/case.json";
  };
  const struct {
    const char* release;
    const char* message;
  } bad[] = {
      {R"({"latitude_deg": 91, "longitude_deg": 0, "height": 0})",
       "release.latitude_deg: must be in [-90, 90]"},
      {R"({"latitude_deg": 0, "longitude_deg": -180.5, "height": 0})",
       "release.longitude_deg: must be in [-180, 180]"},
      {R"({"latitude_deg": 0, "longitude_deg": 0, "height": 2e6})", "release.height: must be in"},
      {R"({"latitude_deg": 0, "longitude_deg": 0})", "release.height"},
      {R"({"latitude_deg": 0, "longitude_deg": 0, "height": 0, "altitude": 1})",
       "release.altitude"},
      {R"({"latitude_deg": "north", "longitude_deg": 0, "height": 0})", "release.latitude_deg"},
      {R"([51, -1, 400])", "release"},
  };
  for (const auto& b : bad) {
    const CliResult r = run_cli("run " + q(with_release(b.release)), dir);
    EXPECT_EQ(r.exit_code, 2) << b.release;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.release << ": " << r.err;
  }
  const std::string none = with_release("");
  CliResult r = run_cli("run " + q(none) + " --geojson " + q(dir + "/x.geojson"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("need the case's release point (release.*)"), std::string::npos) << r.err;
  EXPECT_FALSE(test::exists(dir + "/x.geojson"));
  r = run_cli("montecarlo " + q(none) + " --runs 2 --kml " + q(dir + "/x.kml"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(test::exists(dir + "/x.kml"));
  r = run_cli("montecarlo " + q(case_path("aeroconical-shear.json")) + " --runs 2 --shard 0/2 -o " +
                  q(dir + "/s") + " --geojson " + q(dir + "/x.geojson"),
              dir);
  EXPECT_EQ(r.exit_code, 2);  // maps are of a whole campaign
  // A hostile name stays text in both formats.
  std::string t = text;
  t.replace(t.find("\"aeroconical-shear\""), 19, R"("<a href=\"x\">&amp;</a>\u0001`rm`")");
  std::ofstream(dir + "/case.json") << t;
  r = run_cli("run " + q(dir + "/case.json") + " --geojson " + q(dir + "/h.geojson") + " --kml " +
                  q(dir + "/h.kml") + " -o " + q(dir + "/h.csv"),
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(read_text(dir + "/h.geojson"))["name"], "<a href=\"x\">&amp;</a>\x01`rm`");
  ASSERT_EQ(std::system(("xmllint --noout " + q(dir + "/h.kml")).c_str()), 0);
}

}  // namespace
}  // namespace chutedyn
