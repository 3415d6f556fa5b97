// `hardpoint import` and `hardpoint export`: Chrono, Adams/Car and CSV hardpoints (docs/import.md).
#include <fmt/format.h>

#include <algorithm>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "io/atomic_file.hpp"
#include "io/adams_file.hpp"
#include "io/chrono_file.hpp"
#include "io/model_file.hpp"
#include "io/point_table.hpp"

namespace hardpoint::cli {
namespace {

namespace fs = std::filesystem;

struct ImportArgs {
  std::vector<std::string> files;
  std::string out, format, template_model, tire, rear_tire, axle = "front";
  std::optional<double> tire_diameter, rim_diameter, tire_width, c_factor, wheelbase;
};

std::string format_of(const std::string& format, const fs::path& file) {
  if (!format.empty()) return format;
  const std::string ext = file.extension().string();
  if (ext == ".json") return "chrono";
  if (ext == ".sub") return "adams";
  if (ext == ".csv") return "csv";
  throw std::invalid_argument(fmt::format("{}: cannot tell the format from the extension; give --format chrono, adams or csv",
                                          file.string()));
}

void import(const ImportArgs& a) {
  const std::string format = format_of(a.format, a.files.front());
  if (format != "adams" && a.files.size() != 1)
    throw std::invalid_argument(fmt::format("import: a {} import reads one file", format));
  io::ImportOptions opt;
  if (!a.template_model.empty()) opt.base = io::read_model_spec(a.template_model);
  for (Axle ax : kAxles) {
    io::ExchangeAxle& o = opt.overrides[int(ax)];
    const std::string& tire = ax == Axle::Rear && !a.rear_tire.empty() ? a.rear_tire : a.tire;
    if (!tire.empty()) {
      const io::TireSize t = io::read_chrono_tire(tire);
      o.tire_diameter = t.diameter;
      o.tire_width = t.width;
      o.rim_diameter = t.rim_diameter;
    }
    if (a.tire_diameter) o.tire_diameter = a.tire_diameter;
    if (a.rim_diameter) o.rim_diameter = a.rim_diameter;
    if (a.tire_width) o.tire_width = a.tire_width;
    if (a.c_factor) o.c_factor = a.c_factor;
  }
  opt.validate();
  io::Exchange ex;
  if (format == "chrono") {
    ex = io::read_chrono(a.files.front(), a.wheelbase);
  } else if (format == "adams") {
    ex = io::read_adams({a.files.begin(), a.files.end()});
  } else if (format == "csv") {
    if (a.axle != "front" && a.axle != "rear") throw std::invalid_argument("--axle: expected front or rear");
    ex = io::read_point_table(a.files.front(), a.axle == "front" ? Axle::Front : Axle::Rear);
  } else {
    throw std::invalid_argument(fmt::format("--format {}: expected chrono, adams or csv", format));
  }
  const People say({a.out}, false);
  std::vector<std::string> notes = ex.notes;
  // A file without one point of the model (a table of its header alone, or of other names) is
  // no import, even where a template could give every axle.
  if (std::ranges::all_of(kAxles, [&](Axle ax) { return ex.axle(ax).left.empty() && ex.axle(ax).right.empty(); }))
    throw InputError(fmt::format("{}: no point of the model in the file{} (the model's points: {})",
                                 fmt::join(a.files, ", "),
                                 ex.unknown.empty() ? "" : fmt::format("; not points of the model: {}", fmt::join(ex.unknown, ", ")),
                                 fmt::join(io::exchange_point_names(), ", ")));
  // An axle the file does not describe comes from the template model.
  for (Axle ax : kAxles)
    if (ex.axle(ax).left.empty() && opt.base) {
      const io::Exchange base = io::from_model_spec(*opt.base);
      ex.axle(ax).left = base.axle(ax).left;
      ex.axle(ax).right = base.axle(ax).right;
      ex.axle(ax).layout = base.axle(ax).layout;
      notes.push_back(fmt::format("{} axle: not in the file, taken from {}", axle_name(ax), a.template_model));
    }
  const std::string source = fmt::format("{}", fmt::join(a.files, ", "));
  const ModelSpec spec = io::to_model_spec(ex, opt, source, notes);
  io::write_model_spec(spec, a.out);
  for (const auto& u : ex.unknown) say("not imported (no counterpart in the model): {}\n", u);
  for (const auto& n : notes) say("note: {}\n", n);
  const Model model = build_model(spec);
  say("{}: {} imported into {}: track {:.1f} / {:.1f} mm, wheelbase {:.1f} mm\n", source, format, a.out,
             model.track(Axle::Front), model.track(Axle::Rear), model.wheelbase());
}

void export_model(const std::string& model, const std::string& format, const std::string& out) {
  const ModelSpec spec = io::read_model_spec(model);
  io::Exchange ex;
  try {
    ex = io::from_model_spec(spec);
  } catch (const ModelError& e) {
    throw io::InputError(fmt::format("{}: {}", model, e.what()));
  }
  // A set of files is named after -o: a stream has no name, a directory (or "dir/") gives none
  // (adams would write "/tmp_front.sub" beside /tmp).
  const bool stream = io::is_stdout(out) || out.starts_with("/dev/") || out.starts_with("/proc/");
  if (format != "csv" && (stream || fs::is_directory(out) || fs::path(out).filename().empty()))
    throw InputError(fmt::format("export --format {}: writes a set of files named after -o ({}); give a file name, "
                                 "not {}",
                                 format, format == "adams" ? "NAME_front.sub, NAME_rear.sub" : "NAME.json and its siblings",
                                 stream ? fmt::format("'{}' (only --format csv writes to standard output)", out)
                                        : fmt::format("the directory '{}'", out)));
  const People say({out}, false);
  std::vector<fs::path> written;
  std::vector<std::string> notes;
  if (format == "chrono") written = io::write_chrono(ex, out);
  else if (format == "adams") written = io::write_adams(ex, out, notes);
  else if (format == "csv") io::write_point_table(ex, out), written = {out};
  else throw std::invalid_argument(fmt::format("--format {}: expected chrono, adams or csv", format));
  for (const auto& f : written) say("wrote {}\n", f.string());
  // What the files cannot hold (Chrono's templates refuse what they cannot).
  for (const auto& n : io::not_exchanged(spec)) say("not exported (no exchange format carries it): {}\n", n);
  if (format != "chrono")
    for (const auto& n : io::not_carried_by_points(ex)) say("not exported (no place for it in {}): {}\n", format, n);
  for (const auto& n : notes) say("note: {}\n", n);
}

}  // namespace

void add_exchange_commands(CLI::App& app) {
  auto a = std::make_shared<ImportArgs>();
  CLI::App* imp = app.add_subcommand("import", "Read hardpoints from Chrono, Adams/Car or CSV into a model file (docs/import.md)");
  imp->add_option("files", a->files, "Chrono vehicle or suspension JSON; Adams .sub (front, rear); CSV table")->required();
  imp->add_option("-o,--out", a->out, "Model file to write (YAML)")->required();
  imp->add_option("--format", a->format, "chrono, adams or csv (default: from the extension)");
  imp->add_option("--template", a->template_model, "Model file giving what the file does not (vehicle data, wheels, steering, a missing axle)");
  imp->add_option("--tire", a->tire, "Chrono tyre JSON (RigidTire, FialaTire, TMeasyTire) for the tyre size");
  imp->add_option("--rear-tire", a->rear_tire, "Chrono tyre JSON for the rear axle (default: --tire)");
  imp->add_option("--tire-diameter", a->tire_diameter, "Tyre diameter, mm (both axles)");
  imp->add_option("--rim-diameter", a->rim_diameter, "Rim diameter, mm (both axles; drawings)");
  imp->add_option("--tire-width", a->tire_width, "Tyre width, mm (both axles; drawings)");
  imp->add_option("--c-factor", a->c_factor, "Rack travel per steering-wheel revolution, mm");
  imp->add_option("--wheelbase", a->wheelbase, "Chrono suspension template alone: rear axle this far behind, mm");
  imp->add_option("--axle", a->axle, "CSV without an axle column: which axle the rows are (front, rear)")->capture_default_str();
  imp->callback([a] { import(*a); });

  auto model = std::make_shared<std::string>(), format = std::make_shared<std::string>(),
       out = std::make_shared<std::string>();
  CLI::App* exp = app.add_subcommand("export", "Write a model's hardpoints for Chrono, Adams/Car or a spreadsheet (docs/import.md)");
  exp->add_option("model", *model, "Model file (YAML)")->required();
  exp->add_option("--format", *format, "chrono, adams or csv")->required();
  exp->add_option("-o,--out", *out, "File to write (Chrono, Adams: the name its sibling files derive from)")->required();
  exp->callback([model, format, out] { export_model(*model, *format, *out); });
}

}  // namespace hardpoint::cli
