// The values the scene language computes with: numbers with 1-5 components, strings, and shared
// references to scene elements (objects, textures, ...) and language entities (macros).
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "math/spline.h"
#include "scene/description.h"

namespace strale::functions {
struct Program;
}

namespace strale::sdl {

enum class ValueType : uint8_t {
  None,
  Float,
  Vector,
  Color,
  String,
  Object,
  Light,
  Pigment,
  Finish,
  Texture,
  Interior,
  Camera,
  Transform,
  Macro,
  Function,
  ColorMap,
  Material,
  Array,
  Curve,   // nurbs_curve { }, bspline_curve { }, ... (Strale)
  Normal,
  Media,
  Density,
  PigmentMap,  // a Pigment holding only its pigment_map
  NormalMap,   // a Normal holding only its normal_map
  SlopeMap,    // a Normal holding only its slope_map
  TextureMap,  // a Texture holding only its texture_map
  DensityMap,  // a Density holding only its density_map
  Fog,
  Rainbow,
  SkySphere,
  File,    // a #fopen handle; v[0] indexes Interpreter::open_files_
  Spline
};

const char* value_type_name(ValueType t);

struct Macro {
  int name = 0;
  std::vector<int> params;
  std::vector<bool> optional;
  int file = 0;        // where the body starts
  int body_index = 0;  // token index just after the parameter list
  scene::SourceLocation where;
};

// A user function: compiled when declared. params holds identifier ids, or kParamX/Y/Z
// (sdl/function_compiler.h) for x, y, z. program is null for a function not available yet
// (function { pattern { } }, pigment functions, an internal function Strale lacks).
struct FunctionDef {
  std::vector<int> params;
  int file = 0, begin = 0, end = 0;  // token range of the body, braces included
  scene::SourceLocation where;
  std::shared_ptr<const functions::Program> program;
};

// color_map { [value colour] ... }
struct ColorMap {
  std::vector<std::pair<double, scene::Color>> entries;
};

// spline { ... }: the points, and how many components S(t) gives (the most any point had).
struct SplineValue {
  math::Spline spline;
  int terms = 2;
};

struct Value;
// array[n][m]...: elements in row-major order; ValueType::None marks an unset element.
struct ArrayValue {
  std::vector<int> dims;
  std::vector<Value> elements;
};

// material { texture { } interior { } }
struct MaterialValue {
  scene::TexturePtr texture;
  std::shared_ptr<const scene::Interior> interior;
};

// The camera as the language builds it: the description's camera plus what later items need.
struct CameraState {
  scene::Camera camera;
  scene::Vec3 sky{0, 1, 0};
  scene::Vec3 look_at{0, 0, 1};
  bool has_look_at = false;
};

using ValueRef =
    std::variant<std::monostate, std::shared_ptr<const std::string>, scene::ObjectPtr,
                 std::shared_ptr<const scene::Light>, scene::PigmentPtr,
                 std::shared_ptr<const scene::Finish>, scene::TexturePtr,
                 std::shared_ptr<const scene::Interior>, std::shared_ptr<const CameraState>,
                 std::shared_ptr<const scene::Transform>, std::shared_ptr<const Macro>,
                 std::shared_ptr<const FunctionDef>, std::shared_ptr<const ColorMap>,
                 std::shared_ptr<const MaterialValue>, std::shared_ptr<const ArrayValue>,
                 std::shared_ptr<const SplineValue>,
                 std::shared_ptr<const scene::Curve>, scene::NormalPtr, scene::MediaPtr,
                 scene::DensityPtr, std::shared_ptr<const scene::Fog>,
                 std::shared_ptr<const scene::Rainbow>, std::shared_ptr<const scene::SkySphere>>;

struct Value {
  ValueType type = ValueType::None;
  int dim = 0;  // number of components: 1 for floats, 2-5 for vectors, 5 for colours
  double v[5] = {0, 0, 0, 0, 0};
  ValueRef ref;

  static Value number(double f) {
    Value r;
    r.type = ValueType::Float;
    r.dim = 1;
    r.v[0] = f;
    return r;
  }
  static Value vector(const scene::Vec3& p) {
    Value r;
    r.type = ValueType::Vector;
    r.dim = 3;
    r.v[0] = p.x, r.v[1] = p.y, r.v[2] = p.z;
    return r;
  }
  static Value color(const scene::Color& c) {
    Value r;
    r.type = ValueType::Color;
    r.dim = 5;
    r.v[0] = c.r, r.v[1] = c.g, r.v[2] = c.b, r.v[3] = c.f, r.v[4] = c.t;
    return r;
  }
  static Value string(std::string s) {
    Value r;
    r.type = ValueType::String;
    r.ref = std::make_shared<const std::string>(std::move(s));
    return r;
  }
  template <class T>
  static Value of(ValueType t, std::shared_ptr<const T> p) {
    Value r;
    r.type = t;
    r.ref = std::move(p);
    return r;
  }
  bool is_numeric() const {
    return type == ValueType::Float || type == ValueType::Vector || type == ValueType::Color;
  }
  const std::string& str() const { return *std::get<std::shared_ptr<const std::string>>(ref); }
  template <class T>
  const std::shared_ptr<const T>& get() const {
    return std::get<std::shared_ptr<const T>>(ref);
  }
};

}  // namespace strale::sdl
