#include "procs/runtime/config.h"

#include <fstream>
#include <sstream>

namespace femservo {

ConfigError::ConfigError(const std::string& key, const std::string& message)
    : ConfigError(key, message, "key '" + key + "': " + message) {}

ConfigError::ConfigError(const std::string& key, const std::string& message, const std::string& what)
    : std::runtime_error(what), key_(key), message_(message) {}

ConfigError ConfigError::InFile(const std::string& file) const {
  const std::string where = key_.empty() ? "" : ": key '" + key_ + "'";
  return ConfigError(key_, message_, "config error in " + file + where + ": " + message_);
}

ConfigNode::ConfigNode(std::shared_ptr<State> state, YAML::Node node, std::string path)
    : state_(std::move(state)), node_(std::move(node)), path_(std::move(path)) {}

namespace {

// A value shown in an error: at most kMaxShownValue characters of it, once.
std::string Shown(const std::string& value) {
  if (value.size() <= kMaxShownValue) return "'" + value + "'";
  return "'" + value.substr(0, kMaxShownValue) + "...' (" + std::to_string(value.size()) + " bytes)";
}

std::string JoinKey(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// Bounds on what a document may hold, checked once after parsing, so that no
// reader has to: nesting depth and the length of every scalar (keys too).
void CheckBounds(const YAML::Node& node, const std::string& path, int depth, size_t* visited) {
  // Aliases can make a small file a huge tree: the values are counted too.
  if (++*visited > kMaxConfigValues) {
    throw ConfigError(path.empty() ? "(top level)" : path,
                      "more than " + std::to_string(kMaxConfigValues) + " values (YAML aliases repeated?)");
  }
  if (depth > kMaxConfigDepth) {
    throw ConfigError(path.empty() ? "(top level)" : path,
                      "nested deeper than " + std::to_string(kMaxConfigDepth) + " levels");
  }
  if (node.IsScalar() && node.Scalar().size() > kMaxConfigString) {
    throw ConfigError(path.empty() ? "(top level)" : path,
                      "a value of " + std::to_string(node.Scalar().size()) + " bytes, over the limit of " +
                          std::to_string(kMaxConfigString));
  }
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      if (key.size() > kMaxConfigString) throw ConfigError(path.empty() ? "(top level)" : path, "a key over the length limit");
      CheckBounds(kv.second, JoinKey(path, key), depth + 1, visited);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      CheckBounds(node[i], path + "[" + std::to_string(i) + "]", depth + 1, visited);
    }
  }
}

}  // namespace

ConfigNode ConfigNode::LoadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("", "cannot open the file");
  // Read one byte past the limit, never the whole of a huge file.
  std::string text(kMaxConfigFile + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxConfigFile) {
    throw ConfigError("", "the file is over the " + std::to_string(kMaxConfigFile / (1024 * 1024)) +
                              " MB limit of a config file");
  }
  return FromString(text, path);
}

ConfigNode ConfigNode::FromString(const std::string& text, const std::string& source) {
  auto state = std::make_shared<State>();
  state->source = source;
  if (text.size() > kMaxConfigFile) {
    throw ConfigError("", "the text is over the " + std::to_string(kMaxConfigFile / (1024 * 1024)) +
                              " MB limit of a config");
  }
  try {
    state->root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError("", "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                              std::to_string(e.mark.column + 1) + ": " + e.msg.substr(0, kMaxShownValue));
  } catch (const YAML::Exception& e) {  // DeepRecursion and kin
    throw ConfigError("", std::string("YAML error: ") + e.what());
  }
  if (state->root.IsNull()) state->root = YAML::Node(YAML::NodeType::Map);
  if (!state->root.IsMap()) throw ConfigError("", "the document must be a map of keys");
  size_t visited = 0;
  CheckBounds(state->root, "", 0, &visited);
  YAML::Node root = state->root;
  return ConfigNode(state, root, "");
}

std::string ConfigNode::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ConfigNode::Has(const std::string& key) const {
  return node_.IsMap() && static_cast<bool>(node_[key]);
}

YAML::Node ConfigNode::Lookup(const std::string& key) {
  state_->read.insert(KeyPath(key));
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

ConfigNode ConfigNode::Child(const std::string& key) {
  YAML::Node value = Lookup(key);
  if (!value || value.IsNull()) return ConfigNode(state_, YAML::Node(YAML::NodeType::Map), KeyPath(key));
  if (!value.IsMap()) TypeError(key, "a map of keys", value);
  return ConfigNode(state_, value, KeyPath(key));
}

std::vector<ConfigNode> ConfigNode::Children(const std::string& key) {
  YAML::Node value = Lookup(key);
  std::vector<ConfigNode> out;
  if (!value || value.IsNull()) return out;
  if (!value.IsSequence()) TypeError(key, "a list of maps", value);
  for (size_t i = 0; i < value.size(); ++i) {
    const std::string p = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!value[i].IsMap()) throw ConfigError(p, "expected a map of keys");
    state_->read.insert(p);
    out.push_back(ConfigNode(state_, value[i], p));
  }
  return out;
}

namespace {

// A map's key as a name; YAML also allows lists and maps as keys
// ("{[1, 2]: 3}"), which no femservo config has.
std::string KeyName(const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar()) {
    throw ConfigError(where.empty() ? "(top level)" : where,
                      std::string("keys must be plain names, got ") + (key.IsSequence() ? "a list" : "a map") +
                          " as a key");
  }
  return key.Scalar();
}

}  // namespace

std::vector<std::string> ConfigNode::Keys() {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& kv : node_) {
    keys.push_back(KeyName(kv.first, path_));
    state_->read.insert(KeyPath(keys.back()));
  }
  return keys;
}

void ConfigNode::CheckAllKeysRead() const { CheckUnread(state_->root, ""); }

void ConfigNode::CheckUnread(const YAML::Node& node, const std::string& path) const {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = KeyName(kv.first, path);
      const std::string p = path.empty() ? key : path + "." + key;
      if (state_->read.count(p) == 0) throw ConfigError(p, "unknown key");
      CheckUnread(kv.second, p);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      if (node[i].IsMap() && state_->read.count(p)) CheckUnread(node[i], p);
    }
  }
}

void ConfigNode::TypeError(const std::string& key, const char* expected, const YAML::Node& value) const {
  std::string got;
  if (value.IsScalar()) got = Shown(value.Scalar());
  else if (value.IsSequence()) got = "a list";
  else if (value.IsMap()) got = "a map";
  else got = "nothing";
  throw ConfigError(KeyPath(key), std::string("expected ") + expected + ", got " + got);
}

void CheckRange(const std::string& key, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << "value " << value << " is outside [" << lo << ", " << hi << "]";
    throw ConfigError(key, s.str());
  }
}

void CheckConfig(bool ok, const std::string& key, const std::string& message) {
  if (!ok) throw ConfigError(key, message);
}

void CheckOneOf(const std::string& key, const std::string& value, const std::vector<std::string>& allowed) {
  for (const std::string& a : allowed) {
    if (a == value) return;
  }
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw ConfigError(key, Shown(value) + " is not one of: " + list);
}

}  // namespace femservo
