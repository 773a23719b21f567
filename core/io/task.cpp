#include "core/io/task.h"

#include <cmath>
#include <opencv2/core.hpp>
#include <set>
#include <sstream>

#include "core/io/csv.h"
#include "core/io/yaml.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace triact {

Task Task::defaultTask() {
  Task t;
  t.actions = {{"screw1", {-210., 120., 2650.}},
               {"screw2", {40., 135., 2600.}},
               {"clean", {180., 60., 2700.}},
               {"plug", {-5., -30., 2580.}}};
  t.cycle = {"screw1", "screw2", "clean", "plug"};
  return t;
}

const TaskAction* Task::find(const std::string& name) const {
  for (const auto& a : actions)
    if (a.name == name) return &a;
  return nullptr;
}

bool Task::isKnownLabel(const std::string& name) const {
  return name == kTransfer || name == kUnknown || find(name) != nullptr;
}

std::vector<std::string> Task::classNames() const {
  std::vector<std::string> names = {kUnknown, kTransfer};
  for (const auto& a : actions) names.push_back(a.name);
  return names;
}

void checkTask(const Task& task, const std::string& source) {
  if (task.actions.empty()) throw keyError(source, "actions", "expected at least one action");
  std::set<std::string> names;
  for (size_t i = 0; i < task.actions.size(); ++i) {
    const std::string key = "actions[" + std::to_string(i) + "].name";
    const std::string& n = task.actions[i].name;
    if (!isLowercaseIdentifier(n))
      throw keyError(source, key, "'" + n + "' is not a lowercase identifier ([a-z][a-z0-9_]*)");
    if (n == kTransfer || n == kUnknown) throw keyError(source, key, "'" + n + "' is reserved");
    if (!names.insert(n).second) throw keyError(source, key, "action '" + n + "' is listed twice");
    if (!task.actions[i].location.allFinite())
      throw keyError(source, "actions[" + std::to_string(i) + "].location", "expected three finite numbers");
  }
  if (task.cycle.empty()) throw keyError(source, "cycle", "expected at least one action");
  for (size_t i = 0; i < task.cycle.size(); ++i)
    if (!names.count(task.cycle[i]))
      throw keyError(source, "cycle[" + std::to_string(i) + "]",
                     "'" + task.cycle[i] + "' is not an action listed under 'actions'");
}

Task readTask(const std::string& path) {
  cv::FileStorage fs = openYaml(path);
  Task task;
  const cv::FileNode actions = fs["actions"];
  if (actions.empty() || actions.isNone()) throw keyError(path, "actions", "is missing");
  if (!actions.isSeq()) throw keyError(path, "actions", "expected a list of { name, location }");
  int i = 0;
  for (const auto& node : actions) {
    const std::string key = "actions[" + std::to_string(i++) + "]";
    if (!node.isMap()) throw keyError(path, key, "expected a map { name: ..., location: [x, y, z] }");
    TaskAction a;
    if (!node["name"].isString()) throw keyError(path, key + ".name", "is missing or not a string");
    a.name = static_cast<std::string>(node["name"]);
    const cv::FileNode loc = node["location"];
    if (!loc.isSeq() || loc.size() != 3) throw keyError(path, key + ".location", "expected a list of 3 numbers (mm)");
    for (int k = 0; k < 3; ++k) {
      if (!loc[k].isReal() && !loc[k].isInt()) throw keyError(path, key + ".location", "expected numbers");
      a.location[k] = static_cast<double>(loc[k]);
    }
    task.actions.push_back(a);
  }
  const cv::FileNode cycle = fs["cycle"];
  if (cycle.empty() || cycle.isNone()) throw keyError(path, "cycle", "is missing");
  if (!cycle.isSeq()) throw keyError(path, "cycle", "expected a list of action names");
  i = 0;
  for (const auto& node : cycle) {
    if (!node.isString()) throw keyError(path, "cycle[" + std::to_string(i) + "]", "expected an action name");
    task.cycle.push_back(static_cast<std::string>(node));
    ++i;
  }
  checkTask(task, path);
  return task;
}

void writeTask(const std::string& path, const Task& task) {
  checkTask(task, path);
  // Written by hand in the flow style of sequence-format.md (FileStorage reads it back).
  std::ostringstream out;
  out << "%YAML:1.0\n---\nactions:\n";
  // Locations to the micrometre: more digits only carry rounding noise.
  auto mm = [](double v) { return formatNumber(std::round(v * 1000.0) / 1000.0 + 0.0); };
  for (const auto& a : task.actions)
    out << "   - { name: " << a.name << ", location: [ " << mm(a.location.x()) << ", " << mm(a.location.y()) << ", "
        << mm(a.location.z()) << " ] }\n";
  out << "cycle: [ ";
  for (size_t i = 0; i < task.cycle.size(); ++i) out << (i ? ", " : "") << task.cycle[i];
  out << " ]\n";
  writeFileAtomic(path, out.str());
}

}  // namespace triact
