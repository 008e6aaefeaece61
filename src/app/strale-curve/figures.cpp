#include "app/strale-curve/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "geometry/curves/bezier.h"
#include "geometry/curves/conics.h"
#include "geometry/curves/knots.h"
#include "geometry/curves/subdivision.h"
#include "geometry/curves/surface_mesh.h"
#include "geometry/curves/trim_region.h"

namespace strale::curve_tool {

namespace {

using curves::NurbsCurve;
using math::Vec3;

Vec2 xy(const Vec3& p) {
  return {p.x, p.y};
}

std::vector<Vec2> sample(const NurbsCurve& c, int n = 600) {
  std::vector<Vec2> out;
  const curves::CurveSampler s(c);
  std::vector<Vec3> pts(n);
  s.sample_uniform(n, pts.data());
  for (const Vec3& p : pts) out.push_back(xy(p));
  return out;
}

std::vector<Vec2> flat(const std::vector<Vec3>& p) {
  std::vector<Vec2> out;
  for (const Vec3& q : p) out.push_back(xy(q));
  return out;
}

void add_control(Panel& p, const std::vector<Vec3>& pts, bool closed = false) {
  p.lines.push_back({flat(pts), kGrey, 1.2, true, closed});
  for (const Vec3& q : pts) p.markers.push_back({xy(q), kBlack, 3.5, false});
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::vector<Vec3> control_points(const NurbsCurve& c) {
  std::vector<Vec3> out;
  for (int i = 0; i < c.size(); ++i) out.push_back(c.control_point(i));
  return out;
}

// Closed uniform B-spline of a polygon (points wrapped degree times).
NurbsCurve closed_bspline(const std::vector<Vec3>& poly, int p) {
  std::vector<Vec3> pts = poly;
  for (int i = 0; i < p; ++i) pts.push_back(poly[i]);
  return NurbsCurve::make(p, curves::uniform_knots(int(pts.size()), p), pts);
}

const std::vector<Vec3> kPolygon = {{0, 0, 0},  {4, 1, 0},  {6, 5, 0}, {3, 8, 0},
                                    {-1, 6, 0}, {-3, 3, 0}, {-2, 1, 0}};

double distance_to(const std::vector<Vec3>& pts, const std::vector<Vec2>& curve) {
  double worst = 0;
  for (const Vec3& p : pts) {
    double best = 1e300;
    for (size_t i = 0; i + 1 < curve.size(); ++i) {
      const Vec2 d = curve[i + 1] - curve[i];
      const Vec2 q = Vec2{p.x, p.y} - curve[i];
      const double t = std::clamp((q.x * d.x + q.y * d.y) / (d.x * d.x + d.y * d.y), 0.0, 1.0);
      best = std::min(best, std::hypot(q.x - d.x * t, q.y - d.y * t));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

Figure nurbs_weights() {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0}, {2, 3, 0}, {3, 1, 0}, {4, 0, 0},
                               {5, 3, 0}, {6, 4, 0}, {7, 2, 0}, {8, 0, 0}};
  Panel panel;
  panel.title = "Cubic NURBS, 9 points, W5 varied";
  add_control(panel, p);
  const Color colors[] = {kGreen, kBlue, kOrange, kRed};
  const double ws[] = {0.5, 1, 2, 5};
  for (int k = 0; k < 4; ++k) {
    std::vector<double> w(9, 1.0);
    w[5] = ws[k];
    const auto c = NurbsCurve::make(3, {0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 6, 6, 6}, p, w);
    panel.lines.push_back({sample(c), colors[k], 2});
    panel.legend.push_back({"W5 = " + fmt("%g", ws[k]), colors[k]});
  }
  panel.labels.push_back({xy(p[5]), "P5"});
  Figure f;
  f.panel_size = 560;
  f.panels.push_back(panel);
  f.caption =
      "knots 0,0,0,0,1,2,3,4,5,6,6,6,6, points P0..P8:\na larger W5 pulls the curve towards P5";
  return f;
}

Figure circle() {
  std::vector<Vec3> twelve;
  for (int i = 0; i <= 12; ++i)
    twelve.push_back({std::cos(i * M_PI / 6), std::sin(i * M_PI / 6), 0});
  const auto approx = NurbsCurve::make(3, curves::clamped_knots(13, 3), twelve);
  const auto exact = curves::nurbs_circle();
  std::vector<Vec2> truth;
  for (int i = 0; i <= 360; ++i)
    truth.push_back({std::cos(i * M_PI / 180), std::sin(i * M_PI / 180)});
  double rmin = 1e9, rmax = 0, emax = 0;
  for (int i = 0; i <= 100000; ++i) {
    rmin = std::min(rmin, math::length(approx.point(10.0 * i / 100000)));
    rmax = std::max(rmax, math::length(approx.point(10.0 * i / 100000)));
    emax = std::max(emax, std::fabs(math::length(exact.point(4.0 * i / 100000)) - 1));
  }
  Panel a;
  a.title = "Clamped cubic B-spline, 13 points";
  a.lines.push_back({truth, kGrey, 1, true});
  add_control(a, twelve);
  a.lines.push_back({sample(approx, 1000), kRed, 2});
  a.legend.push_back({"radius " + fmt("%.3f", rmin) + " .. " + fmt("%.3f", rmax), kRed});
  Panel b;
  b.title = "Quadratic NURBS, 9 points";
  b.lines.push_back({truth, kGrey, 1, true});
  add_control(b, control_points(exact));
  b.lines.push_back({sample(exact, 1000), kBlue, 2});
  b.legend.push_back({"radius error " + fmt("%.1e", emax), kBlue});
  b.labels.push_back({{1, -1}, "corner weights 1/sqrt(2)", kBlack, {-310, -10}});
  Figure f;
  f.panels = {a, b};
  f.panel_size = 460;
  f.caption =
      "12 equidistant points on the circle (the first repeated): spiky at the\n"
      "closing point and inside the circle. The NURBS circle is exact.";
  return f;
}

Figure de_casteljau() {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 3, 0}, {4, 3.2, 0}, {5, 0.2, 0}};
  Panel panel;
  panel.title = "de Casteljau: P(0.5) and P(0.25)";
  add_control(panel, p);
  std::vector<Vec2> curve;
  for (int i = 0; i <= 300; ++i) curve.push_back(xy(curves::de_casteljau(p, i / 300.0)));
  panel.lines.push_back({curve, kBlue, 2});
  const auto lv = curves::de_casteljau_levels(p, 0.5);
  panel.lines.push_back({flat(lv[1]), kGreen, 1.5});
  panel.lines.push_back({flat(lv[2]), kOrange, 1.5});
  const char* names[] = {"A", "B", "C", "D"};
  for (int i = 0; i < 4; ++i) panel.labels.push_back({xy(p[i]), names[i]});
  const char* mids[] = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) {
    panel.markers.push_back({xy(lv[1][i]), kGreen, 3.5, true});
    panel.labels.push_back({xy(lv[1][i]), mids[i], kGreen});
  }
  panel.markers.push_back({xy(lv[2][0]), kOrange, 3.5, true});
  panel.markers.push_back({xy(lv[2][1]), kOrange, 3.5, true});
  panel.labels.push_back({xy(lv[2][0]), "d", kOrange});
  panel.labels.push_back({xy(lv[2][1]), "e", kOrange});
  panel.markers.push_back({xy(lv[3][0]), kRed, 5, true});
  panel.labels.push_back({xy(lv[3][0]), "f = P(0.5)", kRed, {-40, 22}});
  // Repeating on A a d f gives P(0.25).
  const std::vector<Vec3> left = {p[0], lv[1][0], lv[2][0], lv[3][0]};
  const auto lv2 = curves::de_casteljau_levels(left, 0.5);
  panel.lines.push_back({flat(lv2[1]), kPurple, 1, true});
  panel.lines.push_back({flat(lv2[2]), kPurple, 1, true});
  panel.markers.push_back({xy(lv2[3][0]), kPurple, 4.5, true});
  panel.labels.push_back({xy(lv2[3][0]), "P(0.25)", kPurple, {8, 14}});
  panel.legend = {{"curve", kBlue}, {"a b c", kGreen}, {"d e", kOrange}, {"on A a d f", kPurple}};
  Figure f;
  f.panel_size = 640;
  f.panels.push_back(panel);
  f.caption =
      "a, b, c: midpoints of the sides; d, e: of ab and bc;\nf, the midpoint of de, is P(0.5)";
  return f;
}

Figure midpoint() {
  const auto spline = closed_bspline(kPolygon, 3);
  const auto curve = sample(spline, 4000);
  Figure f;
  f.panel_size = 400;
  const double ms[] = {8, 6, 4};
  const Color colors[] = {kBlue, kRed, kOrange};
  std::string caption = "farthest from the cubic B-spline after 7 steps (polygon 9 wide):";
  for (int k = 0; k < 3; ++k) {
    curves::SubdivisionOptions o{curves::Scheme::Midpoint, 7, true, ms[k]};
    const auto q = curves::subdivide(kPolygon, o);
    const double d = distance_to(q, curve);
    Panel p;
    p.title = "Midpoint method, M = " + fmt("%g", ms[k]);
    add_control(p, kPolygon, true);
    p.lines.push_back({curve, kGrey, 5});
    p.lines.push_back({flat(q), colors[k], 1.8, false, true});
    p.legend = {{"cubic B-spline", kGrey}, {"M = " + fmt("%g", ms[k]) + ", 7 steps", colors[k]}};
    f.panels.push_back(p);
    caption += " M=" + fmt("%g", ms[k]) + " " + fmt(d < 1e-3 ? "%.0e" : "%.2f", d) + ",";
  }
  caption.pop_back();
  f.caption =
      caption +
      "\nM = 8 is the cubic B-spline's own rule (P[i-1] + 6 P[i] + P[i+1]) / 8; M = 6 is not:"
      "\nit applies the limit mask (1, 4, 1) / 6 at every step and converges to a tighter curve.";
  f.panel_size = 430;
  return f;
}

Figure chaikin() {
  Figure f;
  const std::vector<Vec3> open(kPolygon.begin(), kPolygon.end() - 1);
  for (bool closed : {false, true}) {
    Panel p;
    p.title = closed ? "Chaikin, closed" : "Chaikin, open (ends kept)";
    const auto& poly = closed ? kPolygon : open;
    add_control(p, poly, closed);
    const Color colors[] = {kGreen, kOrange, kBlue};
    const int levels[] = {1, 2, 5};
    for (int k = 0; k < 3; ++k) {
      const auto q = curves::subdivide(poly, {curves::Scheme::Chaikin, levels[k], closed});
      p.lines.push_back({flat(q), colors[k], k == 2 ? 2.2 : 1.2, false, closed});
      p.legend.push_back({fmt("%g", levels[k]) + (levels[k] == 1 ? " step" : " steps"), colors[k]});
    }
    if (closed) {
      p.lines.push_back({sample(closed_bspline(kPolygon, 2), 800), kRed, 1, true});
      p.legend.push_back({"quadratic B-spline", kRed});
    }
    f.panels.push_back(p);
  }
  f.panel_size = 460;
  f.caption = "corner cutting at 1/4 and 3/4: the limit is the uniform quadratic B-spline";
  return f;
}

Figure fourpoint() {
  Figure f;
  const std::vector<Vec3> open(kPolygon.begin(), kPolygon.end() - 1);
  for (bool closed : {false, true}) {
    Panel p;
    p.title = closed ? "4-point scheme, closed" : "4-point scheme, open";
    const auto& poly = closed ? kPolygon : open;
    add_control(p, poly, closed);
    const Color colors[] = {kGreen, kBlue};
    const int levels[] = {1, 5};
    for (int k = 0; k < 2; ++k) {
      const auto q = curves::subdivide(poly, {curves::Scheme::FourPoint, levels[k], closed});
      p.lines.push_back({flat(q), colors[k], k == 1 ? 2.2 : 1.2, false, closed});
      p.legend.push_back({fmt("%g", levels[k]) + (levels[k] == 1 ? " step" : " steps"), colors[k]});
    }
    f.panels.push_back(p);
  }
  f.panel_size = 460;
  f.caption = "w = 1/16: interpolating, every original point stays on the curve";
  return f;
}

Figure trim() {
  // The trimmed parameter domain [0, 2] x [0, 3] on a 10 x 15 grid: an elliptic outer loop
  // (counter-clockwise) with a square and a circular hole (clockwise).
  std::vector<double> us, vs;
  for (int i = 0; i <= 10; ++i) us.push_back(0.2 * i);
  for (int j = 0; j <= 15; ++j) vs.push_back(0.2 * j);
  const curves::TrimLoop outer =
      curves::trim_loop_from_curve(curves::nurbs_ellipse({1, 1.5, 0}, 0.95, 1.4), 12);
  curves::TrimLoop hole =
      curves::trim_loop_from_curve(curves::nurbs_circle({1.1, 2.0, 0}, 0.35), 12);
  std::reverse(hole.begin(), hole.end());
  const curves::TrimLoop square = {{0.55, 0.55}, {0.55, 1.15}, {1.25, 1.15}, {1.25, 0.55}};
  const auto tris = curves::triangulate_trimmed({outer, hole, square}, us, vs);
  Panel p;
  p.title = "Trimmed domain, cut along the sampling grid";
  for (double u : us) p.lines.push_back({{{u, 0}, {u, 3}}, {225, 225, 225}, 1});
  for (double v : vs) p.lines.push_back({{{0, v}, {2, v}}, {225, 225, 225}, 1});
  double area = 0;
  for (const auto& t : tris) {
    p.lines.push_back({{t[0], t[1], t[2]}, kBlue, 0.8, false, true});
    area += 0.5 * ((t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y));
  }
  for (const curves::TrimLoop* l : {&outer, static_cast<const curves::TrimLoop*>(&hole), &square})
    p.lines.push_back({*l, kRed, 2, false, true});
  p.legend = {{"trimming loops", kRed}, {std::to_string(tris.size()) + " triangles", kBlue}};
  Figure f;
  f.panel_size = 520;
  f.panels.push_back(p);
  const double exact =
      curves::loop_area(outer) + curves::loop_area(hole) + curves::loop_area(square);
  f.caption = "area of the triangles " + fmt("%.12f", area) + "\narea inside the loops " +
              fmt("%.12f", exact);
  return f;
}

}  // namespace

