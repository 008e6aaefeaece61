#include "image/compare.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "image/image_io.h"

namespace strale::image {
namespace {

void check_sizes(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw std::invalid_argument("images differ in size");
}

std::vector<double> luma8(const Image& img) {
  std::vector<double> y(size_t(img.width()) * img.height());
  for (int j = 0; j < img.height(); ++j)
    for (int i = 0; i < img.width(); ++i) {
      const Rgba& p = img.at(i, j);
      y[size_t(j) * img.width() + i] =
          0.299 * quantize(p.r, 255) + 0.587 * quantize(p.g, 255) + 0.114 * quantize(p.b, 255);
    }
  return y;
}

}  // namespace

double psnr(const Image& a, const Image& b) {
  check_sizes(a, b);
  double se = 0;
  for (int j = 0; j < a.height(); ++j)
    for (int i = 0; i < a.width(); ++i) {
      const Rgba& p = a.at(i, j);
      const Rgba& q = b.at(i, j);
      double d[3] = {double(quantize(p.r, 255) - quantize(q.r, 255)),
                     double(quantize(p.g, 255) - quantize(q.g, 255)),
                     double(quantize(p.b, 255) - quantize(q.b, 255))};
      se += d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    }
  if (se == 0) return std::numeric_limits<double>::infinity();
  double mse = se / (3.0 * a.width() * a.height());
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

double ssim8(const Image& a, const Image& b) {
  check_sizes(a, b);
  const int w = a.width(), h = a.height(), n = 8;
  if (w < n || h < n) throw std::invalid_argument("images smaller than the 8x8 SSIM window");
  std::vector<double> x = luma8(a), y = luma8(b);
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double total = 0;
  long count = 0;
  for (int j = 0; j + n <= h; ++j)
    for (int i = 0; i + n <= w; ++i) {
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
      for (int v = 0; v < n; ++v)
        for (int u = 0; u < n; ++u) {
          size_t k = size_t(j + v) * w + (i + u);
          sx += x[k]; sy += y[k];
          sxx += x[k] * x[k]; syy += y[k] * y[k]; sxy += x[k] * y[k];
        }
      const double m = n * n;
      double mx = sx / m, my = sy / m;
      double vx = sxx / m - mx * mx, vy = syy / m - my * my, cov = sxy / m - mx * my;
      total += ((2 * mx * my + c1) * (2 * cov + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++count;
    }
  return total / double(count);
}

Image difference(const Image& a, const Image& b, float gain) {
  check_sizes(a, b);
  Image d(a.width(), a.height());
  for (int j = 0; j < a.height(); ++j)
    for (int i = 0; i < a.width(); ++i) {
      const Rgba& p = a.at(i, j);
      const Rgba& q = b.at(i, j);
      d.at(i, j) = {std::fabs(p.r - q.r) * gain, std::fabs(p.g - q.g) * gain,
                    std::fabs(p.b - q.b) * gain, 1.0f};
    }
  return d;
}

}  // namespace strale::image
