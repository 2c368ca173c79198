// sphere_wake: reads a sphere run's fluid.h5 and prints the last drag
// coefficient and the recirculation length behind the body.
//
//   sphere_wake RUN_DIR/fluid.h5 BODY_SPEED_M_S DIAMETER_M
//               [--check-cd REF REL_TOL] [--check-ls REF_D REL_TOL]
//               [--check-mean-drag T0 T1 REF_N REL_TOL] [--check-through-flow T0 T1 REF REL_TOL]
//
// With the --check options (the CTest validation cases) it exits 1 when a value
// is outside REF (1 +- REL_TOL): the last C_D, the recirculation length in D,
// the mean of /forces/drag over records with T0 <= t <= T1, the mean
// through-flow ratio of a porous disk, /porosity/flow_rate / (U pi D^2 / 4),
// over T0 <= t <= T1.
//
// The body moves along -y (descending), so its wake lies on the upper axis
// (i = 0, j = 0 at the rear pole). In the body frame the axial velocity there
// is v - V_body; the recirculation ends where it changes sign (linear
// interpolation between vertices of the last /fields snapshot).
#include "cosim/common/command_line.hpp"
#include "cosim/common/recorder.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::string file;
  double body_speed = 0.0, diameter = 0.0;
  std::vector<double> cd_args, ls_args, drag_args, through_args;
  CLI::App app{
      "Prints a sphere run's last drag coefficient and recirculation length; with --check-* exits 1\n"
      "when a value is outside REF (1 +- REL_TOL).",
      "sphere_wake"};
  app.add_option("FLUID_H5", file, "the run's fluid.h5")->required();
  app.add_option("BODY_SPEED_M_S", body_speed, "the body's speed [m/s] (it descends along -y)")->required();
  app.add_option("DIAMETER_M", diameter, "the body's diameter D [m]")->required();
  app.add_option("--check-cd", cd_args, "the last C_D against REF")->type_name("REF REL_TOL")->expected(2);
  app.add_option("--check-ls", ls_args, "the recirculation length [D] against REF_D")
      ->type_name("REF_D REL_TOL")
      ->expected(2);
  app.add_option("--check-mean-drag", drag_args, "the mean of /forces/drag [N] over T0 <= t <= T1 [s] against REF_N")
      ->type_name("T0 T1 REF_N REL_TOL")
      ->expected(4);
  app.add_option("--check-through-flow", through_args,
                 "the mean through-flow ratio /porosity/flow_rate / (U pi D^2 / 4) over T0 <= t <= T1 [s]")
      ->type_name("T0 T1 REF REL_TOL")
      ->expected(4);
  if (const int status = cosim::parse_command_line(app, argc, argv); status >= 0) return status;
  struct Check {
    bool on = false;
    double ref = 0, tol = 0, t0 = 0, t1 = 0;
  } check_cd, check_ls, check_drag, check_through;
  if (!cd_args.empty()) check_cd = {true, cd_args[0], cd_args[1]};
  if (!ls_args.empty()) check_ls = {true, ls_args[0], ls_args[1]};
  if (!drag_args.empty()) check_drag = {true, drag_args[2], drag_args[3], drag_args[0], drag_args[1]};
  if (!through_args.empty()) check_through = {true, through_args[2], through_args[3], through_args[0], through_args[1]};
  int failed = 0;
  auto verdict = [&](const char* what, double value, const Check& c) {
    double rel = (value - c.ref) / c.ref;
    bool ok = std::abs(rel) <= c.tol;
    std::printf("%s %.5g vs reference %.5g: %+.2f%% (tolerance %.1f%%) %s\n", what, value, c.ref, 100 * rel,
                100 * c.tol, ok ? "PASS" : "FAIL");
    if (!ok) ++failed;
  };
  const double body_v = -std::abs(body_speed);
  std::vector<std::size_t> dims;
  std::vector<double> cd = cosim::read_dataset(file, "/forces/drag_coefficient", dims);
  int last = -1;
  for (int k = 0; k < 10000; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "/fields/%04d/v", k);
    try {
      cosim::read_dataset(file, name, dims);
      last = k;
    } catch (const std::exception&) {
      break;
    }
  }
  std::printf("C_D (last record) = %.5f\n", cd.back());
  if (check_cd.on) verdict("C_D", cd.back(), check_cd);
  // Mean of a recorded series over the records with t0 <= t <= t1 (0 records: NaN).
  auto mean_over = [&](const char* dataset, const Check& c, int& n) {
    std::vector<double> x = cosim::read_dataset(file, dataset, dims);
    std::vector<double> t = cosim::read_dataset(file, "/time", dims);
    double sum = 0;
    n = 0;
    for (std::size_t k = 0; k < x.size() && k < t.size(); ++k)
      if (t[k] >= c.t0 && t[k] <= c.t1) sum += x[k], ++n;
    return n ? sum / n : std::nan("");
  };
  if (check_drag.on) {
    int n = 0;
    const double mean = mean_over("/forces/drag", check_drag, n);
    std::printf("mean /forces/drag over %g..%g s (%d records) = %.5f N\n", check_drag.t0, check_drag.t1, n, mean);
    if (n == 0) ++failed;
    else
      verdict("mean drag [N]", mean, check_drag);
  }
  if (check_through.on) {
    int n = 0;
    const double ratio =
        mean_over("/porosity/flow_rate", check_through, n) / (-body_v * M_PI * diameter * diameter / 4);
    std::printf("mean through-flow ratio over %g..%g s (%d records) = %.5f\n", check_through.t0, check_through.t1, n,
                ratio);
    if (n == 0) ++failed;
    else
      verdict("through-flow ratio", ratio, check_through);
  }
  if (last < 0) return (check_ls.on || failed) ? 1 : 0;
  char group[64];
  std::snprintf(group, sizeof group, "/fields/%04d", last);
  std::vector<double> v = cosim::read_dataset(file, std::string(group) + "/v", dims);
  std::vector<double> y = cosim::read_dataset(file, std::string(group) + "/y", dims);
  const std::size_t nj1 = dims[1];
  double y0 = y[0], length = 0;
  // Skip the wall vertex (no-slip: relative velocity zero there).
  for (std::size_t j = 1; j + 1 < nj1; ++j) {
    double a = v[j] - body_v, b = v[j + 1] - body_v;
    if (a < 0 && b >= 0) {
      double ys = y[j] + (y[j + 1] - y[j]) * a / (a - b);
      length = ys - y0;
      break;
    }
  }
  std::printf("recirculation length (snapshot %d) = %.4f m = %.4f D\n", last, length, length / diameter);
  if (check_ls.on) verdict("L_s / D", length / diameter, check_ls);
  return failed ? 1 : 0;
}
