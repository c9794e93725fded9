// libFuzzer target for one mesh reader (chosen at compile time by COSK_FUZZ_FORMAT: off, obj, ply,
// stl). The bytes are parsed in memory by the reader itself (no file system), then a mesh that
// parses is also validated (`validate_mesh`, with hole filling and component selection on, so the
// repair paths run too). Any exception other than cosk's typed errors, any crash, leak, sanitizer
// report or hang is a finding.
//
// Built only with -DCOSK_FUZZ=ON and clang (see tests/fuzz/CMakeLists.txt); run by
// tests/fuzz/run_fuzzers.sh.

#include <cosk/core/errors.h>
#include <cosk/mesh/validate_mesh.h>

#include "io/detail/mesh_reader.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string_view>

#ifndef COSK_FUZZ_FORMAT
#error "define COSK_FUZZ_FORMAT (off, obj, ply or stl)"
#endif
#define COSK_FUZZ_CAT2(a, b) a##b
#define COSK_FUZZ_CAT(a, b) COSK_FUZZ_CAT2(a, b)
#define COSK_FUZZ_READER COSK_FUZZ_CAT(read_, COSK_FUZZ_FORMAT)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Small limits keep each input cheap, so the fuzzer explores formats, not allocation sizes.
  cosk::io_detail::Context ctx{"fuzz", cosk::ReadMeshParams{.max_faces = 200'000,
                                                           .max_vertices = 200'000,
                                                           .max_file_bytes = 1 << 20}};
  cosk::Mesh mesh;
  try {
    mesh = cosk::io_detail::COSK_FUZZ_READER(bytes, ctx);
  } catch (const cosk::InvalidInput&) {
    return 0;
  } catch (const cosk::IoError&) {
    return 0;
  }
  // A reader that returns must return a well-formed soup: indices in range, finite coordinates.
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= mesh.V.rows()) {
        std::fprintf(stderr, "reader returned face %ld with index %d of %ld vertices\n",
                     static_cast<long>(f), mesh.F(f, c), static_cast<long>(mesh.V.rows()));
        std::abort();
      }
  if (!mesh.V.allFinite()) {
    std::fprintf(stderr, "reader returned a non-finite coordinate\n");
    std::abort();
  }
  for (const bool repair : {false, true}) {
    try {
      const cosk::Mesh valid = cosk::validate_mesh(
          mesh, "fuzz", cosk::ValidateParams{.keep_largest_component = repair,
                                             .max_hole_edges = repair ? 64 : 0});
      (void)valid;
    } catch (const cosk::InvalidInput&) {
    } catch (const cosk::SolverError&) {
    }
  }
  return 0;
}
