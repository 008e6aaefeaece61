// strale: renders a POV-Ray 3.7 scene from a POV-Ray command line.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/strale/options.h"
#include "app/strale/output_guard.h"
#include "app/strale/progress.h"
#include "app/strale/radiosity_files.h"
#include "app/strale/statistics.h"
#include "gi/solution_lookup.h"
#include "image/image_io.h"
#include "render/geometry_queries.h"
#include "render/pigment_functions.h"
#include "render/render.h"
#include "sdl/parse.h"
#include "util/allocator.h"
#include "util/big_stack.h"
#include "util/memory.h"

namespace fs = std::filesystem;
using namespace strale;

namespace {

// Strale's own include folder: installed beside the executable, or in the source tree.
std::vector<std::string> own_include_dirs(const char* argv0) {
  std::vector<std::string> dirs;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) exe = fs::absolute(argv0, ec);
  fs::path installed = exe.parent_path().parent_path() / "share" / "strale" / "include";
  if (fs::is_directory(installed, ec)) dirs.push_back(installed.string());
#ifdef STRALE_SHARE_INCLUDE_DIR
  if (fs::is_directory(STRALE_SHARE_INCLUDE_DIR, ec)) dirs.push_back(STRALE_SHARE_INCLUDE_DIR);
#endif
  return dirs;
}

// What the run is doing, for the interrupt message.
volatile std::sig_atomic_t stage = 0;
constexpr const char* kStageText[] = {
    "\nstrale: interrupted while starting; no image was written\n",
    "\nstrale: interrupted while parsing; no image was written\n",
    "\nstrale: interrupted while rendering; no image was written\n",
    "\nstrale: interrupted while writing the image; no image was written\n"};
enum Stage { kStarting, kParsing, kRendering, kWriting };

