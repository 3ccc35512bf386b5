// swarm-world: builds an obstacle world from a world file (or loads a .bt),
// prints its size, resolution, occupied voxel count and memory, and
// optionally saves it as an OctoMap .bt (viewable with octovis), or writes
// its occupied cells as merged boxes in JSON (what swarm-view draws: the
// world the simulator raycasts, box_export.hpp).
//
//   swarm-world FILE.yaml [--save out.bt] [--info]
//   swarm-world FILE.bt --info
//   swarm-world RUN/world.bt --export-boxes OUT.json   (- : the JSON alone on stdout)
//
// No middleware: reads the file, writes stdout and the .bt. Exit status 0 on
// success, 1 for a bad world file or a write error (message on stderr),
// 2 for bad arguments.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "world/world.hpp"
#include "world/world_spec.hpp"
#include "box_export.hpp"
#include "world_report.hpp"

namespace {

int do_main(int argc, char** argv) {
  CLI::App app{"Build an obstacle world, report it and save it as OctoMap .bt"};
  std::string input, save_path, boxes_path;
  bool info = false;
  app.add_option("FILE", input, "world file (.yaml with a top-level 'world:'), or a .bt to inspect")->required();
  app.add_option("--save", save_path, "write the built octree to this .bt file");
  app.add_flag("--info", info, "also list the obstacles and the acceleration structures");
  app.add_option("--export-boxes", boxes_path,
                 "write the occupied cells as merged boxes to this JSON file ('-': stdout, nothing else printed)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    std::optional<swarm::world::WorldSpec> spec;
    const bool is_bt = std::filesystem::path(input).extension() == ".bt";
    if (!is_bt) spec = swarm::world::loadWorldFile(input);
    const swarm::world::World world = is_bt ? swarm::world::World::loadBt(input) : swarm::world::World::build(*spec);
    if (boxes_path == "-") {
      swarm::tools::writeBoxesJson(std::cout, input, swarm::tools::occupiedBoxes(world.tree()));
      return std::cout.flush() ? 0 : 1;
    }
    swarm::tools::printSummary(std::cout, input, world);
    if (info) swarm::tools::printDetails(std::cout, spec ? &*spec : nullptr, world);
    if (!boxes_path.empty()) {
      const swarm::tools::BoxSet set = swarm::tools::occupiedBoxes(world.tree());
      std::ofstream out(boxes_path);
      swarm::tools::writeBoxesJson(out, input, set);
      if (!out.flush()) throw std::runtime_error(boxes_path + ": cannot write the boxes");
      std::cout << "boxes       " << boxes_path << " (" << set.boxes.size() << " boxes for " << set.leaves
                << " leaves)\n";
    }
    if (!save_path.empty()) {
      world.saveBt(save_path);
      std::cout << "saved       " << save_path << " (" << std::filesystem::file_size(save_path) << " bytes)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "swarm-world: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return do_main(argc, argv); }
