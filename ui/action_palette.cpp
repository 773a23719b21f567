#include "ui/action_palette.h"

#include <algorithm>
#include <map>

namespace triact {

QColor ActionPalette::colour(const std::string& action) const {
  static const std::map<std::string, QColor> kPaper = {
      {"unknown", QColor(128, 128, 128)}, {"transfer", QColor(40, 90, 220)}, {"screw1", QColor(215, 40, 40)},
      {"screw2", QColor(20, 20, 20)},     {"clean", QColor(40, 160, 60)},    {"plug", QColor(140, 85, 40)}};
  if (auto it = kPaper.find(action); it != kPaper.end()) return it->second;
  auto it = std::find(classes_.begin(), classes_.end(), action);
  if (it == classes_.end()) return QColor(128, 128, 128);
  // Hues away from the paper's red, green and blue.
  return QColor::fromHsv((static_cast<int>(it - classes_.begin()) * 67 + 35) % 360, 200, 220);
}

}  // namespace triact
