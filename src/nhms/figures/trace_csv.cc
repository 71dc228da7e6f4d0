#include "nhms/figures/trace_csv.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "nhms/core/errors.h"

namespace nhms {

void WriteTraceCsv(const std::string& path, const std::vector<RunTrace>& runs) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), std::fclose);
  if (!file) throw InputError(path + ": cannot write CSV: " + std::strerror(errno));
  std::FILE* f = file.get();
  std::fputs(
      "controller,transport,ideal_inner_loop,t,y_r,dy_r,ddy_r,y,v,p_a,p_b,p_l,p_l_desired,u,"
      "error,z1,z2,theta_hat_0,theta_hat_1,rho_hat,beta0_hat,beta1_hat,zf0_hat,zf1_hat,"
      "setpoints_refused\n",
      f);
  for (const RunTrace& run : runs) {
    for (const TraceSample& s : run.samples) {
      const SensorSample& m = s.sensor;
      const ControllerState& c = s.controller;
      std::fprintf(f,
                   "%s,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                   "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%ld\n",
                   run.controller.c_str(), run.transport.c_str(), run.ideal_inner_loop ? 1 : 0, m.t,
                   c.reference.y, c.reference.dy, c.reference.ddy, m.y, m.v, m.p_a, m.p_b,
                   m.load_pressure(), c.p_l_desired, c.u, s.tracking_error(), c.z1, c.z2,
                   c.theta_hat[0], c.theta_hat[1], c.rho_hat, c.beta0_hat, c.beta1_hat, c.zf0_hat,
                   c.zf1_hat, c.setpoints_refused);
    }
  }
  if (std::ferror(f)) throw InputError(path + ": write failed");
}

}  // namespace nhms
