#include "app/strale-curve/plot.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/strale-curve/font5x7.h"
#include "app/strale-curve/png_write.h"

namespace strale::curve_tool {

namespace {

constexpr int kTitle = 30;    // title band above each panel
constexpr int kCaption = 24;  // per caption line under the figure
constexpr int kMargin = 22;
constexpr int kTextScale = 2;  // font pixel size in image pixels
constexpr int kAdvance = 6 * kTextScale;

// Data-to-pixel mapping of one panel: uniform scale, y up.
struct Frame {
  double x0 = 0, y0 = 0, scale = 1;
  int left = 0, top = 0, size = 0;
  Vec2 map(const Vec2& p) const {
    return {left + (p.x - x0) * scale, top + size - (p.y - y0) * scale};
  }
};

Frame frame_of(const Panel& p, int index, int panel_size) {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  auto grow = [&](const Vec2& q) {
    xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
    ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
  };
  for (const auto& l : p.lines)
    for (const auto& q : l.points) grow(q);
  for (const auto& m : p.markers) grow(m.at);
  if (xmin > xmax) xmin = ymin = 0, xmax = ymax = 1;
  Frame f;
  f.size = panel_size - 2 * kMargin;
  f.left = index * panel_size + kMargin;
  f.top = kTitle + kMargin / 2;
  const double span = std::max({xmax - xmin, ymax - ymin, 1e-12});
  f.scale = f.size / span;
  // Centre the data in the square.
  f.x0 = xmin - (span - (xmax - xmin)) / 2;
  f.y0 = ymin - (span - (ymax - ymin)) / 2;
  return f;
}

int figure_width(const Figure& f) {
  return std::max<int>(1, f.panels.size()) * f.panel_size;
}
std::vector<std::string> caption_lines(const Figure& f) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : f.caption) {
    if (c == '\n')
      lines.push_back(cur), cur.clear();
    else
      cur += c;
  }
  if (!cur.empty()) lines.push_back(cur);
  return lines;
}

int figure_height(const Figure& f) {
  return kTitle + f.panel_size - kMargin / 2 + int(caption_lines(f).size()) * kCaption;
}

