// body_shapes.cpp -- meshes of the analytic body shapes, the procedural
// boat hull, mesh validation and mass properties (marea/body_shapes.hpp).
#include "marea/body_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "logged_error.hpp"

namespace marea {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

using detail::num;

Error bad_shape(const Logger& log, const std::string& what) { return detail::logged_error(log, "body.bad_shape", what); }

struct MeshBuilder {
  TriangleMesh m;
  uint32_t add(const Vec3d& v) {
    m.vertices.push_back(v);
    return static_cast<uint32_t>(m.vertices.size() - 1);
  }
  void tri(uint32_t a, uint32_t b, uint32_t c) { m.triangles.push_back({a, b, c}); }
  void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {  // a b c d counter-clockwise
    tri(a, b, c);
    tri(a, c, d);
  }
};

TriangleMesh box_mesh(const Vec3d& size) {
  const double hx = size[0] / 2, hy = size[1] / 2, hz = size[2] / 2;
  MeshBuilder b;
  for (int k = 0; k < 8; ++k) b.add({(k & 1) ? hx : -hx, (k & 2) ? hy : -hy, (k & 4) ? hz : -hz});
  // Faces, counter-clockwise from outside.
  b.quad(0, 4, 6, 2);  // -x
  b.quad(1, 3, 7, 5);  // +x
  b.quad(0, 1, 5, 4);  // -y
  b.quad(2, 6, 7, 3);  // +y
  b.quad(0, 2, 3, 1);  // -z
  b.quad(4, 5, 7, 6);  // +z
  return b.m;
}

// Icosahedron subdivided `levels` times, on the sphere of radius r.
TriangleMesh sphere_mesh(double r, int levels) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  MeshBuilder b;
  const Vec3d v[12] = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                       {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  auto unit = [](Vec3d a) {
    const double l = std::sqrt(dot(a, a));
    return Vec3d{a[0] / l, a[1] / l, a[2] / l};
  };
  for (const Vec3d& a : v) b.add(unit(a));
  b.m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t c) {
      const auto key = std::minmax(a, c);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3d& x = b.m.vertices[a];
      const Vec3d& y = b.m.vertices[c];
      const uint32_t i = b.add(unit({x[0] + y[0], x[1] + y[1], x[2] + y[2]}));
      mid.emplace(key, i);
      return i;
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& t : b.m.triangles) {
      const uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    b.m.triangles = std::move(next);
  }
  for (Vec3d& x : b.m.vertices) x = {r * x[0], r * x[1], r * x[2]};
  return b.m;
}

// A surface of revolution about y: profile points (radius, y) from the
// bottom to the top; a zero radius at either end closes it with a pole, a
// non-zero one with a flat cap.
TriangleMesh revolve(const std::vector<std::pair<double, double>>& profile, int segments) {
  MeshBuilder b;
  std::vector<std::vector<uint32_t>> rings;
  for (const auto& [rad, y] : profile) {
    std::vector<uint32_t> ring;
    if (rad <= 0.0) {
      ring.assign(static_cast<size_t>(segments), b.add({0.0, y, 0.0}));
    } else {
      for (int s = 0; s < segments; ++s) {
        const double a = 2 * kPi * s / segments;
        ring.push_back(b.add({rad * std::cos(a), y, -rad * std::sin(a)}));
      }
    }
    rings.push_back(std::move(ring));
  }
  const auto S = static_cast<size_t>(segments);
  for (size_t k = 0; k + 1 < rings.size(); ++k) {
    const auto& lo = rings[k];
    const auto& hi = rings[k + 1];
    for (size_t s = 0; s < S; ++s) {
      const size_t t = (s + 1) % S;
      // Outward: angle a grows counter-clockwise seen from +y (x -> -z).
      if (lo[s] != lo[t]) b.tri(lo[s], lo[t], hi[t]);
      if (hi[s] != hi[t]) b.tri(lo[s], hi[t], hi[s]);
    }
  }
  if (profile.front().first > 0.0) {
    const uint32_t c = b.add({0.0, profile.front().second, 0.0});
    for (size_t s = 0; s < S; ++s) b.tri(c, rings.front()[(s + 1) % S], rings.front()[s]);
  }
  if (profile.back().first > 0.0) {
    const uint32_t c = b.add({0.0, profile.back().second, 0.0});
    for (size_t s = 0; s < S; ++s) b.tri(c, rings.back()[s], rings.back()[(s + 1) % S]);
  }
  return b.m;
}

