#include "procs/plots/session_csv.h"

#include <cstdio>

namespace femservo::plots {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

}  // namespace

void WriteErrorCsv(const Session& s, std::ostream& out) {
  out << "log_utime,t_s,task_id,feature_id,e_x_m,e_y_m,e_z_m,e_norm_m\n";
  for (const ErrorSample& e : s.errors) {
    out << e.log_utime << ',' << Num(e.t) << ',' << e.task_id << ',' << e.feature_id << ',' << Num(e.e_C.x()) << ','
        << Num(e.e_C.y()) << ',' << Num(e.e_C.z()) << ',' << Num(e.e_C.norm()) << '\n';
  }
}

void WriteTwistCsv(const Session& s, std::ostream& out) {
  out << "log_utime,t_s,v_x,v_y,v_z,w_x,w_y,w_z\n";
  for (const TwistSample& tw : s.twists) {
    out << tw.log_utime << ',' << Num(tw.t);
    for (int k = 0; k < 6; ++k) out << ',' << Num(tw.V_G_C(k));
    out << '\n';
  }
}

void WriteTrajectoryCsv(const Session& s, std::ostream& out) {
  out << "feature_id,kind,x_m,y_m,z_m\n";
  for (const Trajectory& tr : s.trajectories) {
    auto row = [&](const char* kind, const Eigen::Vector3d& p) {
      out << tr.feature_id << ',' << kind << ',' << Num(p.x()) << ',' << Num(p.y()) << ',' << Num(p.z()) << '\n';
    };
    for (const Eigen::Vector3d& p : tr.p_C) row("point", p);
    for (const Eigen::Vector3d& p : tr.targets_C) row("target", p);
  }
}

}  // namespace femservo::plots
