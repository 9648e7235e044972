// The layer rule of docs/architecture.md, checked: every library may include only the
// folders of layers below its own (and its own folder). The table is read from the doc
// itself, so the doc and the check cannot drift apart: a row is
//   | 2 | `learner/` | `skyroute_learner` | ... |
// and a file belongs to the row of the longest folder that holds it (so `learner/node/`
// is a library of its own above `learner/`).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

namespace {

struct Layer {
  int level;
  std::string folder;  // "learner/node/"
};

std::string fileText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<Layer> layerTable(const std::string& doc) {
  std::vector<Layer> layers;
  const std::regex row(R"(^\|\s*(\d+)\s*\|\s*`([a-z_/]+/)`\s*\|)");
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) layers.push_back({std::stoi(m[1]), m[2]});
  }
  return layers;
}

// The row owning `path` (relative, with '/'), or nullptr.
const Layer* ownerOf(const std::vector<Layer>& layers, const std::string& path) {
  const Layer* best = nullptr;
  for (const Layer& l : layers) {
    if (path.rfind(l.folder, 0) == 0 && (!best || l.folder.size() > best->folder.size())) best = &l;
  }
  return best;
}

// One line per include that goes up or sideways, and per source folder the table lacks.
std::vector<std::string> layerViolations(const fs::path& root, const std::vector<Layer>& layers) {
  std::vector<std::string> problems;
  const std::regex include(R"(^\s*#\s*include\s*"([^"]+)\")");
  std::vector<fs::path> files;
  for (const Layer& l : layers) {
    if (!fs::is_directory(root / l.folder))
      problems.push_back(l.folder + " is in the table but not in the tree");
  }
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == "build" || name == "tests" || name == "bench" ||
                               name == "node_modules" || name[0] == '.')) {
      it.disable_recursion_pending();
      continue;
    }
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file() && (ext == ".h" || ext == ".cc")) files.push_back(it->path());
  }
  for (const fs::path& file : files) {
    const std::string relative = fs::relative(file, root).generic_string();
    const Layer* own = ownerOf(layers, relative);
    if (!own) {
      problems.push_back(relative + ": its folder is not in the layer table");
      continue;
    }
    std::istringstream lines(fileText(file));
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      const Layer* used = ownerOf(layers, m[1]);
      if (!used || used == own || used->level < own->level) continue;
      problems.push_back(relative + ":" + std::to_string(number) + " includes " + m[1].str() +
                         ": " + own->folder + " (layer " + std::to_string(own->level) +
                         ") may use only lower layers, not " + used->folder + " (layer " +
                         std::to_string(used->level) + ")");
    }
  }
  return problems;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

}  // namespace

TEST(Layers, EveryIncludeOfTheTreeGoesDownTheTableOfTheArchitectureDoc) {
  const fs::path root = SKYROUTE_SOURCE_DIR;
  const std::vector<Layer> layers = layerTable(fileText(root / "docs" / "architecture.md"));
  ASSERT_GE(layers.size(), 10u) << "no layer table in docs/architecture.md";
  const auto problems = layerViolations(root, layers);
  EXPECT_THAT(problems, IsEmpty()) << joined(problems);
}

TEST(Layers, AnUpwardOrSidewaysIncludeAndAnUnlistedFolderAreCaught) {
  const fs::path root = fs::temp_directory_path() / "skyroute_layers_test";
  fs::remove_all(root);
  for (const char* dir : {"low", "mid", "mid/node", "side", "stray"})
    fs::create_directories(root / dir);
  const auto write = [&](const char* path, const char* text) {
    std::ofstream(root / path) << text;
  };
  write("low/a.h", "#pragma once\n#include \"low/b.h\"\n");
  write("low/b.h", "#pragma once\n#include <vector>\n");
  write("mid/c.h", "#pragma once\n#include \"low/a.h\"\n#include \"mid/node/d.h\"\n");
  write("mid/node/d.h", "#pragma once\n#include \"mid/c.h\"\n#include \"low/b.h\"\n");
  write("side/e.cc", "#include \"mid/c.h\"\n");
  write("stray/f.cc", "int f();\n");
  const std::vector<Layer> layers = layerTable(
      "| 0 | `low/` | `a` | x |\n| 1 | `mid/` | `b` | x |\n| 2 | `mid/node/` | `c` | x |\n"
      "| 1 | `side/` | `d` | x |\n");
  const auto problems = layerViolations(root, layers);
  ASSERT_EQ(problems.size(), 3u) << joined(problems);
  EXPECT_THAT(joined(problems),
              HasSubstr("mid/c.h:3 includes mid/node/d.h: mid/ (layer 1) may use only lower "
                        "layers, not mid/node/ (layer 2)"));
  EXPECT_THAT(joined(problems), HasSubstr("side/e.cc:1 includes mid/c.h: side/ (layer 1)"));
  EXPECT_THAT(joined(problems), HasSubstr("stray/f.cc: its folder is not in the layer table"));
  fs::remove_all(root);
}
