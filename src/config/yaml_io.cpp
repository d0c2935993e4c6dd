#include "config/yaml_io.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace scarab::config {

YamlReader::YamlReader(const YAML::Node& node, std::string source, std::string prefix)
    : source_(std::move(source)) {
  frames_.push_back({node, std::move(prefix), {}});
}

std::string YamlReader::join(std::string_view key) const {
  const std::string& path = frames_.back().path;
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

void YamlReader::fail(std::string_view key, const std::string& problem) const {
  throw ConfigError(source_ + ": " + join(key) + ": " + problem);
}

YAML::Node YamlReader::enter(std::string_view key) {
  Frame& frame = frames_.back();
  frame.seen.insert(std::string(key));
  // operator[] on a const node never inserts.
  const YAML::Node& node = frame.node;
  return node[std::string(key)];
}

std::string YamlReader::scalar(std::string_view key, const YAML::Node& node) const {
  if (!node.IsScalar()) fail(key, "expected a single value");
  return node.Scalar();
}

double YamlReader::element(std::string_view key, const YAML::Node& node, std::size_t k, double min,
                           double max) const {
  const std::string where = std::string(key) + "[" + std::to_string(k) + "]";
  if (!node.IsScalar()) fail(where, "expected a number");
  double parsed = 0.0;
  try {
    parsed = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(where, "expected a number in [" + std::to_string(min) + ", " + std::to_string(max) + "], got '" +
                    node.Scalar() + "'");
  }
  if (!std::isfinite(parsed) || parsed < min || parsed > max) {
    std::ostringstream msg;
    msg << "value " << node.Scalar() << " is out of range (allowed: [" << min << ", " << max << "])";
    fail(where, msg.str());
  }
  return parsed;
}

void YamlReader::number(std::string_view key, double& value, double min, double max) {
  YAML::Node node = enter(key);
  if (!node) return;
  const std::string raw = scalar(key, node);
  double parsed = 0.0;
  try {
    parsed = node.as<double>();
  } catch (const YAML::Exception&) {
    std::ostringstream msg;
    msg << "expected a number in [" << min << ", " << max << "], got '" << raw << "'";
    fail(key, msg.str());
  }
  if (!std::isfinite(parsed) || parsed < min || parsed > max) {
    std::ostringstream msg;
    msg << "value " << raw << " is out of range (allowed: [" << min << ", " << max << "])";
    fail(key, msg.str());
  }
  value = parsed;
}

void YamlReader::integer(std::string_view key, long& value, long min, long max) {
  YAML::Node node = enter(key);
  if (!node) return;
  const std::string raw = scalar(key, node);
  long parsed = 0;
  try {
    parsed = node.as<long>();
  } catch (const YAML::Exception&) {
    std::ostringstream msg;
    msg << "expected an integer in [" << min << ", " << max << "], got '" << raw << "'";
    fail(key, msg.str());
  }
  if (parsed < min || parsed > max) {
    std::ostringstream msg;
    msg << "value " << raw << " is out of range (allowed: [" << min << ", " << max << "])";
    fail(key, msg.str());
  }
  value = parsed;
}

void YamlReader::integer(std::string_view key, int& value, int min, int max) {
  long wide = value;
  integer(key, wide, min, max);
  value = static_cast<int>(wide);
}

void YamlReader::boolean(std::string_view key, bool& value) {
  YAML::Node node = enter(key);
  if (!node) return;
  const std::string raw = scalar(key, node);
  try {
    value = node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got '" + raw + "'");
  }
}

void YamlReader::text(std::string_view key, std::string& value) {
  YAML::Node node = enter(key);
  if (!node) return;
  value = scalar(key, node);
}

namespace {
/// Keys a file of an earlier version may still hold, by their full path,
/// and where their meaning went: such a file is told, not only refused.
struct MovedKey {
  std::string_view path, where;
};
constexpr MovedKey kMovedKeys[] = {
    {"controller.imu", "the IMU's axes are the robot file's robot.imu.mount_yaw_deg now (README, \"The IMU feed\")"},
};

std::string unknown_key_message(const std::string& path, const std::string& known) {
  for (const MovedKey& moved : kMovedKeys) {
    if (path == moved.path) return path + ": unknown key: " + std::string(moved.where);
  }
  return path + ": unknown key (known here: " + known + ")";
}
}  // namespace

void YamlReader::check_unknown_keys() const {
  const Frame& frame = frames_.back();
  std::set<std::string> given;
  for (const auto& entry : frame.node) {
    if (!entry.first.IsScalar()) {
      throw ConfigError(source_ + ": " + (frame.path.empty() ? "" : frame.path + ": ") + "a key must be a single name");
    }
    const std::string key = entry.first.Scalar();
    // YAML forbids a key twice in one mapping; yaml-cpp keeps both and
    // reads the first, so the second would be lost without a word.
    if (!given.insert(key).second) throw ConfigError(source_ + ": " + join(key) + ": given twice (each key once)");
    if (!frame.seen.count(key)) {
      std::string known;
      for (const auto& k : frame.seen) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(source_ + ": " + unknown_key_message(join(key), known));
    }
  }
}

void YamlReader::finish() { check_unknown_keys(); }

void YamlWriter::number(std::string_view key, double& value, double, double) {
  out_ << YAML::Key << std::string(key) << YAML::Value << value;
}
void YamlWriter::integer(std::string_view key, int& value, int, int) {
  out_ << YAML::Key << std::string(key) << YAML::Value << value;
}
void YamlWriter::integer(std::string_view key, long& value, long, long) {
  out_ << YAML::Key << std::string(key) << YAML::Value << value;
}
void YamlWriter::boolean(std::string_view key, bool& value) {
  out_ << YAML::Key << std::string(key) << YAML::Value << value;
}
void YamlWriter::text(std::string_view key, std::string& value) {
  out_ << YAML::Key << std::string(key) << YAML::Value << YAML::DoubleQuoted << value;
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot read " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void check_keys(const YAML::Node& map, const std::string& source, const std::string& where,
                const std::set<std::string>* known) {
  if (!map.IsMap()) return;
  std::set<std::string> given;
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) {
      throw ConfigError(source + ": " + (where.empty() ? "" : where + ": ") + "a key must be a single name");
    }
    const std::string key = entry.first.Scalar();
    const std::string path = where.empty() ? key : where + "." + key;
    if (!given.insert(key).second) throw ConfigError(source + ": " + path + ": given twice (each key once)");
    if (known && !known->count(key)) {
      std::string list;
      for (const std::string& k : *known) list += (list.empty() ? "" : ", ") + k;
      throw ConfigError(source + ": " + path + ": unknown key (known here: " + list + ")");
    }
  }
}

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": malformed YAML: " + e.msg);
  }
  if (documents.size() > 1) {
    throw ConfigError(source + ": holds " + std::to_string(documents.size()) +
                      " YAML documents (separated by ---); expected one");
  }
  return documents.empty() ? YAML::Node() : documents.front();
}

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node document = parse_yaml(text.str(), path);
  if (!document || document.IsNull()) throw ConfigError(path + ": empty (expected key: value lines)");
  return document;
}

}  // namespace scarab::config
