// cosk synth: generate a labelled synthetic family.
//
//   synth_family(params) --> DIR/<name>.off + DIR/<name>.seg, one summary line per shape

#include "command.h"

#include <cosk/core/errors.h>
#include <cosk/io/segmentation_io.h>
#include <cosk/io/write_mesh.h>
#include <cosk/synth/synth_family.h>

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <system_error>

namespace cosk::cli {

void register_synth(CLI::App& app, Action& selected) {
  struct Options {
    std::string family = "quadruped";
    int count = 6;
    std::uint64_t seed = 1;
    std::string out;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "synth", "generate a labelled synthetic family: DIR/<name>.off + DIR/<name>.seg");
  std::map<std::string, SynthFamily> families;
  for (SynthFamily f : synth_families) families.emplace(std::string(to_string(f)), f);
  sub->add_option("--family", opt->family, "family to generate")
      ->check(CLI::IsMember(families))
      ->capture_default_str();
  sub->add_option("--count", opt->count, "number of shapes")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--seed", opt->seed, "random seed, 0..2^64-1 (same seed, same files)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--out", opt->out, "output folder (created if missing)")->required();
  add_threads_option(*sub, opt->threads);
  sub->callback([opt, &selected] {
    selected = [opt] {
      return with_threads(opt->threads, [&] {
        const std::filesystem::path dir(opt->out);
        std::error_code ec;
        if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
          throw IoError(with_context(dir.string(), "exists and is not a folder"));
        std::filesystem::create_directories(dir, ec);
        if (!std::filesystem::is_directory(dir, ec))
          throw IoError(with_context(dir.string(), "cannot create output folder: " + ec.message()));
        const std::vector<SynthShape> shapes =
            synth_family({.family = *synth_family_from_string(opt->family),
                          .count = opt->count,
                          .seed = opt->seed});
        for (const SynthShape& shape : shapes) {
          write_off(dir / (shape.name + ".off"), shape.mesh);
          write_segmentation(dir / (shape.name + ".seg"), shape.face_label);
          std::cout << shape.name << ": " << shape.mesh.V.rows() << " vertices, "
                    << shape.mesh.F.rows() << " faces, " << shape.part_names.size()
                    << " parts (";
          for (size_t p = 0; p < shape.part_names.size(); ++p)
            std::cout << (p ? " " : "") << p << "=" << shape.part_names[p];
          std::cout << ")\n";
        }
        return int(ExitCode::ok);
      });
    };
  });
}

}  // namespace cosk::cli
