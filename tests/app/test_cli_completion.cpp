// The bash completion script: written by the binary from its own option definitions and
// installed with it. Checked against what --help lists (every subcommand, every option) and by
// running the completion function in bash.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const std::string kBinary = LIDAR_SLAM_BINARY;

std::string output_of(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  pclose(pipe);
  return out;
}

/// The first word of each line of a --help section ("Subcommands:", "Options:"), split at
/// commas ("-h,--help"); lines of descriptions (not starting with a name) are skipped.
std::vector<std::string> listed(const std::string& help, const std::string& title) {
  std::vector<std::string> words;
  std::istringstream in(help);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ' ') {
      inside = line.rfind(title, 0) == 0;
      continue;
    }
    const auto start = line.find_first_not_of(' ');
    if (!inside || start == std::string::npos || start > 2) continue;
    std::istringstream names(line.substr(start, line.find(' ', start) - start));
    for (std::string w; std::getline(names, w, ',');) words.push_back(w);
  }
  return words;
}

/// The words the script offers after `sub` (its arm's last compgen -W list), space-padded.
std::string offered(const std::string& script, const std::string& sub) {
  const auto arm = script.find("\n    " + sub + ")\n");
  if (arm == std::string::npos) return "";
  const std::string marker = "compgen -W \"";
  const auto end = script.find("));;\n", arm);
  const auto begin = script.rfind(marker, end) + marker.size();
  if (begin < arm + marker.size()) return "";
  return " " + script.substr(begin, script.find('"', begin) - begin) + " ";
}

/// COMPREPLY of the script's function for the command line `words` (a bash array body; the
/// last word is the one being completed).
std::string complete(const std::string& script, const std::string& words) {
  const fs::path file = fs::path(::testing::TempDir()) / "lidar_slam_completion_test.bash";
  std::ofstream(file) << script << "COMP_WORDS=(" << words << ")\n"
                      << "COMP_CWORD=$((${#COMP_WORDS[@]} - 1))\n_lidar_slam\n"
                      << "echo \"${COMPREPLY[*]}\"\n";
  return output_of("bash " + file.string());
}

TEST(BashCompletion, EverySubcommandAndEveryOptionOfItsHelpIsInTheScript) {
  const std::string script = output_of(kBinary + " completion");
  ASSERT_NE(script.find("complete -F _lidar_slam lidar_slam"), std::string::npos) << script;
  const std::vector<std::string> subs = listed(output_of(kBinary + " --help"), "Subcommands:");
  ASSERT_GE(subs.size(), 10u);  // run eval compare ground simulate info study* completion
  for (const std::string& sub : subs) {
    const std::string words = offered(script, sub);
    ASSERT_FALSE(words.empty()) << "no arm for " << sub;
    const std::vector<std::string> options =
        listed(output_of(kBinary + " " + sub + " --help"), "Options:");
    EXPECT_FALSE(options.empty()) << sub;
    for (const std::string& option : options) {
      EXPECT_NE(words.find(" " + option + " "), std::string::npos) << sub << " " << option;
    }
  }
}

TEST(BashCompletion, TheBuiltScriptIsTheBinarysOwnAndCompletesNamesAndChoices) {
  const std::string script = output_of(kBinary + " completion");
  std::ifstream in(fs::path(kBinary).parent_path() / "lidar_slam.bash");
  const std::string built{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(built, script);  // what `cmake --install` installs
  EXPECT_EQ(complete(script, "lidar_slam co"), "compare completion\n");
  EXPECT_EQ(complete(script, "lidar_slam run --gro"), "--ground\n");
  EXPECT_EQ(complete(script, "lidar_slam run --ground r"), "refined\n");
  EXPECT_EQ(complete(script, "lidar_slam eval --align s"), "start-attitude se3 sim3\n");
  EXPECT_EQ(complete(script, "lidar_slam simulate --format ''"), "bin pcd\n");
}

}  // namespace