std::string hex(Color c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
  return b;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

// ---- raster ----

struct Canvas {
  int w, h;
  std::vector<float> rgb;  // 0..1
  std::vector<float> mask;
  int mx0, my0, mx1, my1;  // touched region of the mask

  Canvas(int w_, int h_) : w(w_), h(h_), rgb(size_t(w_) * h_ * 3, 1.0f), mask(size_t(w_) * h_) {
    reset_box();
  }
  void reset_box() { mx0 = w, my0 = h, mx1 = -1, my1 = -1; }

  void cover(int x, int y, float a) {
    if (x < 0 || y < 0 || x >= w || y >= h || a <= 0) return;
    float& m = mask[size_t(y) * w + x];
    m = std::max(m, std::min(a, 1.0f));
    mx0 = std::min(mx0, x), my0 = std::min(my0, y), mx1 = std::max(mx1, x), my1 = std::max(my1, y);
  }

  // Blends the mask in one colour and clears it.
  void composite(Color c) {
    const float cr = c.r / 255.0f, cg = c.g / 255.0f, cb = c.b / 255.0f;
    for (int y = my0; y <= my1; ++y)
      for (int x = mx0; x <= mx1; ++x) {
        float& m = mask[size_t(y) * w + x];
        if (m <= 0) continue;
        float* p = &rgb[(size_t(y) * w + x) * 3];
        p[0] += (cr - p[0]) * m, p[1] += (cg - p[1]) * m, p[2] += (cb - p[2]) * m;
        m = 0;
      }
    reset_box();
  }

  // A thick segment with round caps; dash pattern measured from `offset` along the polyline.
  void segment(Vec2 a, Vec2 b, double width, bool dashed, double offset) {
    const double r = width / 2;
    const int x0 = int(std::floor(std::min(a.x, b.x) - r - 1)),
              x1 = int(std::ceil(std::max(a.x, b.x) + r + 1));
    const int y0 = int(std::floor(std::min(a.y, b.y) - r - 1)),
              y1 = int(std::ceil(std::max(a.y, b.y) + r + 1));
    const Vec2 d = b - a;
    const double len2 = d.x * d.x + d.y * d.y, len = std::sqrt(len2);
    for (int y = std::max(0, y0); y <= std::min(h - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(w - 1, x1); ++x) {
        const Vec2 p{x + 0.5 - a.x, y + 0.5 - a.y};
        double t = len2 > 0 ? (p.x * d.x + p.y * d.y) / len2 : 0;
        t = std::clamp(t, 0.0, 1.0);
        const double ex = p.x - d.x * t, ey = p.y - d.y * t;
        const double dist = std::sqrt(ex * ex + ey * ey);
        if (dashed && std::fmod(offset + t * len, 13.0) > 8.0) continue;
        cover(x, y, float(std::clamp(r + 0.5 - dist, 0.0, 1.0)));
      }
  }

  void disc(Vec2 c, double radius, bool filled) {
    for (int y = int(c.y - radius - 2); y <= int(c.y + radius + 2); ++y)
      for (int x = int(c.x - radius - 2); x <= int(c.x + radius + 2); ++x) {
        const double d = std::hypot(x + 0.5 - c.x, y + 0.5 - c.y);
        const double a = filled ? radius + 0.5 - d : 0.75 + 0.5 - std::fabs(d - radius);
        cover(x, y, float(std::clamp(a, 0.0, 1.0)));
      }
  }

  void text(int x, int y, const std::string& s) {  // y = baseline
    for (char c : s) {
      const std::uint8_t* g = glyph5x7(c);
      // Letters with descenders sit two font pixels lower.
      const int drop = (c == 'g' || c == 'p' || c == 'q' || c == 'y') ? 2 * kTextScale : 0;
      for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 5; ++col)
          if (g[row] & (0x10 >> col))
            for (int dy = 0; dy < kTextScale; ++dy)
              for (int dx = 0; dx < kTextScale; ++dx)
                cover(x + col * kTextScale + dx, y - (7 - row) * kTextScale + dy + drop, 1.0f);
      x += kAdvance;
    }
  }
};

}  // namespace

