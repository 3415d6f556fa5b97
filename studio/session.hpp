// The design studio's state (docs/studio.md): the model file opened (and watched), the design
// being edited, its four sweeps and, with a study, its objectives. No HTTP here: the server
// (studio/server.hpp) maps each request to one call, under its lock.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kinematics/sweep.hpp"
#include "study/study.hpp"

namespace hardpoint::studio {

// Heave -50:50:5 mm, roll -1.5:1.5:0.25 deg, pitch -1:1:0.25 deg, steer -180:180:10 deg.
std::vector<SweepSpec> default_sweeps();

struct SessionOptions {
  std::filesystem::path model;
  std::optional<std::filesystem::path> study;
  std::vector<SweepSpec> sweeps = default_sweeps();  // one per motion at most
  void validate() const;                             // std::invalid_argument naming the field
};

// A request the session refuses: the HTTP status (400 malformed, 409 conflict, 422 a design
// that cannot be built or swept) and the message the page shows. Nothing has changed.
struct RequestError : std::runtime_error {
  RequestError(int status, const std::string& what) : std::runtime_error(what), status(status) {}
  int status;
};

// A design as the page reads it: a JSON header (docs/studio.md, "API") and every sweep's
// values, row-major, sweep after sweep (header "sweeps": rows, columns and offset of each).
struct Evaluation {
  nlohmann::json header;
  std::vector<double> values;
};
// The response body: the header's length (4 bytes, little-endian), the header, spaces up to a
// multiple of 8 bytes, then the values as little-endian IEEE doubles.
std::string encode(const Evaluation& e);

// Largest coordinate a point may be given, mm: further out is a typo, not a design.
inline constexpr double kMaxCoordinate = 1e4;

class Session {
 public:
  // Reads and evaluates the model (and the study); InputError when either is bad or the model's
  // sweeps cannot be completed.
  explicit Session(SessionOptions options);

  const Evaluation& state() const { return current_; }
  std::uint64_t revision() const { return revision_; }
  // {"base": revision, "points": {"<POINT>_<corner>": [x, y, z], ...}} in the model file's
  // coordinates: the design with these points moved (a right point on a symmetric axle moves
  // its left one, mirrored) becomes the current one, or RequestError and nothing changes.
  const Evaluation& evaluate(const nlohmann::json& request);
  // {"path": file, "overwrite": bool}: writes the current design (a relative path is taken
  // from the opened model's folder); an existing file, the opened one included, only with
  // overwrite. Returns {"saved": absolute path}.
  nlohmann::json save(const nlohmann::json& request);
  // Re-reads the model file when it changed on disk: true when that made a new current design.
  // A file that cannot be read or evaluated keeps the design and sets file_error().
  bool poll_file();
  const std::string& file_error() const { return file_error_; }
  nlohmann::json status() const;  // {"revision", "file_error"}

 private:
  struct Stamp {
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool operator==(const Stamp&) const = default;
  };
  Stamp stamp() const;
  // The design's evaluation, or RequestError(422) naming what cannot be built or swept.
  Evaluation evaluate_design(const ModelSpec& spec) const;
  nlohmann::json study_json(const ModelSpec& spec) const;
  void accept(ModelSpec spec, Evaluation e);

  SessionOptions options_;
  std::optional<study::StudyProblem> problem_;
  nlohmann::json regions_;   // the study's, drawn (ground at z = 0)
  ModelSpec design_;
  Evaluation current_;
  std::uint64_t revision_ = 0;
  Stamp stamp_;
  std::string file_error_;
};

}  // namespace hardpoint::studio
