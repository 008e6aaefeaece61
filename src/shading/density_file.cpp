#include "shading/density_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <stdexcept>

namespace strale::shading {

std::shared_ptr<const DensityFile> DensityFile::load(const std::string& path,
                                                     const std::string& where) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const DensityFile>> cache;
  std::lock_guard lock(mutex);
  if (auto hit = cache[path].lock()) return hit;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(where + ": error: density_file: '" + path + "' " + why);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot be opened");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (bytes.size() < 6) fail("is not a df3 file (shorter than its header)");
  auto be16 = [&](size_t at) { return long(bytes[at]) << 8 | bytes[at + 1]; };
  auto d = std::make_shared<DensityFile>();
  d->nx_ = be16(0), d->ny_ = be16(2), d->nz_ = be16(4);
  const unsigned long long count = (unsigned long long)d->nx_ * d->ny_ * d->nz_;
  if (count == 0) fail("holds no voxels");
  const unsigned long long data = bytes.size() - 6;
  const int width = data >= 4 * count ? 4 : data >= 2 * count ? 2 : data >= count ? 1 : 0;
  if (width == 0)
    fail("is cut short (" + std::to_string(d->nx_) + " x " + std::to_string(d->ny_) + " x " +
         std::to_string(d->nz_) + " voxels need " + std::to_string(count) + " bytes, it has " +
         std::to_string(data) + ")");
  const double top = width == 4 ? 4294967295.0 : width == 2 ? 65535.0 : 255.0;
  d->values_.resize(count);
  for (unsigned long long i = 0; i < count; ++i) {
    unsigned long long v = 0;
    for (int b = 0; b < width; ++b) v = v << 8 | bytes[6 + i * width + b];
    d->values_[i] = float(double(v) / top);
  }
  cache[path] = d;
  return d;
}

double DensityFile::voxel(long x, long y, long z) const {
  x %= nx_, y %= ny_, z %= nz_;
  if (x < 0) x += nx_;
  if (y < 0) y += ny_;
  if (z < 0) z += nz_;
  return values_[size_t((z * ny_ + y) * nx_ + x)];
}

double DensityFile::value(const math::Vec3& p, int interpolate) const {
  if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1 && p.z >= 0 && p.z < 1)) return 0;
  const double fx = p.x * nx_, fy = p.y * ny_, fz = p.z * nz_;
  const long ix = long(fx), iy = long(fy), iz = long(fz);
  if (interpolate != 1 && interpolate != 2) return voxel(ix, iy, iz);
  const double tx = fx - ix, ty = fy - iy, tz = fz - iz;
  if (interpolate == 2) {
    // Catmull-Rom weights of the four voxels around t on each axis. Before the first voxel,
    // x and z repeat the first one while y wraps to the last (measured, unexplained: any other
    // choice of the three matches at most 73% of the probe points, this one 98.6%).
    auto weights = [](double t, double w[4]) {
      const double t2 = t * t, t3 = t2 * t;
      w[0] = 0.5 * (-t3 + 2 * t2 - t);
      w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
      w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
      w[3] = 0.5 * (t3 - t2);
    };
    double wx[4], wy[4], wz[4];
    weights(tx, wx), weights(ty, wy), weights(tz, wz);
    double sum = 0;
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j) {
        double line = 0;
        for (int i = 0; i < 4; ++i)
          line += wx[i] * voxel(std::max(ix + i - 1, 0L), iy + j - 1, std::max(iz + k - 1, 0L));
        sum += wz[k] * wy[j] * line;
      }
    return sum;
  }
  auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  auto row = [&](long y, long z) { return lerp(voxel(ix, y, z), voxel(ix + 1, y, z), tx); };
  return lerp(lerp(row(iy, iz), row(iy + 1, iz), ty),
              lerp(row(iy, iz + 1), row(iy + 1, iz + 1), ty), tz);
}

}  // namespace strale::shading
