#include "core/recognition/model.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/csv.h"
#include "core/io/json_file.h"
#include "core/util/error.h"

namespace triact {

namespace fs = std::filesystem;

std::string transferStateName(const std::string& from, const std::string& to) { return "transfer:" + from + ">" + to; }

std::vector<HmmState> taskStates(const Task& task) {
  const auto classes = task.classNames();
  auto classOf = [&](const std::string& name) {
    for (size_t i = 0; i < classes.size(); ++i)
      if (classes[i] == name) return static_cast<int>(i);
    throw Error("task: cycle names an action it does not define: " + name);
  };
  std::vector<HmmState> states;
  const size_t n = task.cycle.size();
  for (size_t i = 0; i < n; ++i) {
    const std::string& a = task.cycle[i];
    const std::string& b = task.cycle[(i + 1) % n];
    states.push_back({a, classOf(a), static_cast<int>(2 * i + 1), 1.0});
    states.push_back({transferStateName(a, b), classOf(kTransfer), static_cast<int>((2 * i + 2) % (2 * n)), 1.0});
  }
  return states;
}

void saveModel(const std::string& dir, const RecognitionModel& m) {
  fs::create_directories(dir);
  nlohmann::json j;
  j["format"] = "triact-model";
  j["version"] = kModelVersion;
  j["window"] = m.window;
  j["classes"] = m.classNames();
  j["trained_from"] = m.trained_from;
  for (const auto& s : m.states)
    j["states"].push_back({{"name", s.name},
                           {"class", m.classNames()[s.class_index]},
                           {"duration_s", s.duration_s},
                           {"reach_mm", std::round(s.reach_mm * 10) / 10}});
  writeFileAtomic((fs::path(dir) / "model.json").string(), j.dump(2) + "\n");
  writeTask((fs::path(dir) / "task.yaml").string(), m.task);
  nlohmann::json refs = nlohmann::json::array();
  for (const auto& r : m.references) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : r.points)
      pts.push_back({std::round(p.x() * 10) / 10, std::round(p.y() * 10) / 10, std::round(p.z() * 10) / 10});
    nlohmann::json ref = {{"state", m.states[r.state].name},
                          {"sequence", r.sequence},
                          {"begin_frame", r.begin_frame},
                          {"end_frame", r.end_frame},
                          {"points", pts}};
    // Optional keys, written only when set: models without them read as before.
    if (!r.name.empty()) ref["name"] = r.name;
    if (r.recorded) ref["recorded"] = true;
    refs.push_back(std::move(ref));
  }
  writeFileAtomic((fs::path(dir) / "references.json").string(), refs.dump(1) + "\n");
  // OpenCV writes the forests itself: to temporary names, then renamed.
  const std::pair<const ForestClassifier*, const char*> forests[] = {
      {&m.classifiers.transfer, "transfer.yaml"}, {&m.classifiers.action, "action.yaml"}, {&m.classifiers.known, "known.yaml"}};
  for (const auto& [forest, name] : forests) {
    const fs::path final_path = fs::path(dir) / name;
    const fs::path tmp = fs::path(dir) / (std::string(".") + name + ".tmp.yaml");
    forest->save(tmp.string());
    fs::rename(tmp, final_path);
  }
}

RecognitionModel loadModel(const std::string& dir) {
  if (!fs::is_directory(dir)) throw fileError(dir, "is not a model folder (train one with: triact train SEQ... --model DIR)");
  RecognitionModel m;
  const std::string model_path = (fs::path(dir) / "model.json").string();
  if (!fs::exists(model_path)) throw fileError(model_path, "missing: not a model folder");
  const nlohmann::json j = readJsonFile(model_path);
  try {
    if (j.value("format", "") != "triact-model") throw keyError(model_path, "format", "expected \"triact-model\"");
    if (!j.contains("version") || !j["version"].is_number_integer())
      throw keyError(model_path, "version", "expected an integer");
    if (j["version"].get<int>() != kModelVersion)
      throw keyError(model_path, "version",
                     "is " + std::to_string(j["version"].get<int>()) + "; this Triact reads version " +
                         std::to_string(kModelVersion) + " (train the model again)");
    m.window = j.at("window").get<int>();
    if (m.window < 2 || m.window > 100) throw keyError(model_path, "window", "expected 2 to 100 time steps");
    m.trained_from = j.value("trained_from", std::vector<std::string>{});
    m.task = readTask((fs::path(dir) / "task.yaml").string());
    m.states = taskStates(m.task);
    const auto& states = j.at("states");
    if (!states.is_array() || states.size() != m.states.size())
      throw keyError(model_path, "states", "expected " + std::to_string(m.states.size()) + " states for task.yaml's cycle");
    for (size_t i = 0; i < m.states.size(); ++i) {
      if (states[i].at("name").get<std::string>() != m.states[i].name)
        throw keyError(model_path, "states", "state " + std::to_string(i) + " is " + states[i].at("name").get<std::string>() +
                                                 ", task.yaml's cycle gives " + m.states[i].name);
      m.states[i].duration_s = states[i].at("duration_s").get<double>();
      if (!(m.states[i].duration_s > 0.0)) throw keyError(model_path, "states", "expected durations > 0 s");
      m.states[i].reach_mm = states[i].at("reach_mm").get<double>();
      if (!(m.states[i].reach_mm >= 0.0)) throw keyError(model_path, "states", "expected reach_mm >= 0");
    }
  } catch (const nlohmann::json::exception& e) {
    throw fileError(model_path, std::string("malformed: ") + e.what());
  }
  const std::string refs_path = (fs::path(dir) / "references.json").string();
  const nlohmann::json refs = readJsonFile(refs_path);
  try {
    if (!refs.is_array()) throw fileError(refs_path, "expected an array of reference trajectories");
    for (const auto& r : refs) {
      ReferenceTrajectory t;
      const std::string state = r.at("state").get<std::string>();
      t.state = -1;
      for (size_t i = 0; i < m.states.size(); ++i)
        if (m.states[i].name == state) t.state = static_cast<int>(i);
      if (t.state < 0) throw fileError(refs_path, "a reference of state " + state + ", which the task does not have");
      t.sequence = r.value("sequence", "");
      t.begin_frame = r.at("begin_frame").get<int>();
      t.end_frame = r.at("end_frame").get<int>();
      t.name = r.value("name", "");
      t.recorded = r.value("recorded", false);
      for (const auto& p : r.at("points")) {
        if (!p.is_array() || p.size() != 3) throw fileError(refs_path, "expected points as [x, y, z]");
        t.points.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      }
      if (t.points.empty()) throw fileError(refs_path, "a reference of state " + state + " has no points");
      m.references.push_back(std::move(t));
    }
  } catch (const nlohmann::json::exception& e) {
    throw fileError(refs_path, std::string("malformed: ") + e.what());
  }
  for (size_t s = 0; s < m.states.size(); ++s) {
    bool any = false;
    for (const auto& r : m.references) any = any || r.state == static_cast<int>(s);
    if (!any) throw fileError(refs_path, "state " + m.states[s].name + " has no reference trajectory");
  }
  const int actions = static_cast<int>(m.task.actions.size());
  m.classifiers.transfer.load((fs::path(dir) / "transfer.yaml").string(), 2, featureCount(m.task, FeatureSet::kMotion));
  m.classifiers.action.load((fs::path(dir) / "action.yaml").string(), actions, featureCount(m.task, FeatureSet::kSpatial));
  m.classifiers.known.load((fs::path(dir) / "known.yaml").string(), 2, featureCount(m.task, FeatureSet::kSpatial));
  return m;
}

}  // namespace triact
