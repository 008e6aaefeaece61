// libFuzzer entry over every mesh reader: the first byte picks the format (OBJ, PLY ASCII or
// binary, OFF, VRML, STL), the rest is the file. A reader must return a mesh or throw its own
// error (MeshIoError, MeshError); anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "geometry/meshio/meshio.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using strale::meshio::Format;
  if (size < 1) return 0;
  static constexpr Format kFormats[] = {Format::Obj, Format::PlyAscii, Format::PlyBinary,
                                        Format::Off, Format::Vrml, Format::Stl};
  const Format format = kFormats[data[0] % (sizeof kFormats / sizeof kFormats[0])];
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    (void)strale::meshio::read_mesh_from(text, format, "fuzz");
  } catch (const strale::meshio::MeshIoError&) {
  } catch (const strale::mesh::MeshError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
