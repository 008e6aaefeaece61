#include "app/strale/options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace strale::app {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void fail(const std::string& where, const std::string& msg) {
  throw OptionError(where + ": error: " + msg);
}

double parse_number(const std::string& text, const std::string& what, const std::string& where) {
  std::string t = trim(text);
  double v = 0;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v))
    fail(where, what + " needs a number, got '" + text + "'");
  return v;
}

int parse_int(const std::string& text, const std::string& what, const std::string& where,
              int lo, int hi) {
  double v = parse_number(text, what, where);
  if (v != std::floor(v) || v < lo || v > hi)
    fail(where, what + " needs a whole number from " + std::to_string(lo) + " to " +
                    std::to_string(hi) + ", got '" + text + "'");
  return int(v);
}

// An anti-aliasing threshold is a colour difference (the sum over red, green and blue): from 0
// (every pixel is supersampled) to 3 (none is); anything else is a typing mistake.
double parse_threshold(const std::string& text, const std::string& what, const std::string& where) {
  double v = parse_number(text, what, where);
  if (v < 0 || v > 3) fail(where, what + " needs a colour difference from 0 to 3, got '" + text + "'");
  return v;
}

// A jitter amount is a fraction of a sub-pixel: 0 (none) to 1 (a whole one).
double parse_jitter(const std::string& text, const std::string& what, const std::string& where) {
  double v = parse_number(text, what, where);
  if (v < 0 || v > 1) fail(where, what + " needs an amount from 0 to 1, got '" + text + "'");
  return v;
}

bool parse_bool(const std::string& text, const std::string& what, const std::string& where) {
  std::string t = lower(trim(text));
  if (t == "on" || t == "true" || t == "yes" || t == "1") return true;
  if (t == "off" || t == "false" || t == "no" || t == "0") return false;
  fail(where, what + " needs on or off, got '" + text + "'");
}

Options::Bound parse_bound(const std::string& text, const std::string& what,
                           const std::string& where) {
  double v = parse_number(text, what, where);
  if (v < 0) fail(where, what + " cannot be negative");
  bool fraction = text.find('.') != std::string::npos && v <= 1.0;
  if (!fraction && v != std::floor(v))
    fail(where, what + " needs a whole row/column number or a fraction from 0.0 to 1.0");
  return {v, fraction};
}

std::string unquote(const std::string& s) {
  std::string t = trim(s);
  if (t.size() >= 2 && (t.front() == '"' || t.front() == '\'') && t.back() == t.front())
    return t.substr(1, t.size() - 2);
  return t;
}

bool ends_with_ci(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && lower(s.substr(s.size() - suffix.size())) == suffix;
}

// Output_File_Type letters: N is PNG, P is PPM; others exist in POV-Ray but Strale has no writer
// for them yet, which is an error rather than a silent PNG.
void set_format(Options& opt, const std::string& spec, const std::string& where) {
  if (spec.empty()) fail(where, "output file type needs a letter (N for PNG, P for PPM)");
  char c = char(std::toupper(static_cast<unsigned char>(spec[0])));
  if (c == 'N')
    opt.format = OutputFormat::Png;
  else if (c == 'P')
    opt.format = OutputFormat::Ppm;
  else
    fail(where, std::string("output file type '") + spec[0] +
                    "' is not supported (Strale writes N = PNG and P = PPM)");
  std::string rest = spec.substr(1);
  if (!rest.empty()) opt.bits = parse_int(rest, "the output bit depth", where, 8, 16) > 8 ? 16 : 8;
}

}  // namespace

