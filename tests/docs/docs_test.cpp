// The documentation cannot drift from the code: every fenced block marked `sh runnable` in README.md and docs/*.md
// runs as written (from a folder laid out as the repository, with ../shared beside it) and must succeed; every
// block marked `text help=COMMAND` is exactly what `COMMAND --help` prints; every link to a page or a heading of
// the documentation leads somewhere.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "support/process.h"
#include "support/test_data.h"

namespace swoop {
namespace {

namespace fs = std::filesystem;

struct Block {
  std::string page;  // relative to the repository
  int line = 0;      // of the opening fence
  std::string info, text;
};

// How ctest names a block's test: its page and line.
void PrintTo(const Block& b, std::ostream* os) { *os << b.page << ":" << b.line; }

std::vector<std::string> pages() {
  std::vector<std::string> out{"README.md"};
  for (const auto& e : fs::directory_iterator(fs::path(SWOOP_SOURCE_DIR) / "docs")) {
    if (e.path().extension() == ".md") out.push_back("docs/" + e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Block> fenced_blocks() {
  std::vector<Block> out;
  for (const std::string& page : pages()) {
    std::ifstream in(fs::path(SWOOP_SOURCE_DIR) / page);
    std::string line;
    std::optional<Block> open;
    for (int n = 1; std::getline(in, line); ++n) {
      if (!line.starts_with("```")) {
        if (open) open->text += line + "\n";
      } else if (open) {
        out.push_back(*open);
        open.reset();
      } else {
        open = Block{page, n, line.substr(3), ""};
      }
    }
  }
  return out;
}

std::vector<Block> blocks_marked(const std::string& prefix) {
  std::vector<Block> out;
  for (const Block& b : fenced_blocks()) {
    if (b.info.starts_with(prefix)) out.push_back(b);
  }
  return out;
}

std::string name_of(const ::testing::TestParamInfo<Block>& info) {
  std::string name = info.param.page + "_" + std::to_string(info.param.line);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// A folder laid out as the repository (each entry a link to the real one, build/ to this build), with ../shared
// beside it when there is one: the blocks read and write relative paths as a user at the repository's root would.
fs::path repository_mirror(const std::string& name) {
  const fs::path root = test::temp_dir(name);
  fs::remove_all(root);
  const fs::path repo = root / "repo";
  fs::create_directories(repo);
  for (const auto& e : fs::directory_iterator(SWOOP_SOURCE_DIR)) {
    const std::string entry = e.path().filename().string();
    if (entry == ".git" || entry == "build") continue;
    fs::create_directory_symlink(e.path(), repo / entry);
  }
  fs::create_directory_symlink(SWOOP_BUILD_DIR, repo / "build");
  const fs::path shared = fs::path(test::data_dir()).parent_path();
  if (fs::is_directory(shared)) fs::create_directory_symlink(shared, root / "shared");
  return repo;
}

class RunnableBlock : public ::testing::TestWithParam<Block> {};

TEST_P(RunnableBlock, RunsAsWrittenAndSucceeds) {
  const Block& b = GetParam();
  for (const char* needs : {"../shared/data", "../shared/models"}) {
    const fs::path path = fs::path(SWOOP_SOURCE_DIR) / needs;
    if (b.text.find(needs) != std::string::npos && !fs::is_directory(path)) {
      GTEST_SKIP() << b.page << ":" << b.line << " needs " << path.string() << ", which is absent";
    }
  }
  const fs::path repo = repository_mirror("docs_block_" + std::to_string(b.line));
  const fs::path script = repo.parent_path() / "block.sh";
  std::ofstream(script) << "set -euo pipefail\ncd " << repo << "\n" << b.text;
  test::Process run("/bin/bash", {script.string()}, repo.parent_path() / "block.log");
  const int status = run.wait(300);
  EXPECT_EQ(status, 0) << b.page << ":" << b.line << " failed (" << status << "):\n" << b.text << "\n" << run.log();
}

INSTANTIATE_TEST_SUITE_P(Docs, RunnableBlock, ::testing::ValuesIn(blocks_marked("sh runnable")), name_of);

std::string without_trailing_spaces(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    line.erase(line.find_last_not_of(" \t") + 1);
    out += line + "\n";
  }
  out.erase(out.find_last_not_of('\n') + 1);
  return out;
}

class QuotedHelp : public ::testing::TestWithParam<Block> {};

TEST_P(QuotedHelp, IsWhatTheCommandPrints) {
  const Block& b = GetParam();
  const std::string command = b.info.substr(std::string("text help=").size());
  const fs::path dir = test::temp_dir("docs_help_" + std::to_string(b.line));
  const fs::path script = dir / "help.sh";
  // Run as a user would, by name, so that the usage line says "swoop ...".
  std::ofstream(script) << "PATH=" << SWOOP_BUILD_DIR << "/src:$PATH\n" << command << " --help\n";
  test::Process run("/bin/bash", {script.string()}, dir / "help.txt");
  ASSERT_EQ(run.wait(60), 0) << run.log();
  EXPECT_EQ(without_trailing_spaces(b.text), without_trailing_spaces(run.log()))
      << b.page << ":" << b.line << " quotes `" << command << " --help` as it no longer is";
}

INSTANTIATE_TEST_SUITE_P(Docs, QuotedHelp, ::testing::ValuesIn(blocks_marked("text help=")), name_of);

// GitHub's anchor of a heading: lower case, spaces to hyphens, other punctuation dropped.
std::string anchor_of(const std::string& heading) {
  std::string out;
  for (char c : heading) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') out += static_cast<char>(std::tolower(c));
    if (c == ' ') out += '-';
  }
  return out;
}

std::set<std::string> anchors_of(const fs::path& page) {
  std::set<std::string> out;
  std::ifstream in(page);
  bool fenced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("```")) fenced = !fenced;
    if (!fenced && line.starts_with("#")) out.insert(anchor_of(line.substr(line.find_first_not_of("# "))));
  }
  return out;
}

TEST(DocsLinks, EveryLinkToAPageOrHeadingLeadsSomewhere) {
  const std::regex link(R"(\]\(([^)#]*\.md)?(#[^)]*)?\))");
  std::size_t checked = 0;
  for (const std::string& page : pages()) {
    const fs::path here = fs::path(SWOOP_SOURCE_DIR) / page;
    const std::string text = test::read_text(here);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
      const std::string file = (*it)[1], anchor = (*it)[2];
      if (file.empty() && anchor.empty()) continue;  // a link outside the documentation
      const fs::path target = file.empty() ? here : here.parent_path() / file;
      ++checked;
      ASSERT_TRUE(fs::exists(target)) << page << " links to " << file << ", which is not there";
      if (!anchor.empty()) {
        EXPECT_TRUE(anchors_of(target).count(anchor.substr(1))) << page << " links to " << file << anchor;
      }
    }
  }
  EXPECT_GE(checked, 11u) << "the README's table reaches every page";
  for (const std::string& page : pages()) {
    if (page == "README.md") continue;
    EXPECT_NE(test::read_text(fs::path(SWOOP_SOURCE_DIR) / "README.md").find("](" + page + ")"), std::string::npos)
        << page << " is not reachable from the README";
  }
}

TEST(DocsLinks, TheReadmeFitsTheFirstScreens) {
  const std::string readme = test::read_text(fs::path(SWOOP_SOURCE_DIR) / "README.md");
  EXPECT_LE(std::count(readme.begin(), readme.end(), '\n'), 200);
}

}  // namespace
}  // namespace swoop
