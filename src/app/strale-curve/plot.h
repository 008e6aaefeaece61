// A small 2D figure model (panels of polylines, markers and labels) written as SVG or
// rasterised (anti-aliased) into a PNG.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "math/vec.h"

namespace strale::curve_tool {

using math::Vec2;

struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
};

inline constexpr Color kBlack{0, 0, 0};
inline constexpr Color kGrey{150, 150, 150};
inline constexpr Color kBlue{31, 90, 190};
inline constexpr Color kRed{205, 40, 40};
inline constexpr Color kGreen{30, 150, 60};
inline constexpr Color kOrange{235, 140, 20};
inline constexpr Color kPurple{130, 60, 170};

struct Polyline {
  std::vector<Vec2> points;
  Color color = kBlue;
  double width = 2;  // pixels
  bool dashed = false;
  bool closed = false;
};

struct Marker {
  Vec2 at;
  Color color = kBlack;
  double radius = 3.5;  // pixels
  bool filled = true;
};

struct Label {
  Vec2 at;  // data coordinates; the text starts a few pixels right of and above it
  std::string text;
  Color color = kBlack;
  Vec2 offset{5, -5};  // pixels from the point to the text's baseline start (y down)
};

struct Panel {
  std::string title;
  std::vector<Polyline> lines;
  std::vector<Marker> markers;
  std::vector<Label> labels;
  std::vector<std::pair<std::string, Color>> legend;
};

struct Figure {
  std::vector<Panel> panels;  // side by side
  int panel_size = 420;       // pixels, square panels
  std::string caption;        // under the panels; '\n' starts another line
};

// Throws std::runtime_error when the file cannot be written.
void write_svg(const Figure& f, const std::string& path);
void write_png(const Figure& f, const std::string& path);
// Picks the writer by extension (.svg or .png); anything else is an error.
void write_figure(const Figure& f, const std::string& path);

}  // namespace strale::curve_tool