void apply_switch(Options& opt, const std::string& sw, const std::string& where) {
  if (sw.size() < 2 || (sw[0] != '+' && sw[0] != '-'))
    fail(where, "'" + sw + "' is not an option (options start with + or -)");
  const bool on = sw[0] == '+';
  const std::string body = sw.substr(1);
  const std::string key = lower(body);
  auto value_after = [&](size_t n) { return body.substr(n); };
  auto starts = [&](const char* p) { return key.rfind(p, 0) == 0; };

  // Longest names first, since +WT and +W, +AM and +A, +GD and +G share prefixes.
  if (starts("wt")) {
    opt.threads = parse_int(value_after(2), "+WT (threads)", where, 1, 1024);
  } else if (starts("w")) {
    opt.width = parse_int(value_after(1), "+W (width)", where, 1, 65535);
  } else if (starts("h")) {
    opt.height = parse_int(value_after(1), "+H (height)", where, 1, 65535);
  } else if (starts("am")) {
    opt.aa_method = parse_int(value_after(2), "+AM (sampling method)", where, 1, 2);
  } else if (starts("a")) {
    opt.antialias = on;
    if (key.size() > 1) opt.aa_threshold = parse_threshold(value_after(1), "+A (threshold)", where);
  } else if (key == "rfi") {
    opt.radiosity_from_file = on;
  } else if (key == "rfo") {
    opt.radiosity_to_file = on;
  } else if (starts("rf")) {
    if (body.size() == 2)
      fail(where, "+RF needs a file name (the radiosity cache), as in +RFroom.rca");
    opt.radiosity_file = value_after(2);
  } else if (starts("r")) {
    opt.aa_depth = parse_int(value_after(1), "+R (antialias depth)", where, 1, 9);
  } else if (starts("j")) {
    opt.jitter = on;
    if (key.size() > 1) opt.jitter_amount = parse_jitter(value_after(1), "+J (jitter)", where);
  } else if (starts("i")) {
    if (body.size() == 1) fail(where, "+I needs a file name, as in +IEx3.pov");
    opt.input = value_after(1);
  } else if (starts("o")) {
    if (body.size() == 1) fail(where, "+O needs a file name, or - for standard output");
    opt.output = value_after(1);
  } else if (starts("f") && key.size() >= 2) {
    opt.output_to_file = on;
    set_format(opt, value_after(1), where);
  } else if (key == "f") {
    opt.output_to_file = on;
  } else if (starts("ua")) {
    opt.output_alpha = on;
  } else if (starts("l")) {
    if (body.size() == 1) fail(where, "+L needs a folder");
    opt.library_paths.push_back(value_after(1));
  } else if (starts("gd")) {
    if (body.size() > 2) {
      opt.debug_file = value_after(2);
    } else {
      opt.debug_to_console = on;
    }
  } else if (starts("sr")) {
    opt.start_row = parse_bound(value_after(2), "+SR (start row)", where);
  } else if (starts("er")) {
    opt.end_row = parse_bound(value_after(2), "+ER (end row)", where);
  } else if (starts("sc")) {
    opt.start_col = parse_bound(value_after(2), "+SC (start column)", where);
  } else if (starts("ec")) {
    opt.end_col = parse_bound(value_after(2), "+EC (end column)", where);
  } else if (starts("mv")) {
    opt.version = parse_number(value_after(2), "+MV (language version)", where);
  } else if (starts("k") && !starts("kf") && !starts("ki")) {
    opt.clock = parse_number(value_after(1), "+K (clock)", where);
    opt.clock_on = true;
  } else if (starts("q")) {
    opt.quality = parse_int(value_after(1), "+Q (quality)", where, 0, 11);
  } else if (key == "d" || (starts("d") && key.size() == 2)) {
    opt.display = on;
  } else if (key == "x" || (starts("x") && key.size() > 1 &&
                            std::isdigit(static_cast<unsigned char>(key[1])))) {
    opt.allow_interrupt = on;
  } else if (key == "v") {
    opt.verbose = on;
  } else if (key == "p") {
    opt.pause = on;
  } else {
    fail(where, "unknown option '" + sw + "' (strale --help lists the options)");
  }
}

