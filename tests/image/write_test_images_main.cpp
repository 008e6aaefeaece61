// write_test_images FOLDER W H: the reference picture in every format Strale reads (t.ppm,
// t.pgm, t.jpg, t.tga, t.gif, t.tif, t.exr, t.hdr), for golden scenes and probes.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "test_images.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: write_test_images FOLDER W H\n");
    return 2;
  }
  namespace ti = strale::test_images;
  const std::string d = std::string(argv[1]) + "/";
  const int w = std::atoi(argv[2]), h = std::atoi(argv[3]);
  bool ok = ti::write_ppm(d + "t.ppm", w, h, false, false) &&
            ti::write_ppm(d + "t.pgm", w, h, true, true) &&
            ti::write_jpeg(d + "t.jpg", w, h, false) && ti::write_tga(d + "t.tga", w, h, true) &&
            ti::write_gif(d + "t.gif", w, h) && ti::write_tiff(d + "t.tif", w, h, 16, false) &&
            ti::write_exr(d + "t.exr", w, h, 1) && ti::write_hdr(d + "t.hdr", w, h, 1);
  if (!ok) std::fprintf(stderr, "write_test_images: a file could not be written\n");
  return ok ? 0 : 1;
}
