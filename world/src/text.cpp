#include "mrmha/world/text.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace mrmha::world {

std::string fixed_text(double v, int decimals) {
  std::array<char, 512> buf{};  // room for 1e308 with the decimals
  std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
  return buf.data();
}

std::string trimmed_text(double v, int decimals) {
  std::string s = fixed_text(v, decimals);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string pose_text(const SurfacePose& p) {
  return "(" + trimmed_text(p.x) + ", " + trimmed_text(p.y) + ", " + trimmed_text(p.z) + ", yaw " +
         trimmed_text(p.yaw) + ")";
}

}  // namespace mrmha::world