void apply_ini_setting(Options& opt, const std::string& raw_key, const std::string& raw_value,
                       const std::string& where) {
  const std::string key = lower(trim(raw_key));
  const std::string value = unquote(raw_value);
  auto num = [&](const char* what) { return parse_number(value, what, where); };
  auto flag = [&](const char* what) { return parse_bool(value, what, where); };
  if (key == "input_file_name") opt.input = value;
  else if (key == "output_file_name") opt.output = value;
  else if (key == "output_to_file") opt.output_to_file = flag("Output_To_File");
  else if (key == "output_file_type") set_format(opt, value, where);
  else if (key == "bits_per_color") opt.bits = parse_int(value, "Bits_Per_Color", where, 5, 16) > 8 ? 16 : 8;
  else if (key == "output_alpha") opt.output_alpha = flag("Output_Alpha");
  else if (key == "width") opt.width = parse_int(value, "Width", where, 1, 65535);
  else if (key == "height") opt.height = parse_int(value, "Height", where, 1, 65535);
  else if (key == "antialias") opt.antialias = flag("Antialias");
  else if (key == "antialias_threshold")
    opt.aa_threshold = parse_threshold(value, "Antialias_Threshold", where);
  else if (key == "sampling_method") opt.aa_method = parse_int(value, "Sampling_Method", where, 1, 2);
  else if (key == "antialias_depth") opt.aa_depth = parse_int(value, "Antialias_Depth", where, 1, 9);
  else if (key == "jitter") opt.jitter = flag("Jitter");
  else if (key == "jitter_amount") opt.jitter_amount = parse_jitter(value, "Jitter_Amount", where);
  else if (key == "display") opt.display = flag("Display");
  else if (key == "verbose") opt.verbose = flag("Verbose");
  else if (key == "pause_when_done") opt.pause = flag("Pause_When_Done");
  else if (key == "test_abort") opt.allow_interrupt = flag("Test_Abort");
  else if (key == "work_threads") opt.threads = parse_int(value, "Work_Threads", where, 1, 1024);
  else if (key == "library_path") opt.library_paths.push_back(value);
  else if (key == "debug_file") opt.debug_file = value;
  else if (key == "debug_console") opt.debug_to_console = flag("Debug_Console");
  else if (key == "start_row") opt.start_row = parse_bound(value, "Start_Row", where);
  else if (key == "end_row") opt.end_row = parse_bound(value, "End_Row", where);
  else if (key == "start_column") opt.start_col = parse_bound(value, "Start_Column", where);
  else if (key == "end_column") opt.end_col = parse_bound(value, "End_Column", where);
  else if (key == "display_gamma") opt.display_gamma = lower(value) == "srgb" ? 2.2 : num("Display_Gamma");
  else if (key == "file_gamma") {
    if (lower(value) == "srgb") opt.file_gamma.reset();  // POV-Ray's default, named
    else opt.file_gamma = num("File_Gamma");
  }
  else if (key == "clock") opt.clock = num("Clock"), opt.clock_on = true;
  else if (key == "version") opt.version = num("Version");
  else if (key == "radiosity_file_name")
    opt.radiosity_file = value;
  else if (key == "radiosity_from_file")
    opt.radiosity_from_file = flag("Radiosity_From_File");
  else if (key == "radiosity_to_file")
    opt.radiosity_to_file = flag("Radiosity_To_File");
  else if (key == "quality") opt.quality = parse_int(value, "Quality", where, 0, 11);
  else fail(where, "unknown INI setting '" + trim(raw_key) + "'");
}

