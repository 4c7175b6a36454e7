// Reading YAML case files into typed, validated values. Every error names where the offending
// value came from (file:line:column, or the --set option that supplied it) and its key path,
// and is thrown before any work starts. Keys a section does not consume are reported as unknown.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipslosh::config {

// An input error: `where` is "file:line:column" or "command line (--set ...)".
class InputError : public std::runtime_error {
public:
  InputError(std::string where, std::string key_path, const std::string& message);
  const std::string& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }

private:
  std::string where_;
  std::string key_path_;
};

// Allowed interval for a number; open ends exclude the bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Range positive() { return {0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range non_negative() { return {0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const;
  std::string describe() const;
};

// The parsed document plus the command-line overrides applied to it.
class CaseDocument {
public:
  // Throws InputError for a missing or unreadable file, malformed YAML, an empty document or a
  // top level that is not a mapping.
  static CaseDocument load(const std::string& path);
  static CaseDocument parse(const std::string& text, const std::string& name);
  // "key.path=value"; the value is read as YAML (a number, a string, a list [..]).
  void apply_override(const std::string& assignment);

  const std::string& file() const { return file_; }
  const std::string& directory() const { return directory_; }
  YAML::Node root() const { return root_; }
  // Where the value at `path` came from.
  std::string where(const YAML::Node& node, const std::string& path) const;

private:
  std::string file_;
  std::string directory_;
  YAML::Node root_;
  std::vector<std::pair<std::string, std::string>> overrides_; // path, assignment
};

// A mapping in the document being read, with its key path. Reading a key consumes it; finish()
// reports the first key nobody consumed.
class Section {
public:
  Section(const CaseDocument& doc, const YAML::Node& node, std::string path);

  bool has(const std::string& key) const;
  double real(const std::string& key, Range range, std::optional<double> fallback = std::nullopt);
  int integer(const std::string& key, Range range, std::optional<int> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt,
                   const std::vector<std::string>& choices = {});
  std::array<double, 3> vec3(const std::string& key, Range range,
                             std::optional<std::array<double, 3>> fallback = std::nullopt);
  std::array<int, 3> int3(const std::string& key, Range range);
  // A list of exactly `count` numbers.
  std::vector<double> reals(const std::string& key, std::size_t count, Range range);
  // A list of strings (one string reads as a list of one), each one of `choices`.
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& choices);
  std::array<int, 2> int2(const std::string& key, Range range);
  // An interval [a, b] with a < b, both in `range`.
  std::array<double, 2> interval(const std::string& key, Range range,
                                 std::optional<std::array<double, 2>> fallback = std::nullopt);
  // A sub-mapping; an absent optional one reads as empty.
  Section section(const std::string& key, bool required = false);
  // A list of mappings (absent: empty).
  std::vector<Section> list(const std::string& key);
  // A non-empty list of values of any kind, each as YAML text (flow style: 0.5, name, [1, 60, 12])
  // with the file position it came from.
  std::vector<std::pair<std::string, std::string>> value_texts(const std::string& key);

  // A count a run derives from user numbers (end_time / interval, ...), rounded to the nearest
  // integer: refused at `key` when it is not finite or is above 2^53, past which neither the
  // double times it multiplies nor the row indices of the result file stay exact.
  long count(const std::string& key, double quotient, const std::string& what) const;

  void finish() const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;
  [[noreturn]] void missing(const std::string& key) const;
  const std::string& path() const { return path_; }
  const CaseDocument& document() const { return *doc_; }

private:
  YAML::Node value(const std::string& key);
  std::string child_path(const std::string& key) const;
  double to_real(const YAML::Node& node, const std::string& path) const;
  void check_range(const YAML::Node& node, const std::string& path, double v, Range range) const;
  std::vector<int> int_list(const std::string& key, std::size_t count, Range range,
                            const char* expected);
  std::vector<double> real_list(const YAML::Node& n, const std::string& path, std::size_t count,
                                Range range, const char* expected) const;

  const CaseDocument* doc_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> consumed_;
};

// An evenly spaced set `key: {min, max, count}` of values in `range`, ascending.
std::vector<double> read_range(Section& parent, const std::string& key, Range range);

// A key naming one of an enum's `values`, each spelt as enum_name(value) (found by ADL): the
// case's words become typed settings once, here, and the error lists the accepted words.
template <class Enum, std::size_t N>
Enum choice(Section& section, const std::string& key, const std::array<Enum, N>& values,
            std::optional<Enum> fallback = std::nullopt) {
  std::vector<std::string> names;
  names.reserve(N);
  for (const Enum v : values)
    names.emplace_back(enum_name(v));
  const std::string text = section.text(
      key, fallback ? std::optional<std::string>(enum_name(*fallback)) : std::nullopt, names);
  for (const Enum v : values)
    if (text == enum_name(v))
      return v;
  return values[0]; // unreachable: text() accepts only the names above
}

} // namespace shipslosh::config
