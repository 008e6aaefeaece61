// The form factors of a whole model, F(i, j) = fraction of the energy leaving element i that
// reaches element j, by one of three methods. Dense (N x N floats): the matrix solvers' input.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gi/model.h"
#include "gi/visibility.h"

namespace strale::gi {

enum class FormFactorMethod { Analytic, Hemicube, Raycast };
// "analytic", "hemicube", "raycast"; false for anything else.
bool parse_form_factor_method(const std::string& name, FormFactorMethod& out);

struct FormFactorOptions {
  FormFactorMethod method = FormFactorMethod::Raycast;
  int hemicube_resolution = 128;
  int visibility_rays = 16;  // raycast: segments per pair
  int threads = 1;
};

class FormFactors {
 public:
  FormFactors() = default;
  explicit FormFactors(std::size_t n) : n_(n), f_(n * n, 0.0f) {}
  std::size_t size() const { return n_; }
  float operator()(std::size_t i, std::size_t j) const { return f_[i * n_ + j]; }
  float& operator()(std::size_t i, std::size_t j) { return f_[i * n_ + j]; }
  const float* row(std::size_t i) const { return f_.data() + i * n_; }
  double row_sum(std::size_t i) const;

 private:
  std::size_t n_ = 0;
  std::vector<float> f_;
};

// Analytic: each pair by polygon_to_polygon over the smaller element (more subdivision the
// closer they are), F(j, i) by reciprocity; no occlusion. Raycast: the same unoccluded factor
// times the fraction of `visibility_rays` segments between stratified points of the two elements
// that no element blocks, so reciprocity A_i F_ij = A_j F_ji holds exactly. Hemicube: one
// hemicube at each element's centre, visibility by its depth buffer; reciprocity only
// approximately. `visibility` is needed for Raycast only.
FormFactors compute_form_factors(const Model& model, const FormFactorOptions& options,
                                 const Visibility* visibility);

// Whether element j's polygon has some part in front of element i's plane (and i's in front of
// j's): pairs that fail cannot exchange energy.
bool facing(const Model& model, Index i, Index j);

// Stratified points on a polygon (area-uniform): the k-th of `count`, shifted by `seed`.
Vec3 sample_point(const Poly& poly, int k, int count, double seed);

}  // namespace strale::gi