void apply_ini_file(Options& opt, const std::string& path, const std::string& section) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OptionError(path + ": error: cannot open INI file");
  opt.ini_files.push_back(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string line;
  int line_no = 0;
  bool in_selected = section.empty();
  bool found_section = section.empty();
  // Lines end in LF, CRLF or a lone CR (old Mac files), so line numbers count all three.
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find_first_of("\r\n", at);
    line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    at = end == std::string::npos ? text.size()
         : (text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') ? end + 2
                                                                                 : end + 1;
    ++line_no;
    if (line.find('\0') != std::string::npos)
      throw OptionError(path + ":" + std::to_string(line_no) + ":1: error: not a text INI file");
    std::string t = trim(line);
    size_t indent = line.find_first_not_of(" \t");
    const std::string where =
        path + ":" + std::to_string(line_no) + ":" + std::to_string(indent == std::string::npos ? 1 : indent + 1);
    if (t.empty() || t[0] == ';' || t[0] == '#') continue;
    if (t[0] == '[') {
      size_t close = t.find(']');
      if (close == std::string::npos) fail(where, "section name has no closing ']'");
      std::string name = lower(trim(t.substr(1, close - 1)));
      in_selected = section.empty() || name == lower(section);
      found_section = found_section || in_selected;
      continue;
    }
    if (!in_selected) continue;
    if (t[0] == '+' || t[0] == '-') {
      // Switches may stand on an INI line, several separated by blanks.
      size_t p = 0;
      while (p < t.size()) {
        size_t e = t.find_first_of(" \t", p);
        std::string sw = t.substr(p, e == std::string::npos ? std::string::npos : e - p);
        if (!sw.empty() && sw[0] != ';') apply_switch(opt, sw, where);
        if (e == std::string::npos) break;
        p = t.find_first_not_of(" \t", e);
        if (p == std::string::npos) break;
      }
      continue;
    }
    size_t eq = t.find('=');
    if (eq == std::string::npos) fail(where, "expected Key=Value, got '" + t + "'");
    std::string value = t.substr(eq + 1);
    if (size_t sc = value.find(';'); sc != std::string::npos && value.find('"') == std::string::npos)
      value = value.substr(0, sc);
    apply_ini_setting(opt, t.substr(0, eq), value, where);
  }
  if (!found_section)
    opt.warnings.push_back(path + ": warning: no section [" + section +
                           "] in this INI file, so nothing was read from it");
}

Options parse_command_line(const std::vector<std::string>& args) {
  Options opt;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const std::string where = "command line argument " + std::to_string(i + 1);
    if (a == "--help" || a == "-help" || a == "-h" || a == "-?") {
      opt.show_help = true;
    } else if (a == "--version") {
      opt.show_version = true;
    } else if (a == "--parse-only") {
      opt.parse_only = true;
    } else if (a == "--unrestricted-files") {
      opt.unrestricted_files = true;
    } else if (a == "--radiosity-solution" || a.rfind("--radiosity-solution=", 0) == 0) {
      // The file follows as the next word or after '='.
      const bool joined = a.size() > 20;
      if (!joined && i + 1 >= args.size())
        fail(where,
             "--radiosity-solution needs a solution file (.srad), as in "
             "--radiosity-solution room.srad");
      opt.radiosity_solution = joined ? a.substr(21) : args[++i];
      if (opt.radiosity_solution->empty())
        fail(where, "--radiosity-solution needs a solution file (.srad)");
    } else if (a.rfind("--", 0) == 0) {
      fail(where, "unknown option '" + a + "' (strale --help lists the options)");
    } else if (a.size() > 1 && (a[0] == '+' || a[0] == '-')) {
      apply_switch(opt, a, where);
    } else if (size_t eq = a.find('='); eq != std::string::npos && eq > 0 &&
                                         a.find('/') > eq) {
      apply_ini_setting(opt, a.substr(0, eq), a.substr(eq + 1), where);
    } else {
      // file.ini or file.ini[Section] is an INI file; anything else is the scene.
      std::string file = a, section;
      if (!a.empty() && a.back() == ']') {
        size_t open = a.rfind('[');
        if (open != std::string::npos) {
          file = a.substr(0, open);
          section = a.substr(open + 1, a.size() - open - 2);
        }
      }
      if (ends_with_ci(file, ".ini")) {
        apply_ini_file(opt, file, section);
      } else if (double v; !a.empty() && std::from_chars(a.data(), a.data() + a.size(), v).ptr ==
                           a.data() + a.size()) {
        // "+A 0.3": the number is the value of the switch before it, not a scene file.
        fail(where, "'" + a + "' is not a scene file; a switch takes its value without a space, "
                    "as in +A0.3");
      } else {
        opt.input = a;
      }
    }
  }
  return opt;
}