// The boat: stations from the bow (s = 0, at z = -L/2) to the transom
// (s = 1, z = +L/2); each section a U from the starboard deck edge down to
// the keel and up to the port deck edge. Half-beam grows as a quarter sine
// over the fore 60 % and stays full aft; the keel rises toward the bow.
TriangleMesh boat_mesh(double length, int detail) {
  const double beam = 0.38 * length, depth = 0.15 * length;
  const int level = std::clamp(detail - 1, 0, 3);  // detail 2 (the default): 13 stations x 9 points, 232 triangles
  const int stations = 6 * (1 << level) + 1, around = 4 * (1 << level) + 1;
  MeshBuilder b;
  std::vector<std::vector<uint32_t>> sec;
  for (int k = 0; k < stations; ++k) {
    const double s = static_cast<double>(k) / (stations - 1);
    const double z = -length / 2 + s * length;
    const double half = beam / 2 * std::pow(std::sin(kPi / 2 * std::min(1.0, s / 0.6)), 0.8);
    const double keel_depth = depth * (0.35 + 0.65 * std::min(1.0, s / 0.5));
    std::vector<uint32_t> ring;
    for (int a = 0; a < around; ++a) {
      const double th = kPi * a / (around - 1);  // 0: starboard (+x) deck edge, pi: port
      const double x = half * std::cos(th);
      const double y = depth - keel_depth * std::pow(std::sin(th), 0.6);
      ring.push_back(b.add({x, y, z}));
    }
    sec.push_back(std::move(ring));
  }
  const auto A = static_cast<size_t>(around);
  // The hull between stations (k toward the bow, k + 1 aft).
  for (size_t k = 0; k + 1 < sec.size(); ++k)
    for (size_t a = 0; a + 1 < A; ++a) b.quad(sec[k][a], sec[k + 1][a], sec[k + 1][a + 1], sec[k][a + 1]);
  // The deck: between the starboard (a = 0) and port (a = A - 1) edges.
  for (size_t k = 0; k + 1 < sec.size(); ++k) b.quad(sec[k][0], sec[k][A - 1], sec[k + 1][A - 1], sec[k + 1][0]);
  // The transom: a fan from its centre.
  const auto& t = sec.back();
  double cy = 0;
  for (uint32_t i : t) cy += b.m.vertices[i][1];
  const uint32_t c = b.add({0.0, cy / static_cast<double>(A), length / 2});
  for (size_t a = 0; a + 1 < A; ++a) b.tri(c, t[a + 1], t[a]);
  b.tri(c, t[0], t[A - 1]);
  // The bow: station 0 has no beam; its U collapses onto the stem line and
  // is closed by a fan from its starboard deck corner (zero area: it only
  // keeps the mesh closed).
  const auto& f = sec.front();
  for (size_t a = 1; a + 1 < A; ++a) b.tri(f[0], f[a], f[a + 1]);
  return b.m;
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]])) / 6.0;
  return v;
}

}  // namespace

const char* to_string(BodyShape shape) {
  switch (shape) {
    case BodyShape::box: return "box";
    case BodyShape::sphere: return "sphere";
    case BodyShape::cylinder: return "cylinder";
    case BodyShape::capsule: return "capsule";
    case BodyShape::boat: return "boat";
    case BodyShape::mesh: return "mesh";
  }
  return "?";
}

