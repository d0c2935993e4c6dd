#pragma once
// Reading and writing typed parameter structs as YAML. A struct lists its
// fields once in visit_fields(V&, T&); YamlReader and YamlWriter are the two
// visitors. Reading rejects unknown keys, wrong types, and out-of-range or
// non-finite values with a one-line ConfigError that names the file, the
// full key and the allowed range. A key that is absent keeps the struct's
// documented default, so a file may override only what it changes.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace scarab::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  /// node: the mapping that holds the fields; source: the file name for
  /// messages; prefix: the key path of node ("controller").
  YamlReader(const YAML::Node& node, std::string source, std::string prefix);

  template <class Fn>
  void section(std::string_view key, Fn&& visit_children) {
    YAML::Node child = enter(key);
    if (!child) return;
    if (!child.IsMap()) fail(key, "expected a mapping");
    frames_.push_back({child, join(key), {}});
    visit_children();
    check_unknown_keys();
    frames_.pop_back();
  }
  void number(std::string_view key, double& value, double min, double max);
  void integer(std::string_view key, int& value, int min, int max);
  void integer(std::string_view key, long& value, long min, long max);
  void boolean(std::string_view key, bool& value);
  void text(std::string_view key, std::string& value);
  template <class Enum, std::size_t N>
  void choice(std::string_view key, Enum& value, const std::array<std::string_view, N>& names) {
    YAML::Node child = enter(key);
    if (!child) return;
    const std::string given = scalar(key, child);
    for (std::size_t k = 0; k < N; ++k) {
      if (names[k] == given) {
        value = static_cast<Enum>(k);
        return;
      }
    }
    std::string allowed;
    for (std::size_t k = 0; k < N; ++k) allowed += (k ? ", " : "") + std::string(names[k]);
    fail(key, "unknown value '" + given + "' (allowed: " + allowed + ")");
  }

  /// A fixed number of numbers, each in [min, max]: [x, y, z].
  template <std::size_t N>
  void vector(std::string_view key, std::array<double, N>& value, double min, double max) {
    YAML::Node child = enter(key);
    if (!child) return;
    if (!child.IsSequence() || child.size() != N) {
      fail(key, "expected a list of " + std::to_string(N) + " numbers");
    }
    std::array<double, N> parsed{};
    for (std::size_t k = 0; k < N; ++k) parsed[k] = element(key, child[k], k, min, max);
    value = parsed;
  }
  /// Named entries: a mapping from each entry's name to its fields. An
  /// entry already in `items` (same name) is updated, so a file may change
  /// one field of one entry; a new name is appended, in the file's order.
  template <class T>
  void entries(std::string_view key, std::vector<T>& items) {
    YAML::Node child = enter(key);
    if (!child) return;
    if (!child.IsMap()) fail(key, "expected a mapping from names to entries");
    std::set<std::string> in_this_file;
    for (const auto& entry : child) {
      if (!entry.first.IsScalar()) fail(key, "an entry's name must be a single name");
      const std::string name = entry.first.Scalar();
      // YAML forbids a key twice in one mapping; yaml-cpp keeps both, and
      // the second would silently change the first.
      if (!in_this_file.insert(name).second) fail(key, "'" + name + "' given twice (each entry once)");
      auto it = std::find_if(items.begin(), items.end(), [&](const T& item) { return item.name == name; });
      if (it == items.end()) {
        items.emplace_back();
        items.back().name = name;
        it = std::prev(items.end());
      }
      section_node(key, name, entry.second, [&] { visit_fields(*this, *it); });
    }
  }

  /// Call after visiting the top level: rejects keys no field claimed.
  void finish();

  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

 private:
  struct Frame {
    YAML::Node node;
    std::string path;
    std::set<std::string> seen;
  };
  YAML::Node enter(std::string_view key);
  std::string scalar(std::string_view key, const YAML::Node& node) const;
  double element(std::string_view key, const YAML::Node& node, std::size_t k, double min, double max) const;
  template <class Fn>
  void section_node(std::string_view key, const std::string& name, const YAML::Node& node, Fn&& visit_children) {
    if (!node.IsMap()) fail(std::string(key) + "." + name, "expected a mapping");
    frames_.push_back({node, join(key) + "." + name, {}});
    visit_children();
    check_unknown_keys();
    frames_.pop_back();
  }
  std::string join(std::string_view key) const;
  void check_unknown_keys() const;

  std::string source_;
  std::vector<Frame> frames_;
};

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}
  template <class Fn>
  void section(std::string_view key, Fn&& visit_children) {
    out_ << YAML::Key << std::string(key) << YAML::Value << YAML::BeginMap;
    visit_children();
    out_ << YAML::EndMap;
  }
  void number(std::string_view key, double& value, double, double);
  void integer(std::string_view key, int& value, int, int);
  void integer(std::string_view key, long& value, long, long);
  void boolean(std::string_view key, bool& value);
  void text(std::string_view key, std::string& value);
  template <class Enum, std::size_t N>
  void choice(std::string_view key, Enum& value, const std::array<std::string_view, N>& names) {
    out_ << YAML::Key << std::string(key) << YAML::Value
         << std::string(names[static_cast<std::size_t>(value)]);
  }
  template <std::size_t N>
  void vector(std::string_view key, std::array<double, N>& value, double, double) {
    out_ << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double x : value) out_ << x;
    out_ << YAML::EndSeq;
  }
  template <class T>
  void entries(std::string_view key, std::vector<T>& items) {
    out_ << YAML::Key << std::string(key) << YAML::Value << YAML::BeginMap;
    for (T& item : items) {
      out_ << YAML::Key << item.name << YAML::Value << YAML::BeginMap;
      visit_fields(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndMap;
  }

 private:
  YAML::Emitter& out_;
};

/// Parses a YAML file; a missing file or a syntax error becomes a ConfigError.
YAML::Node load_yaml_file(const std::string& path);
/// The one YAML document of `text` (source names it in errors): malformed
/// YAML, or more than one document (a `---` line; the rest would be lost
/// unread), is a ConfigError naming the source and line. Empty text gives a
/// Null node; load_yaml_file refuses an empty file (every file scarab reads
/// holds key: value lines).
YAML::Node parse_yaml(const std::string& text, const std::string& source);

/// The keys of one mapping of a file read by hand (an experiment, a
/// sensitivity study, claims), as YamlReader checks a struct's: a key given
/// twice is refused (YAML forbids it; yaml-cpp keeps both and a lookup reads
/// the first, so the second would be lost without a word) and, when `known`
/// is given, a key not in it. One ConfigError "SOURCE: WHERE.KEY: ..."
/// (WHERE empty: the key alone). A node that is not a mapping passes: its
/// reader says what it expected.
void check_keys(const YAML::Node& map, const std::string& source, const std::string& where,
                const std::set<std::string>* known = nullptr);

/// The whole text of a file; a file that cannot be read is a ConfigError
/// "PATH: cannot read WHAT".
std::string read_text_file(const std::string& path, const std::string& what);

/// Reads the mapping under root_key of document into value (fields not given
/// keep value's current contents). Unknown keys at any level are errors,
/// including unknown keys beside root_key when strict_top_level is true.
template <class T>
void read_section(const YAML::Node& document, const std::string& source,
                  const std::string& root_key, T& value, bool strict_top_level) {
  if (!document || document.IsNull()) return;
  YamlReader top(document, source, "");
  if (!document.IsMap()) top.fail(root_key, "the file must hold a mapping");
  top.section(root_key, [&] { visit_fields(top, value); });
  if (strict_top_level) top.finish();
}

/// Reads a whole document whose top level is value's own fields.
template <class T>
void read_document(const YAML::Node& document, const std::string& source, T& value) {
  if (!document || document.IsNull()) return;
  YamlReader top(document, source, "");
  if (!document.IsMap()) top.fail("", "the file must hold a mapping");
  visit_fields(top, value);
  top.finish();
}

/// value's fields as a YAML document, full double precision.
template <class T>
std::string write_document(const T& value) {
  T copy = value;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  YamlWriter writer(out);
  visit_fields(writer, copy);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

/// Writes value as the mapping under root_key, with full double precision
/// so that reading it back gives the same numbers bit for bit.
template <class T>
void write_section(YAML::Emitter& out, const std::string& root_key, const T& value) {
  T copy = value;
  YamlWriter writer(out);
  writer.section(root_key, [&] { visit_fields(writer, copy); });
}

}  // namespace scarab::config