PixelRegion resolve_region(const Options& opt) {
  auto row = [&](const std::optional<Options::Bound>& b, int size, int fallback, bool is_end) {
    if (!b) return fallback;
    if (b->fraction) {
      // POV-Ray maps fractions to pixel numbers; an end fraction covers up to that pixel.
      double v = b->value * size;
      return std::clamp(is_end ? int(std::ceil(v)) : int(std::floor(v)), 0, size);
    }
    // 1-based and inclusive, so start n is index n-1, end n is bound n. Clamped while still a
    // double: +SR1e40 must not overflow an int (found by options_fuzz).
    int n = int(std::clamp(b->value, 0.0, double(size) + 1));
    return std::clamp(is_end ? n : n - 1, 0, size);
  };
  PixelRegion r;
  r.first_row = row(opt.start_row, opt.height, 0, false);
  r.end_row = row(opt.end_row, opt.height, opt.height, true);
  r.first_col = row(opt.start_col, opt.width, 0, false);
  r.end_col = row(opt.end_col, opt.width, opt.width, true);
  return r;
}

std::string output_path(const Options& opt) {
  namespace fs = std::filesystem;
  const char* ext = opt.format == OutputFormat::Png ? ".png" : ".ppm";
  fs::path scene(opt.input);
  fs::path stem = scene.stem();
  if (opt.output) {
    const std::string& o = *opt.output;
    if (o == "-") return o;
    if (!o.empty() && (o.back() == '/' || fs::is_directory(o))) return (fs::path(o) / stem).string() + ext;
    // POV-Ray adds the extension unless the name ends in it (case aside here), so a +O that
    // names the scene or an INI file cannot replace it.
    if (!ends_with_ci(o, ext)) return o + ext;
    return o;
  }
  return (scene.parent_path() / stem).string() + ext;
}

std::string usage_text() {
  return R"(Usage: strale [options] [scene.pov] [file.ini[Section]] [Key=Value]
Renders a POV-Ray 3.7 scene. Options follow POV-Ray: + turns a switch on, - off; case does not
matter; the last one given wins.
  +I<file>        scene file (a bare file name works too)
  +O<file>        output file; +O- writes to standard output; default: beside the scene
  +W<n> +H<n>     image width and height (default 800x600)
  +A[t] / -A      adaptive anti-aliasing with threshold t (default 0.3)
  +AM1            sampling method (1: POV-Ray's adaptive method)
  +R<n>           anti-aliasing depth (default 3)
  +J[amount]      jitter anti-aliasing samples (default on, 1.0)
  +WT<n>          render threads (default: every core)
  +FN[16] +FP[16] write PNG (default) or PPM, 8 or 16 bits; -F writes no image
  +UA             write an alpha channel
  +L<folder>      add an include folder (accumulates)
  +GD<file>       write the #debug stream to a file; -GD keeps it off the console
  +SR +ER +SC +EC sub-region: start/end row and column (1-based, or fractions 0.0-1.0)
  +K<clock>       clock value; +MV<version> language version
  +RFO / +RFI     save radiosity's cache after its passes / load it and skip the pretrace
  +RF<file>       the cache file (default: the scene's name with .rca, beside the image)
  +D +X +V +P +Q  display, interrupt, verbose, pause, quality (accepted)
  --parse-only    parse, print POV-Ray's parser statistics, and stop
  --unrestricted-files  let #fopen read and write files in any folder
  --radiosity-solution FILE  show a strale-radiosity solution (.srad) in place of the
                  diffuse and ambient light of the surfaces it meshed
  --help, --version
)";
}

}  // namespace strale::app
