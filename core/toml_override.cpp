#include "core/toml_override.hpp"

#include <sstream>
#include <vector>

#include "core/input_error.hpp"

namespace seaflood::core {

void apply_override(toml::value& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", 0, assignment, "expected key=value, e.g. time.end=5");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  std::vector<std::string> path;
  std::stringstream ks(key);
  for (std::string part; std::getline(ks, part, '.');) {
    if (part.empty()) throw InputError("--set", 0, key, "empty part in the key path");
    path.push_back(part);
  }
  // Every value and table this makes is parsed under the source name "--set KEY", so that an
  // error about it (TomlTable::reject_unknown_keys) names the option, not a line of the file.
  const std::string source = "--set " + key;
  auto parse_literal = [&](const std::string& literal) {
    std::istringstream in("v = " + literal);
    return toml::find(toml::parse(in, source), "v");
  };
  toml::value value;
  try {
    value = parse_literal(text);
  } catch (const std::exception&) {
    // Not a TOML literal: a bare string, quoted as a TOML basic string.
    std::string quoted = "\"";
    for (const char ch : text) {
      if (ch == '"' || ch == '\\') quoted += '\\';
      quoted += ch;
    }
    try {
      value = parse_literal(quoted + "\"");
    } catch (const std::exception&) {
      value = toml::value(text);  // (a control character: no source name)
    }
  }
  toml::value* node = &root;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!node->is_table()) throw InputError("--set", 0, key, "'" + path[i] + "' is not a table");
    auto& table = node->as_table();
    if (table.count(path[i]) == 0) table[path[i]] = parse_literal("{}");
    node = &table[path[i]];
  }
  if (!node->is_table()) throw InputError("--set", 0, key, "the parent of the key is not a table");
  node->as_table()[path.back()] = value;
}

}  // namespace seaflood::core
