// cosk: co-skeletons for shape families, from the command line.
//
//   cosk info | synth | skeleton | descriptors | run | eval | blend | render  (see --help)
//
// Exit codes: 0 success, 1 other failure, 2 usage error, 3 invalid input (DESIGN.md).

#include "command.h"

#include <cosk/core/errors.h>

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>

#include <iostream>

namespace cosk::cli {

int with_threads(int threads, const std::function<int()>& body) {
  const int n = threads > 0 ? threads : oneapi::tbb::info::default_concurrency();
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                    static_cast<size_t>(n));
  return body();
}

}  // namespace cosk::cli

// Each subcommand lives in its own file and registers itself here.
namespace cosk::cli {
void register_run(CLI::App&, Action&);
void register_blend(CLI::App&, Action&);
void register_synth(CLI::App& app, Action& selected);
void register_info(CLI::App& app, Action& selected);
void register_skeleton(CLI::App& app, Action& selected);
void register_descriptors(CLI::App& app, Action& selected);
void register_eval(CLI::App& app, Action& selected);
void register_render(CLI::App& app, Action& selected);
}  // namespace cosk::cli

int main(int argc, char** argv) {
  using namespace cosk::cli;
  CLI::App app{"cosk: consistent curve skeletons (co-skeletons) for 3D shape families"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "cosk 0.1.0");
  Action selected;
  for (Registrar add : std::initializer_list<Registrar>{
           register_run,
           register_blend,
           register_synth,
           register_info,
           register_skeleton,
           register_descriptors,
           register_eval,
           register_render,
       })
    add(app, selected);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ExitCode::ok : ExitCode::usage;
  }
  try {
    return selected ? selected() : ExitCode::usage;
  } catch (const cosk::InvalidInput& e) {
    std::cerr << "cosk: " << e.what() << '\n';
    return ExitCode::invalid_input;
  } catch (const cosk::IoError& e) {
    std::cerr << "cosk: " << e.what() << '\n';
    return ExitCode::failure;
  } catch (const std::exception& e) {
    std::cerr << "cosk: " << e.what() << '\n';
    return ExitCode::failure;
  }
}
