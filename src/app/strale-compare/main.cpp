// strale-compare: the project's image metrics (src/image/compare.h) from the command line, for
// scripts that compare Strale's renders with POV-Ray's (scripts/corpus-compare.py).
//
//   strale-compare A.png B.png [--side-by-side OUT.png] [--scale N] [--gain G]
//
// prints one line "ssim <value> psnr <value>" (psnr "inf" for identical images); with
// --side-by-side it also writes A | B | |A - B| * gain as one PNG, each panel scaled N times.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "image/compare.h"
#include "image/image_io.h"

namespace {

using namespace strale::image;

const char* kUsage =
    "usage: strale-compare A.png B.png [--side-by-side OUT.png] [--scale N] [--gain G]\n"
    "prints \"ssim <mean 8x8 SSIM on luma> psnr <dB over RGB>\"; --side-by-side writes\n"
    "A | B | difference (times G, default 4), each panel N times larger (default 1)\n";

// Panels left to right with a 2-pixel grey gutter, each pixel repeated scale x scale.
Image side_by_side(const Image& a, const Image& b, const Image& d, int scale) {
  const int gutter = 2, w = a.width() * scale, h = a.height() * scale;
  Image out(3 * w + 2 * gutter, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < out.width(); ++x) out.at(x, y) = {0.5f, 0.5f, 0.5f, 1.0f};
  const Image* panels[3] = {&a, &b, &d};
  for (int p = 0; p < 3; ++p)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        Rgba c = panels[p]->at(x / scale, y / scale);
        c.a = 1.0f;
        out.at(p * (w + gutter) + x, y) = c;
      }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string files[2], sbs;
  int nfiles = 0, scale = 1;
  float gain = 4.0f;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "strale-compare: %s needs a value\n%s", arg.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--side-by-side") {
      sbs = value();
    } else if (arg == "--scale") {
      scale = std::atoi(value().c_str());
    } else if (arg == "--gain") {
      gain = std::strtof(value().c_str(), nullptr);
    } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
      std::fprintf(stderr, "strale-compare: unknown option %s\n%s", arg.c_str(), kUsage);
      return 2;
    } else if (nfiles < 2) {
      files[nfiles++] = arg;
    } else {
      std::fprintf(stderr, "strale-compare: too many files\n%s", kUsage);
      return 2;
    }
  }
  if (nfiles != 2 || scale < 1 || scale > 16) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  Image img[2];
  for (int k = 0; k < 2; ++k)
    if (auto err = read_png(files[k], img[k])) {
      std::fprintf(stderr, "strale-compare: %s: %s\n", files[k].c_str(), err->c_str());
      return 1;
    }
  try {
    const double s = ssim8(img[0], img[1]);
    const double p = psnr(img[0], img[1]);
    if (std::isinf(p))
      std::printf("ssim %.6f psnr inf\n", s);
    else
      std::printf("ssim %.6f psnr %.3f\n", s, p);
    if (!sbs.empty()) {
      Image out = side_by_side(img[0], img[1], difference(img[0], img[1], gain), scale);
      if (auto err = write_image(out, sbs, {})) {
        std::fprintf(stderr, "strale-compare: %s: %s\n", sbs.c_str(), err->c_str());
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strale-compare: %s\n", e.what());
    return 1;
  }
  return 0;
}
