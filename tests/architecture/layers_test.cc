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
  std::string folder;   // "learner/node/"
  std::string library;  // "skyroute_learner_node"
};

std::string fileText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<Layer> layerTable(const std::string& doc) {
  std::vector<Layer> layers;
  const std::regex row(R"(^\|\s*(\d+)\s*\|\s*`([a-z_/]+/)`\s*\|\s*`([a-z_]+)`\s*\|)");
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) layers.push_back({std::stoi(m[1]), m[2], m[3]});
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
    // Build trees (build/, build-sanitize-*/, any with a CMakeCache.txt) hold generated code;
    // tests/, bench/ and fuzz/ are harnesses that may use every layer.
    if (it->is_directory() &&
        (name.rfind("build", 0) == 0 || name == "tests" || name == "bench" || name == "fuzz" ||
         name == "node_modules" || name[0] == '.' || fs::exists(it->path() / "CMakeCache.txt"))) {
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

// The same rule for what each folder's CMakeLists.txt links: a skyroute_* library of a
// higher or equal layer (other than its own) is a problem.
std::vector<std::string> linkViolations(const fs::path& root, const std::vector<Layer>& layers) {
  std::map<std::string, const Layer*> by_library;
  for (const Layer& l : layers) by_library[l.library] = &l;
  std::vector<std::string> problems;
  const std::regex links(R"(target_link_libraries\(\s*(\w+)([^)]*)\))");
  const std::regex library(R"(\bskyroute_\w+)");
  for (const Layer& own : layers) {
    const std::string text = fileText(root / own.folder / "CMakeLists.txt");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), links);
         it != std::sregex_iterator(); ++it) {
      const auto target = by_library.find((*it)[1]);
      if (target == by_library.end() || target->second != &own) continue;  // an executable
      const std::string used_text = (*it)[2];
      for (auto u = std::sregex_iterator(used_text.begin(), used_text.end(), library);
           u != std::sregex_iterator(); ++u) {
        const auto used = by_library.find(u->str());
        if (used == by_library.end() || used->second == &own || used->second->level < own.level)
          continue;
        problems.push_back(own.library + " links " + u->str() + ": layer " +
                           std::to_string(own.level) + " may link only lower layers, not " +
                           std::to_string(used->second->level));
      }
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
  const auto links = linkViolations(root, layers);
  EXPECT_THAT(links, IsEmpty()) << joined(links);
}

TEST(Layers, AnUpwardOrSidewaysIncludeOrLinkAndAnUnlistedFolderAreCaught) {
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
      "| 0 | `low/` | `skyroute_a` | x |\n| 1 | `mid/` | `skyroute_b` | x |\n"
      "| 2 | `mid/node/` | `skyroute_c` | x |\n| 1 | `side/` | `skyroute_d` | x |\n");
  const auto problems = layerViolations(root, layers);
  ASSERT_EQ(problems.size(), 3u) << joined(problems);
  EXPECT_THAT(joined(problems),
              HasSubstr("mid/c.h:3 includes mid/node/d.h: mid/ (layer 1) may use only lower "
                        "layers, not mid/node/ (layer 2)"));
  EXPECT_THAT(joined(problems), HasSubstr("side/e.cc:1 includes mid/c.h: side/ (layer 1)"));
  EXPECT_THAT(joined(problems), HasSubstr("stray/f.cc: its folder is not in the layer table"));
  write("low/CMakeLists.txt",
        "add_library(skyroute_a a.cc)\n"
        "target_link_libraries(skyroute_a PUBLIC skyroute_b)\n");
  write("mid/CMakeLists.txt",
        "target_link_libraries(skyroute_b PRIVATE skyroute_a yaml-cpp)\n"
        "add_executable(tool t.cc)\ntarget_link_libraries(tool skyroute_c)\n");
  const auto links = linkViolations(root, layers);
  ASSERT_EQ(links.size(), 1u) << joined(links);
  EXPECT_EQ(links[0], "skyroute_a links skyroute_b: layer 0 may link only lower layers, not 1");
  fs::remove_all(root);
}
