#include "app/strale/statistics.h"

#include <string>

#include "app/strale/progress.h"

namespace strale::app {

static const char* kRule =
    "----------------------------------------------------------------------------\n";

void print_parser_statistics(std::FILE* out, const scene::Stats& s, double parse_seconds) {
  // The same labels and column widths as POV-Ray 3.7, so scripts can compare the two.
  std::fputs(kRule, out);
  std::fputs("Parser Statistics\n", out);
  std::fputs(kRule, out);
  std::fprintf(out, "Finite Objects:   %10d\n", s.finite_objects);
  std::fprintf(out, "Infinite Objects: %10d\n", s.infinite_objects);
  std::fprintf(out, "Light Sources:    %10d\n", s.light_sources);
  std::fprintf(out, "Total:            %10d\n",
               s.finite_objects + s.infinite_objects + s.light_sources);
  std::fputs(kRule, out);
  std::fprintf(out, "Parse Time:       %s (%.3f seconds)\n", format_duration(parse_seconds).c_str(),
               parse_seconds);
}

void print_render_statistics(std::FILE* out, int width, int height, const render::RenderStats& s,
                             double seconds, int threads) {
  std::fputs(kRule, out);
  std::fputs("Render Statistics\n", out);
  std::fprintf(out, "Image Resolution %d x %d\n", width, height);
  std::fputs(kRule, out);
  double spp = s.pixels > 0 ? double(s.samples) / double(s.pixels) : 0.0;
  std::fprintf(out, "Pixels:  %15lld   Samples: %15lld   Smpls/Pxl: %.2f\n", s.pixels, s.samples,
               spp);
  std::fprintf(out, "Rays:    %15lld   Max Level: %d\n", s.rays, s.max_level_reached);
  std::fprintf(out, "Shadow Ray Tests: %10lld\n", s.shadow_rays);
  std::fprintf(out, "Reflected Rays:   %10lld\n", s.reflected_rays);
  std::fprintf(out, "Refracted Rays:   %10lld\n", s.refracted_rays);
  std::fputs(kRule, out);
  std::fprintf(out, "Trace Time:       %s (%.3f seconds) using %d thread(s)\n",
               format_duration(seconds).c_str(), seconds, threads);
}

}  // namespace strale::app
