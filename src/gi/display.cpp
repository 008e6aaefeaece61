#include "gi/display.h"

namespace strale::gi {

std::vector<Rgb> vertex_values(const Model& model, const std::vector<Rgb>& radiosity) {
  std::vector<Rgb> sum(model.vertices.size());
  std::vector<double> weight(model.vertices.size(), 0.0);
  for (Index e = 0; e < model.size(); ++e) {
    const Element& el = model.elements[e];
    for (Index k = 0; k < el.count; ++k) {
      const Index v = model.corners[el.first + k];
      sum[v] += radiosity[e] * el.area;
      weight[v] += el.area;
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
    if (weight[v] > 0) sum[v] = sum[v] / weight[v];
  return sum;
}

std::vector<SurfaceMean> surface_means(const Model& model, const std::vector<Rgb>& radiosity) {
  std::vector<SurfaceMean> out(model.surfaces.size());
  for (Index e = 0; e < model.size(); ++e) {
    SurfaceMean& s = out[model.elements[e].surface];
    s.area += model.elements[e].area;
    s.radiosity += radiosity[e] * model.elements[e].area;
  }
  for (SurfaceMean& s : out)
    if (s.area > 0) s.radiosity = s.radiosity / s.area;
  return out;
}

EnergyBalance energy_balance(const Model& model, const FormFactors& F,
                             const std::vector<Rgb>& direct, const std::vector<Rgb>& radiosity) {
  auto sum3 = [](const Rgb& c) { return c.x + c.y + c.z; };
  EnergyBalance b;
  const std::size_t n = model.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Element& e = model.elements[i];
    const Rgb hd = direct.empty() ? Rgb{} : direct[i];
    Rgb gathered;
    const float* row = F.row(i);
    double row_sum = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (row[j] == 0.0f) continue;
      gathered += radiosity[j] * double(row[j]);
      row_sum += row[j];
    }
    b.emitted += e.area * sum3(e.emission + hd);
    b.absorbed += e.area * sum3((Rgb{1, 1, 1} - e.reflectance) * (hd + gathered));
    b.escaped += e.area * sum3(radiosity[i]) * (1 - row_sum);
  }
  return b;
}

}  // namespace strale::gi
