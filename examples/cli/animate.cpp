#include "animate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "decimal.hpp"

namespace chutedyn::host {
namespace {

struct Row {
  double t, x1, z1, theta, phi, psi;  // s, m, m, rad
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ','))
    cells.push_back(cell);
  return cells;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v + 0.0);  // + 0.0: no "-0.00"
  return buf;
}

// "v1;v2;..." of one attribute over the frames.
template <class F>
std::string values(const std::vector<Row>& frames, F f) {
  std::string s;
  for (std::size_t i = 0; i < frames.size(); ++i)
    s += (i == 0 ? "" : ";") + f(frames[i]);
  return s;
}

}  // namespace

bool animate_svg(const std::string& csv_text, const AnimationOptions& options, std::string& svg,
                 std::string& error) {
  std::stringstream in(csv_text);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  header = split(line);
  const char* names[] = {"t", "x1", "z1", "theta", "phi", "psi"};
  std::size_t column[6];
  for (int k = 0; k < 6; ++k) {
    const auto it = std::find(header.begin(), header.end(), names[k]);
    if (it == header.end()) {
      error = std::string("the CSV has no column '") + names[k] + "'";
      return false;
    }
    column[k] = static_cast<std::size_t>(it - header.begin());
  }
  const double deg = 3.14159265358979323846 / 180.0;
  std::vector<Row> rows;
  int data_row = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    ++data_row;
    const std::vector<std::string> cells = split(line);
    double v[6];
    for (int k = 0; k < 6; ++k) {
      const char* end =
          column[k] < cells.size() ? parse_decimal(cells[column[k]].c_str(), v[k]) : nullptr;
      while (end != nullptr && (*end == ' ' || *end == '\t'))
        ++end;
      if (end == nullptr || *end != '\0') {
        error = "data row " + std::to_string(data_row) + ": column '" + names[k] +
                "' is not a finite decimal number";
        return false;
      }
    }
    rows.push_back({v[0], v[1], v[2], v[3] * deg, v[4] * deg, v[5] * deg});
  }
  if (rows.size() < 2) {
    error = "the CSV needs at least two rows";
    return false;
  }
  // Evenly thinned, first and last row kept.
  const std::size_t n =
      std::min<std::size_t>(rows.size(), static_cast<std::size_t>(std::max(2, options.max_frames)));
  std::vector<Row> frames;
  for (std::size_t i = 0; i < n; ++i)
    frames.push_back(rows[i * (rows.size() - 1) / (n - 1)]);
  const double duration = frames.back().t - frames.front().t;

  // Left panel: the body z axis in Earth axes is (c02, c12, c22); seen from
  // the side (x right, z down on the screen), the payload is l (c02, c22)
  // from the canopy centroid.
  const double l = options.payload_distance_m, cx = 150, cy = 90, scale = 120 / l;
  const auto axis = [](const Row& r) {
    const double c02 =
        std::cos(r.phi) * std::sin(r.theta) * std::cos(r.psi) + std::sin(r.phi) * std::sin(r.psi);
    const double c22 = std::cos(r.phi) * std::cos(r.theta);
    return std::make_pair(c02, c22);
  };
  const auto px = [&](const Row& r) { return number(cx + scale * l * axis(r).first); };
  const auto py = [&](const Row& r) { return number(cy + scale * l * axis(r).second); };
  // SVG's rotate(a) turns the screen's down (0, 1) to (-sin a, cos a). The
  // canopy is drawn about the origin inside a group translated to the
  // centroid, so the rotation needs no centre (which some renderers ignore).
  const auto tilt = [&](const Row& r) {
    const auto a = axis(r);
    return number(std::atan2(-a.first, a.second) / deg);
  };
  // Right panel: trajectory fitted into 260 x 240 px at one scale.
  double xmin = 1e300, xmax = -1e300, hmin = 1e300, hmax = -1e300;
  for (const Row& r : rows) {
    xmin = std::min(xmin, r.x1), xmax = std::max(xmax, r.x1);
    hmin = std::min(hmin, -r.z1), hmax = std::max(hmax, -r.z1);
  }
  const double span = std::max({xmax - xmin, hmax - hmin, 1.0}), k = 240 / span;
  const auto tx = [&](const Row& r) { return number(320 + 10 + k * (r.x1 - xmin)); };
  const auto ty = [&](const Row& r) { return number(30 + k * (hmax - (-r.z1))); };
  std::string path;
  for (const Row& r : frames)
    path += (path.empty() ? "M" : " L") + tx(r) + " " + ty(r);

  const std::string anim = "dur=\"" + number(duration) + "s\" repeatCount=\"indefinite\"";
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"300\" "
       "viewBox=\"0 0 600 300\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"600\" height=\"300\" fill=\"white\"/>\n"
    << "<text x=\"10\" y=\"18\">swing, side view (canopy centroid held still)</text>\n"
    << "<text x=\"330\" y=\"18\">trajectory: x1 against altitude, " << number(span)
    << " m across</text>\n"
    << "<text x=\"10\" y=\"292\">t = " << number(frames.front().t) << " to "
    << number(frames.back().t) << " s, real time, looped; " << frames.size()
    << " frames</text>\n"
    // Rigging line and payload.
    << "<line x1=\"" << number(cx) << "\" y1=\"" << number(cy) << "\" x2=\"" << px(frames[0])
    << "\" y2=\"" << py(frames[0]) << "\" stroke=\"#555\">\n"
    << "<animate attributeName=\"x2\" values=\"" << values(frames, px) << "\" " << anim << "/>\n"
    << "<animate attributeName=\"y2\" values=\"" << values(frames, py) << "\" " << anim << "/>\n"
    << "</line>\n"
    << "<rect id=\"payload\" x=\"-8\" y=\"-8\" width=\"16\" height=\"16\" fill=\"#b33\" "
       "transform=\"translate("
    << px(frames[0]) << " " << py(frames[0]) << ")\">\n"
    << "<animateTransform attributeName=\"transform\" type=\"translate\" values=\""
    << values(frames, [&](const Row& r) { return px(r) + " " + py(r); }) << "\" " << anim << "/>\n"
    << "</rect>\n"
    // Canopy: a dome opening toward the payload, turned with the body axis.
    << "<g transform=\"translate(" << number(cx) << " " << number(cy) << ")\">\n"
    << "<path id=\"canopy\" d=\"M -45 0 A 45 30 0 0 1 45 0 Z\" fill=\"#36c\" transform=\"rotate("
    << tilt(frames[0]) << ")\">\n"
    << "<animateTransform attributeName=\"transform\" type=\"rotate\" values=\""
    << values(frames, tilt) << "\" " << anim << "/>\n"
    << "</path>\n</g>\n"
    // Trajectory and the moving canopy position.
    << "<path d=\"" << path << "\" fill=\"none\" stroke=\"#999\"/>\n"
    << "<circle id=\"position\" r=\"4\" fill=\"#36c\" cx=\"" << tx(frames[0]) << "\" cy=\""
    << ty(frames[0]) << "\">\n"
    << "<animate attributeName=\"cx\" values=\"" << values(frames, tx) << "\" " << anim << "/>\n"
    << "<animate attributeName=\"cy\" values=\"" << values(frames, ty) << "\" " << anim << "/>\n"
    << "</circle>\n"
    << "</svg>\n";
  svg = o.str();
  return true;
}

}  // namespace chutedyn::host