Result<TriangleMesh> make_body_mesh(const BodyShapeDesc& d, const Logger& log) {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (d.detail < 0 || d.detail > 5) return bad_shape(log, "detail = " + std::to_string(d.detail) + ": must be in [0, 5]");
  const int segments = 8 << d.detail;
  switch (d.shape) {
    case BodyShape::box:
      for (int i = 0; i < 3; ++i)
        if (!in(d.size_m[static_cast<size_t>(i)], 1e-3, 1e4))
          return bad_shape(log, "size_m[" + std::to_string(i) + "] = " + num(d.size_m[static_cast<size_t>(i)]) +
                                    ": must be in [0.001, 10000] m");
      return box_mesh(d.size_m);
    case BodyShape::sphere:
      if (!in(d.radius_m, 1e-3, 1e4)) return bad_shape(log, "radius_m = " + num(d.radius_m) + ": must be in [0.001, 10000] m");
      return sphere_mesh(d.radius_m, std::min(d.detail + 1, 5));
    case BodyShape::cylinder:
    case BodyShape::capsule: {
      if (!in(d.radius_m, 1e-3, 1e4)) return bad_shape(log, "radius_m = " + num(d.radius_m) + ": must be in [0.001, 10000] m");
      const double lo_h = d.shape == BodyShape::capsule ? 0.0 : 1e-3;
      if (!in(d.height_m, lo_h, 1e4)) return bad_shape(log, "height_m = " + num(d.height_m) + ": must be in [" + num(lo_h) + ", 10000] m");
      const double r = d.radius_m, h = d.height_m / 2;
      if (d.shape == BodyShape::cylinder) return revolve({{r, -h}, {r, h}}, segments);
      std::vector<std::pair<double, double>> prof;
      const int rings = std::max(2, segments / 4);
      for (int k = 0; k <= rings; ++k) {  // lower hemisphere, pole first
        const double a = -kPi / 2 + kPi / 2 * k / rings;
        prof.emplace_back(r * std::cos(a), -h + r * std::sin(a));
      }
      for (int k = 0; k <= rings; ++k) {  // upper hemisphere, pole last
        const double a = kPi / 2 * k / rings;
        prof.emplace_back(r * std::cos(a), h + r * std::sin(a));
      }
      prof.front().first = 0.0;
      prof.back().first = 0.0;
      return revolve(prof, segments);
    }
    case BodyShape::boat:
      if (!in(d.length_m, 0.1, 500)) return bad_shape(log, "length_m = " + num(d.length_m) + ": must be in [0.1, 500] m");
      return boat_mesh(d.length_m, d.detail);
    case BodyShape::mesh:
      return bad_shape(log, "shape = mesh: give the mesh itself (load_obj_mesh), not a size");
  }
  return bad_shape(log, "unknown shape");
}

Result<void> validate_mesh(const TriangleMesh& m, const std::string& name, const Logger& log) {
  if (m.triangles.size() < 4)
    return bad_shape(log, name + ": " + std::to_string(m.triangles.size()) + " triangles; a closed mesh needs at least 4");
  for (size_t i = 0; i < m.vertices.size(); ++i)
    for (double c : m.vertices[i])
      if (!std::isfinite(c)) return bad_shape(log, name + ": vertex " + std::to_string(i) + " is not finite");
  // Every directed edge once, and its reverse once: closed and consistently oriented.
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = tri[static_cast<size_t>(e)], b = tri[static_cast<size_t>((e + 1) % 3)];
      if (a >= m.vertices.size() || b >= m.vertices.size())
        return bad_shape(log, name + ": triangle " + std::to_string(t) + " indexes a vertex that does not exist");
      if (++edges[{a, b}] > 1)
        return bad_shape(log, name + ": edge " + std::to_string(a) + "-" + std::to_string(b) +
                                  " is used twice in the same direction (inconsistent orientation or a non-manifold edge)");
    }
  }
  for (const auto& [e, n] : edges)
    if (edges.find({e.second, e.first}) == edges.end())
      return bad_shape(log, name + ": edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                                " has no opposite triangle: the mesh is not closed");
  const double v = signed_volume(m);
  if (!(v > 0))
    return bad_shape(log, name + ": volume " + num(v) + " m^3 is not positive (triangles must be counter-clockwise seen from outside)");
  return {};
}

