#include "gi/solution_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gi/meshing.h"
#include "gi/write_file.h"

namespace strale::gi {

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull, kFnvPrime = 1099511628211ull;

void mix(std::uint64_t& h, const void* data, std::size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * kFnvPrime;
}
void mix(std::uint64_t& h, double v) {
  // Rounded to float: the same scene meshed again on another machine hashes alike.
  const float f = float(v);
  mix(h, &f, sizeof f);
}
void mix(std::uint64_t& h, const Vec3& v) {
  mix(h, v.x);
  mix(h, v.y);
  mix(h, v.z);
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

std::uint64_t fingerprint(const Model& model) {
  std::uint64_t h = kFnvOffset;
  for (const Vec3& v : model.vertices) mix(h, v);
  mix(h, model.corners.data(), model.corners.size() * sizeof(Index));
  for (const Element& e : model.elements) {
    mix(h, e.emission);
    mix(h, e.reflectance);
    mix(h, &e.surface, sizeof e.surface);
  }
  for (const Surface& s : model.surfaces) mix(h, s.source.data(), s.source.size());
  return h;
}

void write_solution(const std::string& path, const SolutionFile& s) {
  std::ostringstream body;
  body.precision(17);
  body << "strale radiosity solution 1\n";
  body << "mesh_size " << s.mesh_size << "\n";
  body << "fingerprint " << hex(s.fingerprint) << "\n";
  body << "surfaces " << s.model.surfaces.size() << "\n";
  for (const Surface& f : s.model.surfaces)
    body << f.object << ' ' << side_name(f.side) << ' ' << f.source << "\n";
  body << "vertices " << s.model.vertices.size() << "\n";
  for (const Vec3& v : s.model.vertices) body << v.x << ' ' << v.y << ' ' << v.z << "\n";
  body << "elements " << s.model.size() << "\n";
  for (std::size_t i = 0; i < s.model.size(); ++i) {
    const Element& e = s.model.elements[i];
    body << e.surface << ' ' << e.count;
    for (Index k = 0; k < e.count; ++k) body << ' ' << s.model.corners[e.first + k];
    const Rgb& b = s.radiosity[i];
    body << ' ' << b.x << ' ' << b.y << ' ' << b.z << "\n";
  }
  const std::string text = body.str();
  std::uint64_t h = kFnvOffset;
  mix(h, text.data(), text.size());
  write_file(path, [&](std::ostream& f) { f << text << "checksum " << hex(h) << "\n"; });
}

namespace {

class Reader {
 public:
  Reader(const std::string& path, std::string text) : path_(path), text_(std::move(text)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw SolutionError(path_ + ":" + std::to_string(line_) + ": error: " + what);
  }
  // The next line, without its line break.
  std::string line() {
    if (pos_ >= text_.size()) fail("the solution file ends too early (damaged?)");
    const std::size_t end = text_.find('\n', pos_);
    if (end == std::string::npos) fail("the solution file ends too early (damaged?)");
    std::string l = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    return l;
  }
  // "key value" with the expected key.
  std::string keyed(const std::string& key) {
    const std::string l = line();
    if (l.rfind(key + " ", 0) != 0) fail("expected '" + key + "' (damaged?)");
    return l.substr(key.size() + 1);
  }
  std::size_t count(const std::string& key, std::size_t limit) {
    const std::string v = keyed(key);
    char* end = nullptr;
    const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n > limit) fail("bad " + key + " count '" + v + "'");
    return std::size_t(n);
  }
  std::size_t pos() const { return pos_; }
  const std::string& text() const { return text_; }

 private:
  std::string path_, text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

double finite(Reader& r, std::istringstream& in) {
  double v;
  if (!(in >> v) || !std::isfinite(v)) r.fail("bad number (damaged?)");
  return v;
}

}  // namespace

SolutionFile read_solution(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SolutionError(path + ": error: cannot open the solution file");
  std::stringstream ss;
  ss << f.rdbuf();
  Reader r(path, ss.str());
  if (r.line() != "strale radiosity solution 1") r.fail("not a Strale radiosity solution");
  SolutionFile s;
  {
    std::istringstream in(r.keyed("mesh_size"));
    s.mesh_size = finite(r, in);
    if (!(s.mesh_size > 0)) r.fail("the mesh size must be positive");
  }
  {
    const std::string v = r.keyed("fingerprint");
    char* end = nullptr;
    s.fingerprint = std::strtoull(v.c_str(), &end, 16);
    if (v.size() != 16 || *end != '\0') r.fail("bad fingerprint '" + v + "'");
  }
  const std::size_t limit = std::size_t(1) << 31;
  const std::size_t ns = r.count("surfaces", limit);
  for (std::size_t i = 0; i < ns; ++i) {
    std::istringstream in(r.line());
    Surface sf;
    std::string side;
    if (!(in >> sf.object >> side) || (side != "front" && side != "back"))
      r.fail("bad surface line");
    sf.side = side == "front" ? Side::Front : Side::Back;
    std::getline(in >> std::ws, sf.source);
    s.model.surfaces.push_back(sf);
  }
  const std::size_t nv = r.count("vertices", limit);
  s.model.vertices.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    std::istringstream in(r.line());
    Vec3 v;
    v.x = finite(r, in);
    v.y = finite(r, in);
    v.z = finite(r, in);
    s.model.vertices.push_back(v);
  }
  const std::size_t ne = r.count("elements", limit);
  for (std::size_t i = 0; i < ne; ++i) {
    std::istringstream in(r.line());
    long surface = -1, count = 0;
    if (!(in >> surface >> count) || surface < 0 || std::size_t(surface) >= ns || count < 3 ||
        count > Poly::kMax)
      r.fail("bad element line");
    Index ids[Poly::kMax];
    for (long k = 0; k < count; ++k) {
      long v = -1;
      if (!(in >> v) || v < 0 || std::size_t(v) >= nv) r.fail("bad corner index");
      ids[k] = Index(v);
    }
    Rgb b;
    b.x = finite(r, in);
    b.y = finite(r, in);
    b.z = finite(r, in);
    if (!s.model.add_element(ids, int(count), {}, {}, Index(surface), true))
      r.fail("a degenerate element");
    s.radiosity.push_back(b);
  }
  const std::size_t body_end = r.pos();
  const std::string sum = r.keyed("checksum");
  std::uint64_t h = kFnvOffset;
  mix(h, r.text().data(), body_end);
  if (sum != hex(h)) r.fail("the checksum does not match: the solution file is damaged");
  return s;
}

void check_solution_scene(const std::string& path, const SolutionFile& solution,
                          const scene::Scene& scene) {
  MeshingOptions o;
  o.element_size = solution.mesh_size;
  o.ambient_light = ambient_emission(scene);
  Model m;
  try {
    m = mesh_scene(scene, o);
  } catch (const MeshingError& e) {
    throw SolutionError(path +
                        ": error: the scene cannot be meshed as the solution was: " + e.what());
  }
  if (fingerprint(m) != solution.fingerprint)
    throw SolutionError(path +
                        ": error: the solution belongs to another scene (or the scene "
                        "changed since it was solved)");
}

}  // namespace strale::gi
