// Strale's curve values (nurbs_curve, bspline_curve, bezier_curve, subdivision_curve) and the
// sweep object (docs/scene-objects.md). As in mesh_objects.cpp, the four curve words and sweep are
// reserved, the words inside their blocks (degree, points, profile, twist, ...) are matched by
// name, so scenes that use those as identifiers keep working. Curves are validated here by the
// curve library, so a bad knot vector or weight is reported where it is written.
#include <cmath>

#include "geometry/curves/conics.h"
#include "geometry/curves/error.h"
#include "geometry/curves/knots.h"
#include "geometry/curves/nurbs_curve.h"
#include "geometry/curves/subdivision.h"
#include "sdl/interpreter.h"

namespace strale::sdl {

namespace {

namespace cv = strale::curves;

bool name_is(const Interpreter& in, const Token& t, const char* w) {
  return t.kind == Tok::Ident && in.ident_name(t) == w;
}

int whole_number(Interpreter& in, const Token& at, double v, const char* what, double lo,
                 double hi) {
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    in.fail(at, std::string(what) + " must be a whole number from " +
                    std::to_string(static_cast<long long>(lo)) + " to " +
                    std::to_string(static_cast<long long>(hi)) + ", found " + std::to_string(v));
  return static_cast<int>(v);
}

// { item, item, ... } with optional commas, after the list's name.
template <class F>
void braced_list(Interpreter& in, const Token& name, F&& item) {
  in.expect_lbrace(in.ident_name(name));
  for (;;) {
    in.accept(Sym::Comma);
    if (in.accept(Sym::RBrace)) return;
    if (in.peek().kind == Tok::End) in.fail_unclosed(name);
    item();
  }
}

std::vector<double> float_list(Interpreter& in, const Token& name) {
  std::vector<double> out;
  braced_list(in, name, [&] { out.push_back(in.parse_float()); });
  return out;
}

std::vector<cv::Vec3> point_list(Interpreter& in, const Token& name) {
  std::vector<cv::Vec3> out;
  braced_list(in, name, [&] { out.push_back(in.parse_vector()); });
  return out;
}

scene::Curve to_scene(const cv::NurbsCurve& c, const scene::SourceLocation& where) {
  scene::Curve s;
  s.degree = c.degree;
  s.knots = c.knots;
  s.points = c.points;
  s.where = where;
  return s;
}

// The token a library message is about: the knots or weights list when it names them.
const Token& blame(const std::string& msg, const Token& kw, const Token* knots,
                   const Token* weights, const Token* points) {
  if (weights && msg.find("weight") != std::string::npos) return *weights;
  if (knots && msg.find("knot") != std::string::npos) return *knots;
  if (points && msg.find("point") != std::string::npos) return *points;
  return kw;
}

// Bezier control points as one NURBS segment: degree n - 1 on knots 0 (n times), 1 (n times).
cv::NurbsCurve bezier_as_nurbs(const std::vector<cv::Vec3>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> knots(n, 0.0);
  knots.resize(2 * n, 1.0);
  return cv::NurbsCurve::make(n - 1, knots, p);
}

// A polyline as a degree-1 curve with one parameter unit per edge.
cv::NurbsCurve polyline(const std::vector<cv::Vec3>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> knots{0};
  for (int i = 0; i < n; ++i) knots.push_back(i);
  knots.push_back(n - 1);
  return cv::NurbsCurve::make(1, knots, p);
}

}  // namespace

bool Interpreter::is_curve_start(const Token& t) {
  return t.is(Kw::k_nurbs_curve) || t.is(Kw::k_bspline_curve) || t.is(Kw::k_bezier_curve) ||
         t.is(Kw::k_subdivision_curve);
}

Value Interpreter::parse_curve(const Token& kw) {
  const std::string what(keyword_name(kw.kw()));
  expect_lbrace(what.c_str());
  NestGuard guard(*this, kw);
  int degree = kw.is(Kw::k_nurbs_curve) ? -1 : 3;
  std::vector<double> knots, weights;
  std::vector<cv::Vec3> points;
  Token knots_at, weights_at, points_at;
  bool have_knots = false, have_weights = false, have_points = false;
  enum class Knots { Clamped, Uniform, Closed, Given } kind = Knots::Clamped;
  cv::SubdivisionOptions sub;
  bool have_scheme = false;
  for (;;) {
    Token t = next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) fail_unclosed(kw);
    const bool spline = kw.is(Kw::k_nurbs_curve) || kw.is(Kw::k_bspline_curve);
    const bool subdiv = kw.is(Kw::k_subdivision_curve);
    if (name_is(*this, t, "points")) {
      points_at = t;
      have_points = true;
      points = point_list(*this, t);
    } else if (spline && name_is(*this, t, "degree")) {
      Token at = peek();
      degree = whole_number(*this, at, parse_float(), "degree", 1, cv::kMaxOrder - 1);
    } else if (spline && name_is(*this, t, "knots")) {
      knots_at = t;
      have_knots = true;
      kind = Knots::Given;
      knots = float_list(*this, t);
    } else if (kw.is(Kw::k_nurbs_curve) && name_is(*this, t, "weights")) {
      weights_at = t;
      have_weights = true;
      weights = float_list(*this, t);
    } else if (kw.is(Kw::k_bspline_curve) && name_is(*this, t, "clamped")) {
      kind = Knots::Clamped;
    } else if (kw.is(Kw::k_bspline_curve) && name_is(*this, t, "uniform")) {
      kind = Knots::Uniform;
    } else if (kw.is(Kw::k_bspline_curve) && name_is(*this, t, "closed")) {
      kind = Knots::Closed;
    } else if (subdiv && name_is(*this, t, "chaikin")) {
      sub.scheme = cv::Scheme::Chaikin;
      have_scheme = true;
    } else if (subdiv && name_is(*this, t, "fourpoint")) {
      sub.scheme = cv::Scheme::FourPoint;
      sub.w = parse_float_optional(1.0 / 16);
      have_scheme = true;
    } else if (subdiv && name_is(*this, t, "midpoint")) {
      sub.scheme = cv::Scheme::Midpoint;
      sub.m = parse_float_optional(8);
      have_scheme = true;
    } else if (subdiv && name_is(*this, t, "iterations")) {
      Token at = peek();
      sub.iterations = whole_number(*this, at, parse_float(), "iterations", 0, 20);
    } else if (subdiv && name_is(*this, t, "closed")) {
      sub.closed = parse_bool_optional();
    } else {
      const char* expected = kw.is(Kw::k_nurbs_curve)     ? "degree, knots, points, weights"
                             : kw.is(Kw::k_bspline_curve) ? "degree, clamped, uniform, closed, "
                                                            "knots, points"
                             : subdiv ? "chaikin, fourpoint, midpoint, iterations, closed, points"
                                      : "points";
      fail(t,
           "expected " + std::string(expected) + " or '}' in " + what + ", found " + describe(t));
    }
    accept(Sym::Comma);
  }
  if (!have_points) fail(kw, what + " needs points { <P0>, <P1>, ... }");
  if (kw.is(Kw::k_nurbs_curve) && degree < 0) fail(kw, "nurbs_curve needs 'degree D'");
  if (kw.is(Kw::k_subdivision_curve) && !have_scheme)
    fail(kw, "subdivision_curve needs chaikin, fourpoint or midpoint M");
  cv::NurbsCurve c;
  try {
    if (kw.is(Kw::k_bezier_curve)) {
      if (points.size() < 2) fail(points_at, "bezier_curve needs at least 2 points");
      if (points.size() > static_cast<std::size_t>(cv::kMaxOrder))
        fail(points_at, "bezier_curve: " + std::to_string(points.size()) +
                            " points make a degree above the limit " +
                            std::to_string(cv::kMaxOrder - 1) + "; join several curves instead");
      c = bezier_as_nurbs(points);
    } else if (kw.is(Kw::k_subdivision_curve)) {
      // Each step about doubles the points; a sweep of more would not fit in memory anyway.
      if (std::ldexp(static_cast<double>(points.size()), sub.iterations) > (1 << 20))
        fail(kw, "subdivision_curve: " + std::to_string(points.size()) + " points refined " +
                     std::to_string(sub.iterations) + " times exceed 2^20 points");
      std::vector<cv::Vec3> p = cv::subdivide(points, sub);
      if (sub.closed) p.push_back(p.front());
      c = polyline(p);
    } else {
      const int n = static_cast<int>(points.size());
      if (n < degree + 1)
        fail(points_at, what + ": degree " + std::to_string(degree) + " needs at least " +
                            std::to_string(degree + 1) + " points, " + std::to_string(n) +
                            " given");
      if (kind == Knots::Closed) {
        // Periodic: the first `degree` points again at the end, on uniform knots.
        for (int i = 0; i < degree; ++i) points.push_back(points[i]);
        knots = cv::uniform_knots(n + degree, degree);
      } else if (kind == Knots::Uniform) {
        knots = cv::uniform_knots(n, degree);
      } else if (kind == Knots::Clamped) {
        knots = cv::clamped_knots(n, degree);
      }
      if (have_weights && weights.size() != points.size())
        fail(weights_at, what + ": " + std::to_string(weights.size()) + " weights for " +
                             std::to_string(points.size()) + " points");
      c = cv::NurbsCurve::make(degree, knots, points, weights);
    }
  } catch (const cv::CurveError& e) {
    fail(blame(e.what(), kw, have_knots ? &knots_at : nullptr, have_weights ? &weights_at : nullptr,
               have_points ? &points_at : nullptr),
         what + ": " + e.what());
  }
  auto curve = std::make_shared<const scene::Curve>(to_scene(c, where(kw)));
  return Value::of(ValueType::Curve, curve);
}

