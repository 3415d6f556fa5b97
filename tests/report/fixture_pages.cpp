// Writes the pages the browser check opens: the report of the fixture run directory, and a
// simulation page comparing two made-up heave sweeps drawn on the fixture's geometry.
// Usage: report_fixture_pages RUN_DIR RUN_REPORT.html SIMULATION.html
#include <cmath>
#include <iostream>

#include "report/run_report.hpp"
#include "report/simulation_page.hpp"

namespace hp = hardpoint::report;

namespace {

hp::ChannelTable sweep(const std::string& label, double change) {
  hp::ChannelTable t{label, {*hardpoint::find_column("heave_mm")}, {}};
  for (const char* channel : {"toe", "camber", "scrub_radius", "mechanical_trail"})
    for (const char* corner : {"fl", "fr", "rl", "rr"})
      t.columns.push_back(*hardpoint::find_column(std::string(channel) + "_" + corner));
  for (const char* column : {"roll_centre_z_front", "roll_centre_z_rear", "wheelbase_left", "UPRI_LowPnt_fl_z"})
    t.columns.push_back(*hardpoint::find_column(column));
  for (int i = -10; i <= 10; ++i) {
    const double h = 5.0 * i;
    std::vector<double> row = {h};
    for (int channel = 0; channel < 4; ++channel)
      for (int corner = 0; corner < 4; ++corner) {
        const double side = corner % 2 ? -1 : 1, axle = corner < 2 ? 1 : 0.7;
        const double base[] = {0.05 * side, -1.5, 12 * axle, 22 * axle};
        const double gain[] = {0.004 * side, -0.02, 0.05, -0.04};
        row.push_back(base[channel] + change * gain[channel] * h + 0.0004 * channel * h * h * axle);
      }
    row.insert(row.end(), {35 - change * 1.1 * h, 55 - 0.8 * h, 2700 + 0.002 * h * h * change, 145 + h});
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: report_fixture_pages RUN_DIR RUN_REPORT.html SIMULATION.html\n";
    return 2;
  }
  try {
    hp::write_run_report(argv[1], argv[2]);
    const hardpoint::io::RunDir run = hardpoint::io::read_run_dir(argv[1]);
    hp::write_simulation_page({"Simulation: heave", "0.1.0", {sweep("baseline.yaml", 1), sweep("best.yaml", 0.4)},
                               run.designs},
                              argv[3]);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