Figure curve_figure(const NurbsCurve& c, const std::string& title) {
  Panel p;
  p.title = title;
  add_control(p, control_points(c));
  p.lines.push_back({sample(c, 1000), kBlue, 2});
  for (double k : curves::breakpoints(c.knots, c.degree, c.size()))
    p.markers.push_back({xy(c.point(k)), kRed, 3, true});
  p.legend = {{"curve", kBlue}, {"control polygon", kGrey}, {"knots", kRed}};
  Figure f;
  f.panels.push_back(p);
  f.panel_size = 520;
  return f;
}

Figure polyline_figure(const std::vector<Vec3>& control, const std::vector<Vec3>& result,
                       bool closed, const std::string& title) {
  Panel p;
  p.title = title;
  add_control(p, control, closed);
  p.lines.push_back({flat(result), kBlue, 2, false, closed});
  p.legend = {{"refined", kBlue}, {"control polygon", kGrey}};
  Figure f;
  f.panels.push_back(p);
  f.panel_size = 520;
  return f;
}

std::vector<std::string> notes_figure_names() {
  return {"nurbs-weights", "circle", "de-casteljau", "midpoint", "chaikin", "fourpoint", "trim"};
}

Figure notes_figure(const std::string& name) {
  if (name == "nurbs-weights") return nurbs_weights();
  if (name == "circle") return circle();
  if (name == "de-casteljau") return de_casteljau();
  if (name == "midpoint") return midpoint();
  if (name == "chaikin") return chaikin();
  if (name == "fourpoint") return fourpoint();
  if (name == "trim") return trim();
  throw std::runtime_error("unknown figure '" + name + "'");
}

}  // namespace strale::curve_tool
