#pragma once
// The model file (YAML, docs/model.md): reading it into a ModelSpec with errors that name the
// file, line and key, and writing one back (an optimizer's best design).
#include <filesystem>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "base/errors.hpp"
#include "kinematics/model.hpp"

namespace hardpoint::io {

// Bad input (base/errors.hpp): the message starts with "file:line:" where the line is known.
using hardpoint::InputError;

ModelSpec read_model_spec(const std::filesystem::path& file);
// A model file's text read as read_model_spec reads the file; `name` stands for the file in
// messages and is the model's name when the text has none.
ModelSpec read_model_text(const std::string& text, const std::string& name);
Model load_model(const std::filesystem::path& file);  // read_model_spec + build_model
void write_model_spec(const ModelSpec& spec, const std::filesystem::path& file);
std::string model_text(const ModelSpec& spec);  // what write_model_spec writes

// Helpers shared with the other YAML readers (study files).
struct YamlContext {
  std::string file;
  std::string_view kind = "a model or study file";  // what the file should be, for load()'s messages
  std::string where(const YAML::Node& node) const;  // "file:line"
  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const;
  // Parses the file; IoError for a missing or unreadable file, InputError for an oversized one
  // or a syntax error.
  YAML::Node load() const;
  YAML::Node parse(const std::string& text) const;  // as load(), from the text
  static constexpr std::size_t kMaxYamlBytes = std::size_t(4) << 20;
  std::string key(const YAML::Node& key, std::string_view path) const;  // a mapping key: a name
  static std::string found(const YAML::Node& n);  // for messages: 'text', a list, a mapping, nothing
  // Rejects keys not in `allowed` (a typo would otherwise be silently ignored) and
  // duplicated keys.
  void check_keys(const YAML::Node& map, std::string_view name,
                  std::initializer_list<std::string_view> allowed) const;
  // A number that passes number_problem (base/numbers.hpp): every number of a file is read here.
  double value(const YAML::Node& scalar, std::string_view what) const;
  double number(const YAML::Node& map, std::string_view key, std::string_view path) const;
  double number_or(const YAML::Node& map, std::string_view key, std::string_view path,
                   double fallback) const;
  std::string text(const YAML::Node& map, std::string_view key, std::string_view path) const;  // a scalar
  Vec3 vec3(const YAML::Node& node, std::string_view path) const;
  YAML::Node child(const YAML::Node& map, std::string_view key, std::string_view path) const;
};

}  // namespace hardpoint::io