// SIGINT/SIGTERM: remove a half-written image, say so, and die of the signal as before.
extern "C" void on_interrupt(int sig) {
  if (const char* tmp = image::temporary_being_written()) ::unlink(tmp);
  const char* msg = kStageText[stage];
  size_t n = 0;
  while (msg[n]) ++n;
  ssize_t ignored = ::write(2, msg, n);
  (void)ignored;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// A message from a library that already starts "file:line:column: error:" is printed as it is.
void print_error(const std::string& what) {
  if (what.find(": error: ") != std::string::npos)
    std::fprintf(stderr, "%s\n", what.c_str());
  else
    std::fprintf(stderr, "strale: error: %s\n", what.c_str());
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(int argc, char** argv) {
  app::Options opt = app::parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
  if (opt.show_help) {
    std::fputs(app::usage_text().c_str(), stdout);
    return 0;
  }
  if (opt.show_version) {
    std::puts("strale 0.1.0 (reads POV-Ray 3.7 scenes)");
    return 0;
  }
  if (opt.input.empty()) {
    std::fprintf(stderr, "strale: error: no scene file given (try: strale +IEx3.pov +W512 +H512)\n");
    return 2;
  }
  for (const auto& w : opt.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  if (!fs::exists(opt.input)) {
    std::fprintf(stderr, "strale: error: cannot open scene file '%s'\n", opt.input.c_str());
    return 1;
  }
  if (fs::is_directory(opt.input)) {
    std::fprintf(stderr, "strale: error: '%s' is a folder, not a scene file\n",
                 opt.input.c_str());
    return 1;
  }
  if (fs::is_character_file(opt.input) || fs::is_block_file(opt.input)) {  // /dev/zero: endless
    std::fprintf(stderr, "strale: error: '%s' is a device, not a scene file\n",
                 opt.input.c_str());
    return 1;
  }
  // The image may not replace what the render reads; and a folder that cannot take it is
  // reported now, not after the render.
  const std::string out_path = app::output_path(opt);
  auto refuse_output = [&](const std::vector<std::string>& inputs) {
    if (!opt.output_to_file) return false;
    if (auto hit = app::output_overwrites(out_path, inputs)) {
      std::fprintf(stderr, "strale: error: the output '%s' would replace '%s', which the render "
                           "reads (name another with +O)\n", out_path.c_str(), hit->c_str());
      return true;
    }
    return false;
  };
  std::vector<std::string> inputs = opt.ini_files;
  inputs.push_back(opt.input);
  if (opt.radiosity_solution) inputs.push_back(*opt.radiosity_solution);
  if (refuse_output(inputs)) return 1;
  if (opt.output_to_file) {
    if (auto problem = app::output_folder_problem(out_path)) {
      std::fprintf(stderr, "strale: error: cannot write the image '%s': %s\n", out_path.c_str(),
                   problem->c_str());
      return 1;
    }
  }
  if (opt.display) {
    std::fprintf(stderr, "strale: note: +D asks for a preview window; %s, so the image goes to the "
                         "file only\n",
                 std::getenv("DISPLAY") ? "Strale has no preview window yet"
                                        : "there is no display (DISPLAY is not set)");
  }
  app::PixelRegion region = app::resolve_region(opt);
  if (region.first_row >= region.end_row || region.first_col >= region.end_col) {
    std::fprintf(stderr, "strale: error: the sub-region (+SR/+ER/+SC/+EC) contains no pixels\n");
    return 2;
  }

  // The frame buffer is RGBA floats; a size that cannot fit is refused before the parse.
  if (auto msg = util::too_big(std::uint64_t(opt.width) * std::uint64_t(opt.height) *
                                   sizeof(image::Rgba),
                               "a " + std::to_string(opt.width) + "x" +
                                   std::to_string(opt.height) + " image")) {
    std::fprintf(stderr, "strale: error: %s\n", msg->c_str());
    return 1;
  }

  // The #debug stream goes to the console and/or a file (+GD<file>), as POV-Ray's does.
  std::ofstream debug_file;
  if (opt.debug_file) {
    if (auto hit = app::output_overwrites(*opt.debug_file, inputs)) {
      std::fprintf(stderr, "strale: error: the debug file '%s' would replace '%s', which the "
                           "render reads\n", opt.debug_file->c_str(), hit->c_str());
      return 1;
    }
    debug_file.open(*opt.debug_file);
    if (!debug_file) {
      std::fprintf(stderr, "strale: error: cannot write the debug file '%s'\n",
                   opt.debug_file->c_str());
      return 1;
    }
  }

  sdl::ParseOptions popt;
  popt.library_paths = opt.library_paths;
  for (auto& d : own_include_dirs(argv[0])) popt.library_paths.push_back(d);
  popt.debug_stream = [&](const std::string& text) {
    if (opt.debug_to_console) std::fputs(text.c_str(), stderr);
    if (debug_file.is_open()) debug_file << text << std::flush;
  };
  popt.warning_stream = [](const std::string& text) {
    std::fprintf(stderr, "%s\n", text.c_str());
  };
  popt.clock = opt.clock;
  popt.clock_on = opt.clock_on;
  popt.image_width = opt.width;
  popt.image_height = opt.height;
  popt.version = opt.version;
  popt.geometry = render::make_geometry_queries();  // trace() and inside()
  popt.pigments = render::make_pigment_queries();   // pattern and pigment functions
  popt.write_dir = fs::absolute(app::output_path(opt)).parent_path().string();  // #fopen write
  popt.unrestricted_files = opt.unrestricted_files;

  auto t_parse = std::chrono::steady_clock::now();
  scene::Scene scene;
  stage = kParsing;
  try {
    scene = sdl::parse_file(opt.input, popt);
  } catch (const sdl::ParseError& e) {
    std::fflush(stderr);
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  const double parse_seconds = seconds_since(t_parse);
  if (refuse_output(scene.files_read)) return 1;

  std::FILE* stats_out = opt.parse_only ? stdout : stderr;
  app::print_parser_statistics(stats_out, scene.stats, parse_seconds);
  if (opt.parse_only) return 0;

  render::RenderOptions ropt;
  if (opt.radiosity_solution) {
    // Refused before the render (damaged, or solved for another scene): no image is written.
    const auto lookup = gi::SolutionLookup::load(*opt.radiosity_solution, scene);
    std::fprintf(stderr, "Radiosity solution %s: %zu elements\n", opt.radiosity_solution->c_str(),
                 lookup->elements());
    ropt.radiosity_solution = lookup;
  }
  ropt.width = opt.width;
  ropt.height = opt.height;
  ropt.first_row = region.first_row;
  ropt.end_row = region.end_row;
  ropt.first_col = region.first_col;
  ropt.end_col = region.end_col;
  ropt.antialias = opt.antialias;
  ropt.aa_threshold = opt.aa_threshold;
  ropt.aa_method = opt.aa_method;
  ropt.aa_depth = opt.aa_depth;
  ropt.jitter = opt.jitter;
  ropt.jitter_amount = opt.jitter_amount;
  ropt.threads = opt.threads;
  ropt.display_gamma = opt.display_gamma;
  ropt.file_gamma = opt.file_gamma;
  ropt.output_alpha = opt.output_alpha;
  ropt.warning = [](const std::string& text) { std::fprintf(stderr, "%s\n", text.c_str()); };
  {
    std::vector<std::string> read = inputs;
    read.insert(read.end(), scene.files_read.begin(), scene.files_read.end());
    const auto& rs = scene.settings.radiosity_settings;
    app::RadiosityFiles rf;
    try {
      rf = app::radiosity_files(opt, scene.settings.radiosity, rs.load_file, rs.save_file, out_path,
                                read);
    } catch (const app::OptionError& e) {
      std::fprintf(stderr, "strale: %s\n", e.what());
      return 1;
    }
    for (const auto& n : rf.notes) std::fprintf(stderr, "%s\n", n.c_str());
    ropt.radiosity_load_file = rf.load;
    ropt.radiosity_save_file = rf.save;
  }
  app::Progress progress(stderr, region.end_row - region.first_row);
  ropt.progress = [&](int done, int total) { progress.update(done, total); };
  ropt.status = [&](const std::string& text) {
    progress.finish();
    std::fprintf(stderr, "%s\n", text.c_str());
  };

  const int threads = opt.threads > 0 ? opt.threads
                                      : int(std::max(1u, std::thread::hardware_concurrency()));
  stage = kRendering;
  auto t_render = std::chrono::steady_clock::now();
  render::RenderStats rstats;
  image::Image img = render::render(scene, ropt, &rstats);
  progress.finish();
  const double render_seconds = seconds_since(t_render);
  app::print_render_statistics(stderr, opt.width, opt.height, rstats, render_seconds, threads);

  if (opt.output_to_file) {
    stage = kWriting;
    const std::string& out = out_path;
    image::WriteOptions wopt;
    wopt.format = opt.format == app::OutputFormat::Png ? image::FileFormat::Png
                                                      : image::FileFormat::Ppm;
    wopt.bits = opt.bits;
    wopt.alpha = opt.output_alpha && opt.format == app::OutputFormat::Png;
    // Unset File_Gamma is sRGB in POV-Ray 3.7; a number is a plain power law.
    if (opt.file_gamma) {
      wopt.srgb = false;
      wopt.gamma = *opt.file_gamma;
    }
    if (auto err = image::write_image(img, out, wopt)) {
      print_error(*err);
      return 1;
    }
    if (out != "-") std::fprintf(stderr, "Wrote %s\n", out.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  util::keep_freed_memory();
  try {
    // Parse, build, render and the scene's destruction all walk trees as deep as the scene
    // nests its objects: they run on a big stack.
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    int rc = 1;
    util::run_with_stack([&] { rc = run(argc, argv); });
    return rc;
  } catch (const app::OptionError& e) {
    std::fprintf(stderr, "strale: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "strale: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    print_error(e.what());
    return 1;
  }
}
