#include "core/toml_reader.hpp"

#include <cmath>
#include <fstream>

#include "core/input_error.hpp"

namespace seaflood::core {

toml::value parse_toml_file(const std::filesystem::path& path) {
  std::ifstream probe(path);
  if (!probe) throw InputError(path.string(), 0, "", "cannot open file");
  try {
    return toml::parse(path.string());
  } catch (const toml::syntax_error& e) {
    const int line = static_cast<int>(e.location().line());
    std::string what = e.what();
    // toml11's message already has the location drawn; keep only its first line.
    const auto nl = what.find('\n');
    throw InputError(path.string(), line, "", "TOML syntax error: " + what.substr(0, nl));
  }
}

TomlTable::TomlTable(const toml::value& table, std::string file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!table.is_table()) {
    throw InputError(file_, static_cast<int>(table.location().line()), prefix_, "expected a table");
  }
}

std::string TomlTable::full_key(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

bool TomlTable::has(const std::string& key) const {
  const auto& t = table_->as_table();
  if (t.count(key) == 0) return false;
  read_.insert(key);
  return true;
}

int TomlTable::line_of(const std::string& key) const {
  const auto& t = table_->as_table();
  const auto it = t.find(key);
  if (it == t.end()) return static_cast<int>(table_->location().line());
  return static_cast<int>(it->second.location().line());
}

void TomlTable::fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, line_of(key), full_key(key), message);
}

const toml::value& TomlTable::at(const std::string& key) const {
  const auto& t = table_->as_table();
  const auto it = t.find(key);
  if (it == t.end()) {
    throw InputError(file_, static_cast<int>(table_->location().line()), full_key(key),
                     "required key is missing");
  }
  read_.insert(key);
  return it->second;
}

double TomlTable::number(const std::string& key) const {
  const auto& v = at(key);
  double x = 0.0;
  if (v.is_floating()) {
    x = v.as_floating();
  } else if (v.is_integer()) {
    x = static_cast<double>(v.as_integer());
  } else {
    fail(key, "expected a number");
  }
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double TomlTable::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

std::optional<double> TomlTable::optional_number(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

double TomlTable::positive(const std::string& key) const {
  const double x = number(key);
  if (!(x > 0.0)) fail(key, "must be positive (got " + std::to_string(x) + ")");
  return x;
}

double TomlTable::positive_or(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}

long TomlTable::integer(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_integer()) fail(key, "expected an integer");
  return static_cast<long>(v.as_integer());
}

long TomlTable::integer_or(const std::string& key, long fallback) const {
  return has(key) ? integer(key) : fallback;
}

std::string TomlTable::string(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, "expected a string");
  return v.as_string().str;
}

std::string TomlTable::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool TomlTable::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, "expected true or false");
  return v.as_boolean();
}

std::vector<double> TomlTable::numbers(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) fail(key, "expected an array of numbers");
  std::vector<double> out;
  for (const auto& e : v.as_array()) {
    if (e.is_floating()) {
      out.push_back(e.as_floating());
    } else if (e.is_integer()) {
      out.push_back(static_cast<double>(e.as_integer()));
    } else {
      fail(key, "expected an array of numbers");
    }
  }
  return out;
}

std::vector<std::string> TomlTable::strings(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& e : v.as_array()) {
    if (!e.is_string()) fail(key, "expected an array of strings");
    out.push_back(e.as_string());
  }
  return out;
}

std::vector<std::string> TomlTable::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : table_->as_table()) out.push_back(k);
  return out;
}

TomlTable TomlTable::table(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_table()) fail(key, "expected a table");
  return TomlTable(v, file_, full_key(key));
}

std::optional<TomlTable> TomlTable::optional_table(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return table(key);
}

std::vector<TomlTable> TomlTable::array_of_tables(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) fail(key, "expected an array of tables ([[" + full_key(key) + "]])");
  std::vector<TomlTable> out;
  for (const auto& e : v.as_array()) {
    if (!e.is_table()) fail(key, "expected an array of tables");
    out.emplace_back(e, file_, full_key(key));
  }
  return out;
}

std::filesystem::path TomlTable::path(const std::string& key) const {
  std::filesystem::path p = string(key);
  if (p.is_absolute()) return p;
  return std::filesystem::path(file_).parent_path() / p;
}

void TomlTable::reject_unknown_keys() const {
  for (const auto& [k, v] : table_->as_table()) {
    if (read_.count(k) == 0) {
      // A key that --set added has no line in the file (apply_override parses its value and
      // the tables on its path under the source name "--set KEY"): name the option.
      const std::string source = v.location().file_name();
      if (source.rfind("--set", 0) == 0) {
        throw InputError("--set", 0, full_key(k),
                         "unknown key (given by --set, not in " + file_ + ")");
      }
      throw InputError(file_, static_cast<int>(v.location().line()), full_key(k), "unknown key");
    }
  }
}

}  // namespace seaflood::core
