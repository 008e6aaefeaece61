#include "gi/solvers.h"

#include <cmath>

namespace strale::gi {

bool parse_solver(const std::string& name, SolverKind& out) {
  if (name == "jacobi")
    out = SolverKind::Jacobi;
  else if (name == "gauss-seidel")
    out = SolverKind::GaussSeidel;
  else if (name == "shooting")
    out = SolverKind::Shooting;
  else if (name == "hierarchical")
    out = SolverKind::Hierarchical;
  else
    return false;
  return true;
}

const char* solver_name(SolverKind kind) {
  switch (kind) {
    case SolverKind::Jacobi:
      return "jacobi";
    case SolverKind::GaussSeidel:
      return "gauss-seidel";
    case SolverKind::Shooting:
      return "shooting";
    case SolverKind::Hierarchical:
      return "hierarchical";
  }
  return "?";
}

std::vector<Rgb> own_emission(const Model& model) {
  std::vector<Rgb> e(model.size());
  for (std::size_t i = 0; i < model.size(); ++i) e[i] = model.elements[i].emission;
  return e;
}

namespace {

double channels(const Rgb& c) {
  return std::fabs(c.x) + std::fabs(c.y) + std::fabs(c.z);
}

double emitted_power(const Model& model, const std::vector<Rgb>& emission) {
  double p = 0;
  for (std::size_t i = 0; i < model.size(); ++i)
    p += model.elements[i].area * channels(emission[i]);
  return p > 0 ? p : 1;  // nothing emitted: residuals stay absolute
}

// sum_j F_ij B_j
Rgb gather(const FormFactors& F, std::size_t i, const std::vector<Rgb>& b) {
  const float* row = F.row(i);
  Rgb s;
  for (std::size_t j = 0; j < F.size(); ++j) {
    if (row[j] != 0.0f) s += b[j] * double(row[j]);
  }
  return s;
}

}  // namespace

Solution solve_jacobi(const Model& model, const FormFactors& F, const std::vector<Rgb>& emission,
                      const SolveOptions& options) {
  const std::size_t n = model.size();
  const double power = emitted_power(model, emission);
  Solution s;
  s.radiosity = emission;  // iterate 0: B = E
  std::vector<Rgb> next(n);
  while (s.iterations < options.max_iterations) {
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      next[i] = emission[i] + model.elements[i].reflectance * gather(F, i, s.radiosity);
      change += model.elements[i].area * channels(next[i] - s.radiosity[i]);
    }
    s.radiosity.swap(next);
    ++s.iterations;
    s.residual.push_back(change / power);
    if (s.residual.back() <= options.tolerance) break;
  }
  return s;
}

Solution solve_gauss_seidel(const Model& model, const FormFactors& F,
                            const std::vector<Rgb>& emission, const SolveOptions& options) {
  const std::size_t n = model.size();
  const double power = emitted_power(model, emission);
  Solution s;
  s.radiosity = emission;
  while (s.iterations < options.max_iterations) {
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      // The notes' form: B_i from the newest values of every other B_j (F_ii = 0 for planar
      // elements, so the own term is the old value and harmless).
      const Rgb b = emission[i] + model.elements[i].reflectance * gather(F, i, s.radiosity);
      change += model.elements[i].area * channels(b - s.radiosity[i]);
      s.radiosity[i] = b;
    }
    ++s.iterations;
    s.residual.push_back(change / power);
    if (s.residual.back() <= options.tolerance) break;
  }
  return s;
}

Solution solve_shooting(const Model& model, const FormFactors& F, const std::vector<Rgb>& emission,
                        const SolveOptions& options) {
  const std::size_t n = model.size();
  const double power = emitted_power(model, emission);
  Solution s;
  s.radiosity = emission;
  std::vector<Rgb> unshot = emission;
  double total_area = 0;
  Rgb mean_rho;
  for (const Element& e : model.elements) {
    total_area += e.area;
    mean_rho += e.reflectance * e.area;
  }
  if (total_area > 0) mean_rho = mean_rho / total_area;
  double left = 0;
  for (std::size_t i = 0; i < n; ++i) left += model.elements[i].area * channels(unshot[i]);
  while (s.iterations < options.max_iterations && left / power > options.tolerance) {
    std::size_t shooter = 0;
    double most = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const double p = model.elements[i].area * channels(unshot[i]);
      if (p > most) {
        most = p;
        shooter = i;
      }
    }
    const Rgb db = unshot[shooter];
    unshot[shooter] = Rgb{};
    const double a_i = model.elements[shooter].area;
    const float* row = F.row(shooter);
    for (std::size_t j = 0; j < n; ++j) {
      if (row[j] == 0.0f) continue;
      // F_ji = F_ij A_i / A_j
      const Rgb add =
          model.elements[j].reflectance * db * (double(row[j]) * a_i / model.elements[j].area);
      s.radiosity[j] += add;
      unshot[j] += add;
    }
    left = 0;
    for (std::size_t i = 0; i < n; ++i) left += model.elements[i].area * channels(unshot[i]);
    ++s.iterations;
    s.residual.push_back(left / power);
  }
  if (options.ambient && total_area > 0) {
    Rgb unshot_mean;
    for (std::size_t i = 0; i < n; ++i) unshot_mean += unshot[i] * model.elements[i].area;
    unshot_mean = unshot_mean / total_area;
    const Rgb one{1, 1, 1};
    s.ambient = unshot_mean / max(one - mean_rho, Rgb{1e-6, 1e-6, 1e-6});
    for (std::size_t i = 0; i < n; ++i) s.radiosity[i] += model.elements[i].reflectance * s.ambient;
  }
  return s;
}

}  // namespace strale::gi
