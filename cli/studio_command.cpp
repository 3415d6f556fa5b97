// `hardpoint studio MODEL [--study STUDY] [--port N] [--sweep MOTION=FROM:TO:STEP ...]`: the
// design studio's server (docs/studio.md), until Ctrl-C (SIGINT) or SIGTERM.
#include <fmt/format.h>

#include <csignal>
#include <pthread.h>
#include <thread>

#include "cli/commands.hpp"
#include "base/numbers.hpp"
#include "studio/server.hpp"

namespace hardpoint::cli {
namespace {

struct StudioArgs {
  std::string model, study;
  int port = 0;
  std::vector<std::string> sweeps;
};

// --sweep MOTION=FROM:TO:STEP replaces that motion's default range.
void studio_sweep(const std::string& text, std::vector<SweepSpec>& sweeps) {
  const auto eq = text.find('=');
  const auto motion = motion_from_name(text.substr(0, eq));
  if (eq == std::string::npos || !motion)
    throw std::invalid_argument(fmt::format("--sweep {}: expected MOTION=FROM:TO:STEP, MOTION heave, roll, pitch or steer", text));
  std::array<double, 3> v{};
  std::size_t start = eq + 1;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? text.find(':', start) : text.size();
    if (end == std::string::npos) throw std::invalid_argument(fmt::format("--sweep {}: expected FROM:TO:STEP", text));
    const std::string part = text.substr(start, end - start);
    if (const std::string problem = read_number(part, v[i]); !problem.empty())
      throw std::invalid_argument(fmt::format("--sweep {}: {}", text, number_error(part, problem)));
    start = end + 1;
  }
  for (SweepSpec& s : sweeps)
    if (s.swept == *motion) s.from = v[0], s.to = v[1], s.step = v[2];
}

void studio(const StudioArgs& a) {
  studio::SessionOptions options;
  options.model = a.model;
  if (!a.study.empty()) options.study = a.study;
  for (const std::string& s : a.sweeps) studio_sweep(s, options.sweeps);
  studio::Session session(options);
  // SIGINT and SIGTERM go to one thread, which stops the server: the handlers of a signal
  // could not (httplib's stop is not async-signal-safe).
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  studio::Server server(session, {.port = a.port});
  fmt::print("hardpoint studio: {} ({})\nopen {}\nCtrl-C stops it.\n", session.state().header["name"].get<std::string>(),
             a.model, server.address());
  std::fflush(stdout);
  std::thread waiter([&] {
    int signal = 0;
    sigwait(&signals, &signal);
    server.stop();
  });
  server.run();
  // Stopped by a signal: waiter has returned. Otherwise wake it so it can be joined.
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  fmt::print("hardpoint studio: stopped\n");
}

}  // namespace

void add_studio_command(CLI::App& app) {
  auto args = std::make_shared<StudioArgs>();
  CLI::App* cmd = app.add_subcommand(
      "studio", "Edit a model's hardpoints in the browser, with every curve redrawn as a point moves (docs/studio.md)");
  cmd->add_option("model", args->model, "Model file (YAML, docs/model.md)")->required();
  cmd->add_option("--study", args->study, "Study file: its objectives and design regions live (docs/study.md)");
  cmd->add_option("--port", args->port, "Port on 127.0.0.1 (default 0: any free port)")->check(CLI::Range(0, 65535));
  cmd->add_option("--sweep", args->sweeps,
                  "MOTION=FROM:TO:STEP: that motion's range instead of the default (heave -50:50:5, roll -1.5:1.5:0.25, "
                  "pitch -1:1:0.25, steer -180:180:10)");
  cmd->callback([args] { studio(*args); });
}

}  // namespace hardpoint::cli
