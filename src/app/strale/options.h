// The strale command line: POV-Ray 3.7's switches (+W512, -A, +IEx3.pov) and INI files
// (Width=512), read into one Options value. Later switches win, as in POV-Ray.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace strale::app {

enum class OutputFormat { Png, Ppm };

struct Options {
  std::string input;                      // scene file
  std::optional<std::string> output;      // +O: file, folder (ending in '/'), or "-" for stdout
  bool output_to_file = true;             // -F turns writing off
  OutputFormat format = OutputFormat::Png;
  int bits = 8;                           // +FN16 etc.
  bool output_alpha = false;              // +UA
  int width = 800, height = 600;          // POV-Ray's defaults
  bool antialias = false;
  double aa_threshold = 0.3;
  int aa_method = 1;
  int aa_depth = 3;
  bool jitter = true;
  double jitter_amount = 1.0;
  bool display = false;                   // +D
  bool verbose = false;                   // +V
  bool pause = false;                     // +P
  bool allow_interrupt = false;           // +X
  int threads = 0;                        // +WT; 0: all cores
  std::vector<std::string> library_paths; // +L, accumulating in order
  std::optional<std::string> debug_file;  // +GD<file>
  bool debug_to_console = true;           // +GD / -GD
  // Sub-region as given: a value written with a decimal point and at most 1 is a fraction of the
  // image, anything else a 1-based row or column number, as POV-Ray reads +SR/+ER/+SC/+EC.
  struct Bound {
    double value;
    bool fraction;
  };
  std::optional<Bound> start_row, end_row, start_col, end_col;
  double display_gamma = 2.2;
  std::optional<double> file_gamma;
  double clock = 0.0;
  bool clock_on = false;  // +K or Clock= was given
  double version = 3.7;
  int quality = 9;
  // Radiosity's cache file: +RF<file> / Radiosity_File_Name (default: the scene's name with
  // .rca, beside the image), loaded by +RFI / Radiosity_From_File and saved by +RFO /
  // Radiosity_To_File.
  std::optional<std::string> radiosity_file;
  bool radiosity_from_file = false, radiosity_to_file = false;
  bool parse_only = false;                // --parse-only
  bool unrestricted_files = false;        // --unrestricted-files: #fopen anywhere
  // --radiosity-solution FILE: a strale-radiosity solution (.srad) the final pass shows.
  std::optional<std::string> radiosity_solution;
  bool show_help = false;
  bool show_version = false;
  std::vector<std::string> ini_files;     // every INI file read, so no output replaces one
  std::vector<std::string> warnings;      // "where: warning: ..." lines for the caller to print
};

// An error in the command line or an INI file; what() is the whole message a person reads,
// already prefixed with "file:line:column: error:" when it comes from an INI file.
struct OptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Applies one switch such as "+W512" or "-A"; `where` names its origin for messages.
void apply_switch(Options& opt, const std::string& sw, const std::string& where);
// Applies one INI setting such as Width=512 (key case-insensitive).
void apply_ini_setting(Options& opt, const std::string& key, const std::string& value,
                       const std::string& where);
// Reads an INI file: "Key=Value" lines, ';' comments, [sections], and switches on their own.
// `section` selects one section (POV-Ray's file.ini[Section]); empty means the unnamed part and
// every section, as POV-Ray reads a file given without a section.
void apply_ini_file(Options& opt, const std::string& path, const std::string& section);
// The whole command line (argv[1..]).
Options parse_command_line(const std::vector<std::string>& args);

// A pixel range resolved against the image size: 0-based, end exclusive.
struct PixelRegion {
  int first_row, end_row, first_col, end_col;
};
PixelRegion resolve_region(const Options& opt);

// The output file POV-Ray would write for these options (beside the scene, scene name + .png).
// A +O name gets the format's extension unless it already ends in it, as POV-Ray does, so
// +OEx3.pov writes Ex3.pov.png.
std::string output_path(const Options& opt);

std::string usage_text();

}  // namespace strale::app
