#include "unknown_words.h"

#include <cctype>
#include <string>
#include <vector>

#include "lidar_slam/common/error.h"
#include "lidar_slam/common/nearest_word.h"

namespace lidar_slam::cli {
namespace {

std::string suggestion(const std::string& word, const std::vector<std::string>& valid) {
  const std::string near = nearest_word(word, valid);
  if (!near.empty()) return " (did you mean " + near + "?)";
  std::string all;
  for (const std::string& v : valid) all += (all.empty() ? "" : ", ") + v;
  return " (valid: " + all + ")";
}

std::vector<std::string> option_words(const CLI::App& sub) {
  std::vector<std::string> words;
  for (const CLI::Option* opt : sub.get_options()) {
    for (const std::string& n : opt->get_lnames()) words.push_back("--" + n);
    for (const std::string& n : opt->get_snames()) words.push_back("-" + n);
  }
  return words;
}

// A value such as "-0.5" (--clock-offset -0.5) is not an option.
bool looks_like_option(const std::string& word) {
  if (word.size() < 2 || word[0] != '-') return false;
  const unsigned char next = static_cast<unsigned char>(word[1]);
  return !std::isdigit(next) && next != '.';
}

void check_options(const CLI::App& sub, int first, int argc, const char* const* argv) {
  const std::vector<std::string> valid = option_words(sub);
  for (int i = first; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--") return;
    if (!looks_like_option(word)) continue;
    word = word.substr(0, word.find('='));
    bool known = false;
    for (const std::string& v : valid) known = known || v == word;
    if (!known) {
      throw_usage_error(sub.get_name() + ": unknown option '" + word + "'" +
                        suggestion(word, valid));
    }
  }
}

}  // namespace

void reject_unknown_words(const CLI::App& app, int argc, const char* const* argv) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (looks_like_option(word)) continue;  // --help, --version: CLI11 answers those
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == word) return check_options(*sub, i + 1, argc, argv);
    }
    throw_usage_error("unknown subcommand '" + word + "'" + suggestion(word, names));
  }
}

}  // namespace lidar_slam::cli
