// The .srad solution file: round trip, damaged files, another scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gi/meshing.h"
#include "gi/solution_file.h"

namespace strale::gi {
namespace {

namespace fs = std::filesystem;

scene::Scene one_sphere(double radius) {
  auto o = std::make_shared<scene::Object>();
  o->shape = scene::Sphere{{0, 0, 0}, radius};
  scene::Scene s;
  s.objects = {o};
  return s;
}

struct Saved {
  std::string path = (fs::temp_directory_path() / "strale_gi_solution_test.srad").string();
  scene::Scene scene = one_sphere(1);
  SolutionFile solution;
  Saved() {
    MeshingOptions o;
    o.element_size = 0.5;
    solution.model = mesh_scene(scene, o);
    solution.mesh_size = 0.5;
    solution.fingerprint = fingerprint(solution.model);
    for (Index i = 0; i < solution.model.size(); ++i)
      solution.radiosity.push_back({0.1 * i, 1.0 / 3, 2e-17});
    write_solution(path, solution);
  }
  ~Saved() { fs::remove(path); }
  std::string text() const {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  void overwrite(const std::string& t) const { std::ofstream(path) << t; }
};

TEST(SolutionFile, RoundTripIsExact) {
  Saved s;
  const SolutionFile back = read_solution(s.path);
  EXPECT_EQ(back.fingerprint, s.solution.fingerprint);
  EXPECT_EQ(back.mesh_size, 0.5);
  ASSERT_EQ(back.model.size(), s.solution.model.size());
  EXPECT_EQ(back.model.vertices, s.solution.model.vertices);
  EXPECT_EQ(back.model.corners, s.solution.model.corners);
  EXPECT_EQ(back.radiosity, s.solution.radiosity);
  EXPECT_EQ(back.model.surfaces.size(), 2u);
  EXPECT_NO_THROW(check_solution_scene(s.path, back, s.scene));
}

TEST(SolutionFile, DamagedFilesAreRefused) {
  Saved s;
  const std::string good = s.text();
  // One digit changed: the checksum catches it.
  std::string bad = good;
  const std::size_t at = bad.find("vertices");
  bad[bad.find('.', at) + 1] = bad[bad.find('.', at) + 1] == '1' ? '2' : '1';
  s.overwrite(bad);
  try {
    read_solution(s.path);
    ADD_FAILURE() << "accepted a damaged file";
  } catch (const SolutionError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
  }
  // Cut short.
  s.overwrite(good.substr(0, good.size() / 2));
  EXPECT_THROW(read_solution(s.path), SolutionError);
  // Not a solution at all.
  s.overwrite("sphere { 0, 1 }\n");
  EXPECT_THROW(read_solution(s.path), SolutionError);
  fs::remove(s.path);
  EXPECT_THROW(read_solution(s.path), SolutionError);
}

TEST(SolutionFile, AnotherSceneIsRefused) {
  Saved s;
  const SolutionFile back = read_solution(s.path);
  try {
    check_solution_scene(s.path, back, one_sphere(1.01));
    ADD_FAILURE() << "accepted another scene";
  } catch (const SolutionError& e) {
    EXPECT_NE(std::string(e.what()).find("another scene"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strale::gi