Result<TriangleMesh> load_obj_mesh(const std::string& path, const Logger& log) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return detail::logged_error(log, "body.bad_file", path + ": cannot be opened");
  TriangleMesh m;
  char line[4096];
  int lineno = 0;
  Error bad{};
  bool failed = false;
  while (!failed && std::fgets(line, sizeof line, f)) {
    ++lineno;
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    if (s.rfind("v ", 0) == 0) {
      Vec3d v{};
      if (std::sscanf(s.c_str() + 2, "%lf %lf %lf", &v[0], &v[1], &v[2]) != 3) {
        bad = {"body.bad_file", path + ":" + std::to_string(lineno) + ": a vertex needs three numbers"};
        failed = true;
      }
      m.vertices.push_back(v);
    } else if (s.rfind("f ", 0) == 0) {
      std::vector<uint32_t> idx;
      size_t p = 2;
      while (p < s.size() && !failed) {
        while (p < s.size() && s[p] == ' ') ++p;
        if (p >= s.size()) break;
        const long i = std::strtol(s.c_str() + p, nullptr, 10);
        const long n = static_cast<long>(m.vertices.size());
        const long k = i < 0 ? n + i : i - 1;  // negative: relative to the vertices read so far
        if (i == 0 || k < 0 || k >= n) {
          bad = {"body.bad_file", path + ":" + std::to_string(lineno) + ": face index " + std::to_string(i) +
                                      " is not one of the " + std::to_string(n) + " vertices read so far"};
          failed = true;
        }
        idx.push_back(static_cast<uint32_t>(k));
        while (p < s.size() && s[p] != ' ') ++p;  // skip "/vt/vn"
      }
      if (!failed && idx.size() < 3) {
        bad = {"body.bad_file", path + ":" + std::to_string(lineno) + ": a face needs at least three vertices"};
        failed = true;
      }
      for (size_t k = 1; !failed && k + 1 < idx.size(); ++k) m.triangles.push_back({idx[0], idx[k], idx[k + 1]});
    }
  }
  const bool read_error = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) return detail::logged_error(log, bad.id.c_str(), bad.message);
  if (read_error) return detail::logged_error(log, "body.bad_file", path + ": read error");
  if (Result<void> ok = validate_mesh(m, path, log); !ok) return ok.error();
  return m;
}

MassProperties mass_properties(const TriangleMesh& m, double density) {
  MassProperties mp;
  double vol = 0;
  Vec3d first{0, 0, 0};
  Mat3d second{};
  for (const auto& t : m.triangles) {
    const Vec3d& a = m.vertices[t[0]];
    const Vec3d& b = m.vertices[t[1]];
    const Vec3d& c = m.vertices[t[2]];
    const double v = dot(a, cross(b, c)) / 6.0;
    const Vec3d s{a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
    vol += v;
    for (size_t i = 0; i < 3; ++i) first[i] += v * s[i] / 4.0;
    for (size_t i = 0; i < 3; ++i)
      for (size_t j = 0; j < 3; ++j)
        second[i][j] += v / 20.0 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + s[i] * s[j]);
  }
  mp.volume_m3 = vol;
  mp.mass_kg = density * vol;
  if (!(vol > 0)) return mp;
  for (size_t i = 0; i < 3; ++i) mp.centroid_m[i] = first[i] / vol;
  // Second moment about the centroid, then I = tr(C) 1 - C, times density.
  Mat3d cc{};
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) cc[i][j] = second[i][j] - vol * mp.centroid_m[i] * mp.centroid_m[j];
  const double tr = cc[0][0] + cc[1][1] + cc[2][2];
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) mp.inertia_kgm2[i][j] = density * ((i == j ? tr : 0.0) - cc[i][j]);
  return mp;
}

}  // namespace marea