bool Interpreter::parse_sweep_object(const Token& kw, scene::Object& o) {
  if (!kw.is(Kw::k_sweep)) return false;
  scene::Sweep s;
  // A curve after profile or path: an identifier, a curve block or circle R.
  auto curve_item = [&](const Token& role) {
    Token t = next();
    if (name_is(*this, t, "circle") && !lookup(t.index)) {
      Token at = peek();
      double r = parse_float();
      if (!(r > 0) || !std::isfinite(r)) fail(at, "circle radius must be > 0");
      return to_scene(cv::nurbs_circle({}, r), where(t));
    }
    if (is_curve_start(t)) return *parse_curve(t).get<scene::Curve>();
    if (t.kind == Tok::Ident) {
      Value* v = lookup(t.index);
      if (!v) fail(t, "undeclared identifier '" + ident_name(t) + "'");
      v = index_array(v, t, false);
      if (v->type != ValueType::Curve)
        fail(t, "'" + ident_name(t) + "' is a " + value_type_name(v->type) + ", not a curve");
      return *v->get<scene::Curve>();
    }
    fail(t, "expected a curve after " + ident_name(role) +
                " (an identifier, nurbs_curve { }, bspline_curve { }, bezier_curve { }, "
                "subdivision_curve { } or circle R), found " +
                describe(t));
  };
  bool have_profile = false, have_path = false;
  for (;;) {
    Token t = next();
    if (name_is(*this, t, "profile")) {
      s.profile = curve_item(t);
      have_profile = true;
    } else if (name_is(*this, t, "path")) {
      s.path = curve_item(t);
      have_path = true;
    } else if (name_is(*this, t, "scale_along")) {
      // scale_along { s0, s1, ... } or scale_along S_start, S_end (or one constant).
      Token at = peek();
      if (at.is(Sym::LBrace)) {
        s.scale = float_list(*this, t);
        if (s.scale.empty()) fail(at, "scale_along needs at least one value");
      } else {
        s.scale = {parse_float()};
        if (accept(Sym::Comma)) s.scale.push_back(parse_float());
      }
      for (double v : s.scale)
        if (!(v >= 0) || !std::isfinite(v)) fail(at, "scale_along values must be >= 0");
    } else if (name_is(*this, t, "twist")) {
      Token at = peek();
      s.twist = parse_float();
      if (!std::isfinite(s.twist)) fail(at, "twist must be a finite angle in degrees");
    } else if (t.is(Kw::k_up)) {
      Token at = peek();
      s.up = parse_vector();
      if (!(math::length(*s.up) > 0)) fail(at, "up must not be a zero vector");
    } else if (name_is(*this, t, "caps")) {
      s.caps = parse_bool_optional();
    } else if (t.is(Kw::k_open)) {
      s.caps = !parse_bool_optional();
    } else if (t.is(Kw::k_tolerance)) {
      Token at = peek();
      s.tolerance = parse_float();
      if (!(s.tolerance > 0)) fail(at, "tolerance must be > 0");
    } else {
      unget();
      break;
    }
  }
  if (!have_profile) fail(kw, "sweep needs 'profile CURVE' (or 'profile circle R')");
  if (!have_path) fail(kw, "sweep needs 'path CURVE'");
  o.shape = std::move(s);
  return true;
}

}  // namespace strale::sdl
