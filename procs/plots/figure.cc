#include "procs/plots/figure.h"

namespace femservo::plots {

const char* RoleName(MarkerRole role) {
  switch (role) {
    case MarkerRole::kStart: return "start";
    case MarkerRole::kTarget: return "target";
    case MarkerRole::kEnd: return "end";
  }
  return "?";
}

Rgb PaletteColour(int i) {
  // Tableau 10: distinct in colour and in grey.
  static const Rgb kColours[] = {{31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
                                 {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  const int n = static_cast<int>(sizeof(kColours) / sizeof(kColours[0]));
  return kColours[((i % n) + n) % n];
}

}  // namespace femservo::plots
