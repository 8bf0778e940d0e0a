// The layers of odolab (README "Layout"), checked on the sources themselves: every #include of
// every file goes to its own layer or one below it, and the include graph has no cycle.
//
//   base (mapper/base)  <-  sim, mapper  <-  tools/lab  <-  tools/render, tools/bench  <- tools/cli
//   <- tools/python (the Python module); tools/ros (ROS 1 bags) sits on tools/lab, under tools/cli
//
// sim/ and mapper/ never include each other. Tests may include what the layer they test may,
// plus the tests' own helpers.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = ODOLAB_TEST_SOURCE_DIR;

// The layer of a path from the repository root; "" for files outside the layers.
std::string LayerOf(const std::string& path) {
  const std::pair<const char*, const char*> prefixes[] = {
      {"mapper/base/", "base"},
      {"sim/", "sim"},
      {"mapper/", "mapper"},
      {"tools/lab/", "lab"},
      {"tools/render/", "render"},
      {"tools/bench/", "bench"},
      {"tools/ros/", "ros"},
      {"tools/cli/", "cli"},
      {"tools/python/", "python"},
      {"tests/mapper/base/", "base"},
      {"tests/sim/", "sim"},
      {"tests/mapper/", "mapper"},
      {"tests/tools/lab/", "lab"},
      {"tests/tools/render/", "render"},
      {"tests/tools/cli/", "cli"},
      {"tests/bench/", "cli"},
      // The fuzz targets of the CLI's own inputs link the CLI; the rest, the lab's.
      {"tests/fuzz/cli_flags_fuzzer", "cli"},
      {"tests/fuzz/sweep_parts_fuzzer", "cli"},
      {"tests/fuzz/replay_fuzzer", "cli"},
      {"tests/fuzz/json_writers_fuzzer", "cli"},
      {"tests/fuzz/", "lab"},
  };
  for (const auto& [prefix, layer] : prefixes) {
    if (path.rfind(prefix, 0) == 0) return layer;
  }
  return "";
}

// What each layer may include (itself included).
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"base", {"base"}},
    {"sim", {"base", "sim"}},
    {"mapper", {"base", "mapper"}},
    {"lab", {"base", "sim", "mapper", "lab"}},
    {"render", {"base", "sim", "mapper", "lab", "render"}},
    {"bench", {"base", "sim", "mapper", "lab", "bench"}},
    {"ros", {"base", "sim", "mapper", "lab", "ros"}},
    {"cli", {"base", "sim", "mapper", "lab", "render", "bench", "ros", "cli"}},
    {"python", {"base", "sim", "mapper", "lab", "render", "bench", "ros", "cli", "python"}},
};

struct Source {
  std::string path;                   // from the root
  std::vector<std::string> includes;  // the quoted ones, from the root
};

std::vector<Source> Sources() {
  std::vector<Source> sources;
  for (const char* top : {"mapper", "sim", "tools", "tests"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / top)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
      Source source{fs::relative(entry.path(), kRoot).generic_string(), {}};
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);) {
        const std::string directive = "#include \"";
        if (line.rfind(directive, 0) != 0) continue;
        const std::size_t end = line.find('"', directive.size());
        source.includes.push_back(line.substr(directive.size(), end - directive.size()));
      }
      sources.push_back(std::move(source));
    }
  }
  return sources;
}

TEST(LayersTest, TheSourcesAreWhereTheLayersSay) {
  const std::vector<Source> sources = Sources();
  ASSERT_GT(sources.size(), 150u);  // the walk found the tree
  int checked = 0;
  for (const Source& s : sources) {
    const std::string layer = LayerOf(s.path);
    if (layer.empty()) continue;
    for (const std::string& include : s.includes) {
      if (include.rfind("tests/", 0) == 0) {
        EXPECT_EQ(s.path.rfind("tests/", 0), 0u)
            << s.path << " includes the test helper " << include;
        continue;
      }
      const std::string target = LayerOf(include);
      ASSERT_FALSE(target.empty()) << s.path << " includes " << include << ", in no layer";
      EXPECT_TRUE(kAllowed.at(layer).count(target))
          << s.path << " (" << layer << ") includes " << include << " (" << target << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(LayersTest, TheIncludeGraphHasNoCycle) {
  std::map<std::string, std::vector<std::string>> graph;
  for (const Source& s : Sources()) graph[s.path] = s.includes;
  std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done
  std::vector<std::string> path;
  std::function<void(const std::string&)> visit = [&](const std::string& file) {
    state[file] = 1;
    path.push_back(file);
    for (const std::string& next : graph[file]) {
      if (state[next] == 1) {
        std::string cycle;
        for (auto it = std::find(path.begin(), path.end(), next); it != path.end(); ++it) {
          cycle += *it + " -> ";
        }
        ADD_FAILURE() << "include cycle: " << cycle << next;
      } else if (state[next] == 0 && graph.count(next)) {
        visit(next);
      }
    }
    path.pop_back();
    state[file] = 2;
  };
  for (const auto& [file, includes] : graph) {
    if (state[file] == 0) visit(file);
  }
}

// The checker itself: a lower layer including a higher one is caught.
TEST(LayersTest, TheRulesCatchAnUpwardInclude) {
  EXPECT_EQ(LayerOf("sim/simulator.h"), "sim");
  EXPECT_EQ(LayerOf("mapper/base/pose2.h"), "base");
  EXPECT_EQ(LayerOf("mapper/odometry.h"), "mapper");
  EXPECT_FALSE(kAllowed.at("sim").count(LayerOf("mapper/odometry.h")));
  EXPECT_FALSE(kAllowed.at("mapper").count(LayerOf("sim/simulator.h")));
  EXPECT_FALSE(kAllowed.at("lab").count(LayerOf("tools/render/top_down.h")));
  EXPECT_FALSE(kAllowed.at("render").count(LayerOf("tools/cli/demo.h")));
  EXPECT_TRUE(kAllowed.at("cli").count(LayerOf("tools/render/top_down.h")));
}

}  // namespace
