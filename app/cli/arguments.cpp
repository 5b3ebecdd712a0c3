#include "app/cli/arguments.h"

#include <charconv>
#include <sstream>

namespace fm::cli {

std::string CommandSpec::usage() const {
  std::ostringstream out;
  out << "usage: frontmesh-cli " << name;
  if (!positionals.empty()) out << " " << positionals;
  if (!options.empty()) out << " [options]";
  out << "\n\n" << summary << "\n";
  if (!options.empty()) {
    out << "\noptions:\n";
    for (const OptionSpec& o : options) {
      std::string left = "  " + (o.shortName.empty() ? "" : o.shortName + ", ") + o.name;
      if (!o.valueName.empty()) left += " " + o.valueName;
      out << left;
      out << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << o.help << "\n";
    }
  }
  out << "  --help                    show this help\n";
  if (!details.empty()) out << "\n" << details << "\n";
  return out.str();
}

Arguments::Arguments(const CommandSpec& spec, const std::vector<std::string>& args) {
  auto findOption = [&](const std::string& word) -> const OptionSpec* {
    for (const OptionSpec& o : spec.options)
      if (o.name == word || (!o.shortName.empty() && o.shortName == word)) return &o;
    return nullptr;
  };
  for (size_t i = 0; i < args.size(); ++i) {
    std::string word = args[i];
    if (word == "--help" || word == "-h") {
      help_ = true;
      return;
    }
    if (word.size() > 1 && word[0] == '-' &&
        !(word.size() > 1 && (isdigit(word[1]) || word[1] == '.'))) {
      std::string inlineValue;
      bool hasInline = false;
      if (auto eq = word.find('='); eq != std::string::npos && word.rfind("--", 0) == 0) {
        inlineValue = word.substr(eq + 1);
        word = word.substr(0, eq);
        hasInline = true;
      }
      const OptionSpec* option = findOption(word);
      if (!option) throw UsageError("unknown option '" + word + "' for '" + spec.name + "'");
      if (option->valueName.empty()) {
        if (hasInline) throw UsageError("option " + option->name + " takes no value");
        values_[option->name] = "";
      } else if (hasInline) {
        values_[option->name] = inlineValue;
      } else {
        if (i + 1 >= args.size())
          throw UsageError("option " + option->name + " needs a value (" + option->valueName + ")");
        values_[option->name] = args[++i];
      }
      continue;
    }
    positionals_.push_back(word);
  }
  const int count = static_cast<int>(positionals_.size());
  if (count < spec.minPositionals)
    throw UsageError("'" + spec.name + "' needs " + spec.positionals);
  if (count > spec.maxPositionals)
    throw UsageError("unexpected argument '" +
                     positionals_[static_cast<size_t>(spec.maxPositionals)] + "' for '" +
                     spec.name + "'");
}

std::string Arguments::value(const std::string& option, const std::string& fallback) const {
  auto it = values_.find(option);
  return it == values_.end() ? fallback : it->second;
}

double Arguments::number(const std::string& option, double fallback) const {
  auto it = values_.find(option);
  if (it == values_.end()) return fallback;
  const std::string& text = it->second;
  double v = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size())
    throw UsageError("option " + option + " expects a number, got '" + text + "'");
  return v;
}

int Arguments::integer(const std::string& option, int fallback) const {
  auto it = values_.find(option);
  if (it == values_.end()) return fallback;
  const std::string& text = it->second;
  int v = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size())
    throw UsageError("option " + option + " expects an integer, got '" + text + "'");
  return v;
}

}  // namespace fm::cli
