#include "procs/closed_loop_sim/plots.h"

#include <cstdlib>
#include <fstream>

namespace femservo {

std::string WritePlots(const std::string& dir, const std::string& stem, const std::vector<int>& feature_ids) {
  const std::string csv = stem + ".csv";
  const std::string gp = dir + "/" + stem + ".gp";
  std::ofstream s(gp);
  if (!s) return "cannot write " + gp;
  // Columns: t, state, status, residual, then 8 per feature, then the twist (6) and p_BG (3).
  const int F = static_cast<int>(feature_ids.size());
  const int twist = 5 + 8 * F;
  s << "# gnuplot " << stem << ".gp  (written by femservo_sim; run in this folder)\n"
    << "set datafile separator ','\nset key outside right\nset grid\n"
    << "set terminal pngcairo size 1000,600 noenhanced\n"
    << "set output '" << stem << "_error.png'\nset title 'feature error vs time (" << stem << ")'\n"
    << "set xlabel 't (s)'\nset ylabel 'error (mm)'\nplot ";
  for (int i = 0; i < F; ++i) {
    const int c = 5 + 8 * i;
    const int id = feature_ids[static_cast<size_t>(i)];
    s << (i ? ", " : "") << "'" << csv << "' using 1:" << c << " with lines title 'e" << id << " x', '' using 1:"
      << c + 1 << " with lines title 'e" << id << " y', '' using 1:" << c + 2 << " with lines title 'e" << id
      << " z', '' using 1:" << c + 3 << " with lines lw 2 title '|e" << id << "|'";
  }
  s << "\nset output '" << stem << "_twist.png'\nset title 'gripper twist vs time (" << stem << ")'\n"
    << "set ylabel 'v (m/s), w (rad/s)'\nplot ";
  const char* names[6] = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
  for (int k = 0; k < 6; ++k) s << (k ? ", " : "") << "'" << csv << "' using 1:" << twist + k << " with lines title '" << names[k] << "'";
  s << "\nset output '" << stem << "_trajectory.png'\nset title 'feature trajectories in C (" << stem << ")'\n"
    << "set xlabel 'x_C (m)'\nset ylabel 'y_C (m)'\nset zlabel 'z_C (m)'\nsplot ";
  for (int i = 0; i < F; ++i) {
    const int c = 10 + 8 * i;
    s << (i ? ", " : "") << "'" << csv << "' using " << c << ":" << c + 1 << ":" << c + 2 << " with lines title 'feature "
      << feature_ids[static_cast<size_t>(i)] << "'";
  }
  s << "\n";
  s.close();
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return "gnuplot not found (apt-get install gnuplot-nox)";
  const std::string cmd = "cd '" + dir + "' && gnuplot '" + stem + ".gp' 2> '" + stem + ".gnuplot.log'";
  if (std::system(cmd.c_str()) != 0) return "gnuplot failed: see " + dir + "/" + stem + ".gnuplot.log";
  return "";
}

}  // namespace femservo
