#include "bash_completion.h"

#include <sstream>
#include <vector>

namespace lidar_slam::cli {
namespace {

/// --long and -s names of a named option ("" for a positional).
std::string option_words(const CLI::Option& option) {
  std::string words;
  for (const std::string& n : option.get_lnames()) words += (words.empty() ? "--" : " --") + n;
  for (const std::string& n : option.get_snames()) words += (words.empty() ? "-" : " -") + n;
  return words;
}

/// The {a,b,c} an IsMember check puts in the option's type name, as "a b c"; "" when none.
std::string choices(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  const auto open = type.find('{');
  const auto close = type.find('}', open);
  if (open == std::string::npos || close == std::string::npos) return "";
  std::string list = type.substr(open + 1, close - open - 1);
  for (char& c : list) {
    if (c == ',') c = ' ';
  }
  return list;
}

bool is_number(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  return type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0;
}

/// The `case "$prev"` arm completing the value of an option that takes one.
void value_arm(std::ostream& out, const CLI::Option& option) {
  const std::string names = option_words(option);
  if (names.empty() || option.get_items_expected_max() == 0) return;  // positional or flag
  std::string pattern = names;
  for (char& c : pattern) {
    if (c == ' ') c = '|';
  }
  const std::string set = choices(option);
  out << "        " << pattern << ") ";
  if (!set.empty()) {
    out << "COMPREPLY=($(compgen -W \"" << set << "\" -- \"$cur\")); return;;\n";
  } else if (is_number(option)) {
    out << "COMPREPLY=(); return;;\n";  // a number: nothing to offer
  } else {
    out << "compopt -o filenames; COMPREPLY=($(compgen -f -- \"$cur\")); return;;\n";
  }
}

void subcommand_arm(std::ostream& out, const CLI::App& sub) {
  std::string words;
  bool positional = false;
  for (const CLI::Option* option : sub.get_options()) {
    const std::string names = option_words(*option);
    if (names.empty()) positional = true;
    if (!names.empty()) words += (words.empty() ? "" : " ") + names;
  }
  out << "    " << sub.get_name() << ")\n      case \"$prev\" in\n";
  for (const CLI::Option* option : sub.get_options()) value_arm(out, *option);
  out << "      esac\n";
  if (positional) {
    out << "      if [[ \"$cur\" != -* ]]; then compopt -o filenames; "
           "COMPREPLY=($(compgen -f -- \"$cur\")); return; fi\n";
  }
  out << "      COMPREPLY=($(compgen -W \"" << words << "\" -- \"$cur\"));;\n";
}

}  // namespace

std::string bash_completion_script(const CLI::App& app) {
  std::ostringstream out;
  std::string top;
  for (const CLI::App* sub : app.get_subcommands({}))
    top += (top.empty() ? "" : " ") + sub->get_name();
  for (const CLI::Option* option : app.get_options()) top += " " + option_words(*option);
  out << "# bash completion for lidar_slam, written by `lidar_slam completion` from the\n"
         "# program's own option definitions.\n"
         "_lidar_slam() {\n"
         "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
         "  local sub=\"\" i\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    case \"${COMP_WORDS[i]}\" in -*) ;; *) sub=\"${COMP_WORDS[i]}\"; break;; esac\n"
         "  done\n"
         "  case \"$sub\" in\n"
         "    \"\") COMPREPLY=($(compgen -W \""
      << top << "\" -- \"$cur\"));;\n";
  for (const CLI::App* sub : app.get_subcommands({})) subcommand_arm(out, *sub);
  out << "  esac\n}\ncomplete -F _lidar_slam lidar_slam\n";
  return out.str();
}

}  // namespace lidar_slam::cli
