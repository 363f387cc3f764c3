#pragma once
/// @file
/// The plotted series of a Session as CSV, exactly the numbers the figures
/// draw (before unit scaling), so they can be checked or re-plotted.

#include <ostream>

#include "procs/plots/session.h"

namespace femservo::plots {

/// log_utime,t_s,task_id,feature_id,e_x_m,e_y_m,e_z_m,e_norm_m: one row per sample.
void WriteErrorCsv(const Session& session, std::ostream& out);
/// log_utime,t_s,v_x,v_y,v_z,w_x,w_y,w_z (m/s, rad/s).
void WriteTwistCsv(const Session& session, std::ostream& out);
/// feature_id,kind,x_m,y_m,z_m: kind is "point" (in order) or "target".
void WriteTrajectoryCsv(const Session& session, std::ostream& out);

}  // namespace femservo::plots