void write_svg(const Figure& f, const std::string& path) {
  std::ostringstream o;
  const int W = figure_width(f), H = figure_height(f);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"14\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o.precision(6);
  for (size_t i = 0; i < f.panels.size(); ++i) {
    const Panel& p = f.panels[i];
    const Frame fr = frame_of(p, int(i), f.panel_size);
    o << "<text x=\"" << i * f.panel_size + f.panel_size / 2
      << "\" y=\"20\" text-anchor=\"middle\">" << escape(p.title) << "</text>\n";
    for (const auto& l : p.lines) {
      o << "<" << (l.closed ? "polygon" : "polyline") << " fill=\"none\" stroke=\"" << hex(l.color)
        << "\" stroke-width=\"" << l.width
        << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
      if (l.dashed) o << " stroke-dasharray=\"8 5\"";
      o << " points=\"";
      for (const auto& q : l.points) {
        const Vec2 m = fr.map(q);
        o << m.x << ',' << m.y << ' ';
      }
      o << "\"/>\n";
    }
    for (const auto& m : p.markers) {
      const Vec2 c = fr.map(m.at);
      o << "<circle cx=\"" << c.x << "\" cy=\"" << c.y << "\" r=\"" << m.radius << "\" "
        << (m.filled ? "fill=\"" + hex(m.color) + "\""
                     : "fill=\"white\" stroke=\"" + hex(m.color) + "\"")
        << "/>\n";
    }
    for (const auto& l : p.labels) {
      const Vec2 c = fr.map(l.at);
      o << "<text x=\"" << c.x + l.offset.x << "\" y=\"" << c.y + l.offset.y << "\" fill=\""
        << hex(l.color) << "\">" << escape(l.text) << "</text>\n";
    }
    for (size_t k = 0; k < p.legend.size(); ++k) {
      const int y = fr.top + 16 + int(k) * 20, x = int(i) * f.panel_size + kMargin;
      o << "<line x1=\"" << x << "\" y1=\"" << y - 5 << "\" x2=\"" << x + 22 << "\" y2=\"" << y - 5
        << "\" stroke=\"" << hex(p.legend[k].second) << "\" stroke-width=\"3\"/>\n"
        << "<text x=\"" << x + 28 << "\" y=\"" << y << "\">" << escape(p.legend[k].first)
        << "</text>\n";
    }
  }
  const auto lines = caption_lines(f);
  for (size_t k = 0; k < lines.size(); ++k)
    o << "<text x=\"" << W / 2 << "\" y=\"" << H - 8 - int(lines.size() - 1 - k) * kCaption
      << "\" text-anchor=\"middle\">" << escape(lines[k]) << "</text>\n";
  o << "</svg>\n";
  std::ofstream out(path);
  out << o.str();
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_png(const Figure& f, const std::string& path) {
  const int W = figure_width(f), H = figure_height(f);
  Canvas cv(W, H);
  for (size_t i = 0; i < f.panels.size(); ++i) {
    const Panel& p = f.panels[i];
    const Frame fr = frame_of(p, int(i), f.panel_size);
    const int tw = int(p.title.size()) * kAdvance;
    cv.text(int(i) * f.panel_size + (f.panel_size - tw) / 2, 22, p.title);
    cv.composite(kBlack);
    for (const auto& l : p.lines) {
      double offset = 0;
      const size_t n = l.points.size();
      for (size_t k = 0; k + 1 < n + (l.closed ? 1 : 0); ++k) {
        const Vec2 a = fr.map(l.points[k]), b = fr.map(l.points[(k + 1) % n]);
        cv.segment(a, b, l.width, l.dashed, offset);
        offset += std::hypot(b.x - a.x, b.y - a.y);
      }
      if (n == 1) cv.disc(fr.map(l.points[0]), l.width / 2, true);
      cv.composite(l.color);
    }
    for (const auto& m : p.markers) {
      if (!m.filled) {  // white inside
        cv.disc(fr.map(m.at), m.radius, true);
        cv.composite({255, 255, 255});
      }
      cv.disc(fr.map(m.at), m.radius, m.filled);
      cv.composite(m.color);
    }
    for (const auto& l : p.labels) {
      const Vec2 c = fr.map(l.at);
      cv.text(int(c.x + l.offset.x), int(c.y + l.offset.y), l.text);
      cv.composite(l.color);
    }
    for (size_t k = 0; k < p.legend.size(); ++k) {
      const int y = fr.top + 16 + int(k) * 20, x = int(i) * f.panel_size + kMargin;
      cv.segment({double(x), y - 5.0}, {x + 22.0, y - 5.0}, 3, false, 0);
      cv.composite(p.legend[k].second);
      cv.text(x + 28, y + 1, p.legend[k].first);
      cv.composite(kBlack);
    }
  }
  const auto lines = caption_lines(f);
  for (size_t k = 0; k < lines.size(); ++k) {
    cv.text((W - int(lines[k].size()) * kAdvance) / 2, H - 8 - int(lines.size() - 1 - k) * kCaption,
            lines[k]);
    cv.composite(kBlack);
  }
  std::vector<std::uint8_t> bytes(cv.rgb.size());
  for (size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = std::uint8_t(std::lround(std::clamp(cv.rgb[i], 0.0f, 1.0f) * 255));
  write_png_rgb8(path, W, H, bytes);
}

void write_figure(const Figure& f, const std::string& path) {
  auto ends = [&](const char* ext) {
    const std::string e(ext);
    return path.size() >= e.size() &&
           std::equal(e.rbegin(), e.rend(), path.rbegin(), [](char a, char b) {
             return a == std::tolower(static_cast<unsigned char>(b));
           });
  };
  if (ends(".svg")) return write_svg(f, path);
  if (ends(".png")) return write_png(f, path);
  throw std::runtime_error("-o " + path + ": the output must end in .svg or .png");
}

}  // namespace strale::curve_tool
