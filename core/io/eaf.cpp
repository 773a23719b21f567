#include "core/io/eaf.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <pugixml.hpp>

#include "core/io/csv.h"
#include "core/util/error.h"

namespace triact {

FrameClock::FrameClock(std::vector<int> frames, std::vector<double> times_ms)
    : frames_(std::move(frames)), times_(std::move(times_ms)) {
  if (frames_.empty()) throw Error("frame clock: no frames");
  if (frames_.size() != times_.size()) throw Error("frame clock: one time per frame expected");
  for (size_t i = 1; i < frames_.size(); ++i)
    if (frames_[i] <= frames_[i - 1] || times_[i] <= times_[i - 1])
      throw Error("frame clock: frames and times must increase strictly");
}

double FrameClock::period() const {
  if (frames_.size() < 2) return 1000.0 / 14.0;  // the sensor's rate when nothing says otherwise
  return (times_.back() - times_.front()) / (frames_.back() - frames_.front());
}

double FrameClock::timeOf(int frame) const {
  if (frame <= frames_.front()) return times_.front() + (frame - frames_.front()) * period();
  if (frame >= frames_.back()) return times_.back() + (frame - frames_.back()) * period();
  const size_t i = std::upper_bound(frames_.begin(), frames_.end(), frame) - frames_.begin();  // frames_[i] > frame
  const double u = double(frame - frames_[i - 1]) / (frames_[i] - frames_[i - 1]);
  return times_[i - 1] + u * (times_[i] - times_[i - 1]);
}

int FrameClock::frameAt(double time_ms) const {
  double f;
  if (time_ms <= times_.front()) {
    f = frames_.front() + (time_ms - times_.front()) / period();
  } else if (time_ms >= times_.back()) {
    f = frames_.back() + (time_ms - times_.back()) / period();
  } else {
    const size_t i = std::upper_bound(times_.begin(), times_.end(), time_ms) - times_.begin();
    const double u = (time_ms - times_[i - 1]) / (times_[i] - times_[i - 1]);
    f = frames_[i - 1] + u * (frames_[i] - frames_[i - 1]);
  }
  return std::max(0, static_cast<int>(std::lround(f)));
}

void writeEaf(const std::string& path, const std::vector<EafTier>& tiers, const FrameClock& clock, const Task& task,
              const std::string& media_file) {
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  auto root = doc.append_child("ANNOTATION_DOCUMENT");
  root.append_attribute("AUTHOR") = "triact";
  root.append_attribute("FORMAT") = "3.0";
  root.append_attribute("VERSION") = "3.0";
  root.append_attribute("xmlns:xsi") = "http://www.w3.org/2001/XMLSchema-instance";
  root.append_attribute("xsi:noNamespaceSchemaLocation") = "http://www.mpi.nl/tools/elan/EAFv3.0.xsd";
  auto header = root.append_child("HEADER");
  header.append_attribute("MEDIA_FILE") = media_file.c_str();
  header.append_attribute("TIME_UNITS") = "milliseconds";

  // One time slot per distinct time, shared by touching segments and by tiers.
  std::map<long long, std::string> slots;
  auto slotOf = [&](int frame) -> std::string {
    const long long ms = std::llround(clock.timeOf(frame));
    auto it = slots.find(ms);
    if (it == slots.end()) it = slots.emplace(ms, "").first;
    return std::to_string(ms);
  };
  for (const auto& tier : tiers) {
    checkLabels(tier.segments, task, path + ": tier '" + tier.name + "'");
    for (const auto& s : tier.segments) {
      slotOf(s.begin_frame);
      slotOf(s.end_frame + 1);
    }
  }
  auto time_order = root.append_child("TIME_ORDER");
  int slot_number = 0;
  for (auto& [ms, id] : slots) {
    id = "ts" + std::to_string(++slot_number);
    auto slot = time_order.append_child("TIME_SLOT");
    slot.append_attribute("TIME_SLOT_ID") = id.c_str();
    slot.append_attribute("TIME_VALUE") = static_cast<long long>(ms);
  }
  auto slotId = [&](int frame) { return slots.at(std::llround(clock.timeOf(frame))); };
  int annotation_number = 0;
  for (const auto& tier : tiers) {
    auto t = root.append_child("TIER");
    t.append_attribute("LINGUISTIC_TYPE_REF") = "action";
    t.append_attribute("TIER_ID") = tier.name.c_str();
    for (const auto& s : tier.segments) {
      auto a = t.append_child("ANNOTATION").append_child("ALIGNABLE_ANNOTATION");
      a.append_attribute("ANNOTATION_ID") = ("a" + std::to_string(++annotation_number)).c_str();
      a.append_attribute("TIME_SLOT_REF1") = slotId(s.begin_frame).c_str();
      a.append_attribute("TIME_SLOT_REF2") = slotId(s.end_frame + 1).c_str();
      a.append_child("ANNOTATION_VALUE").text() = s.action.c_str();
    }
  }
  auto type = root.append_child("LINGUISTIC_TYPE");
  type.append_attribute("GRAPHIC_REFERENCES") = "false";
  type.append_attribute("LINGUISTIC_TYPE_ID") = "action";
  type.append_attribute("TIME_ALIGNABLE") = "true";
  std::ostringstream out;
  doc.save(out, "    ");
  writeFileAtomic(path, out.str());
}

std::vector<EafTier> readEaf(const std::string& path, const FrameClock& clock, const Task& task) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, "cannot be read");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto lineOf = [&](ptrdiff_t offset) {
    if (offset < 0) return 0;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min<size_t>(offset, text.size()), '\n'));
  };
  auto error = [&](const pugi::xml_node& node, const std::string& message) {
    return lineError(path, lineOf(node.offset_debug()), message);
  };
  pugi::xml_document doc;
  const auto parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) throw lineError(path, lineOf(parsed.offset), std::string("is not well-formed XML: ") + parsed.description());
  const auto root = doc.child("ANNOTATION_DOCUMENT");
  if (!root) throw fileError(path, "is not an ELAN file (no ANNOTATION_DOCUMENT element)");
  const auto header = root.child("HEADER");
  if (header && header.attribute("TIME_UNITS") && std::string(header.attribute("TIME_UNITS").value()) != "milliseconds")
    throw error(header, std::string("TIME_UNITS '") + header.attribute("TIME_UNITS").value() +
                            "' is not supported; expected milliseconds");

  std::map<std::string, long long> slots;
  for (const auto& slot : root.child("TIME_ORDER").children("TIME_SLOT")) {
    const std::string id = slot.attribute("TIME_SLOT_ID").value();
    if (id.empty()) throw error(slot, "TIME_SLOT without TIME_SLOT_ID");
    // A slot without TIME_VALUE is unaligned; only annotations that use it are an error.
    if (!slot.attribute("TIME_VALUE")) continue;
    const std::string value = slot.attribute("TIME_VALUE").value();
    char* end = nullptr;
    const long long ms = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || ms < 0)
      throw error(slot, "TIME_VALUE '" + value + "' of " + id + " is not a time in ms");
    slots[id] = ms;
  }

  std::vector<EafTier> tiers;
  for (const auto& tier : root.children("TIER")) {
    EafTier t;
    t.name = tier.attribute("TIER_ID").value();
    if (t.name.empty()) throw error(tier, "TIER without TIER_ID");
    for (const auto& annotation : tier.children("ANNOTATION")) {
      const auto a = annotation.child("ALIGNABLE_ANNOTATION");
      if (!a) throw error(annotation, "tier '" + t.name + "': only time-aligned annotations (ALIGNABLE_ANNOTATION) are supported");
      auto time = [&](const char* attribute) {
        const std::string ref = a.attribute(attribute).value();
        if (ref.empty()) throw error(a, std::string("annotation without ") + attribute);
        auto it = slots.find(ref);
        if (it == slots.end()) throw error(a, std::string(attribute) + " '" + ref + "' is no time slot with a TIME_VALUE");
        return it->second;
      };
      const long long begin_ms = time("TIME_SLOT_REF1"), end_ms = time("TIME_SLOT_REF2");
      if (end_ms <= begin_ms)
        throw error(a, "annotation ends (" + std::to_string(end_ms) + " ms) before it begins (" + std::to_string(begin_ms) + " ms)");
      std::string value = a.child_value("ANNOTATION_VALUE");
      value.erase(0, value.find_first_not_of(" \t\r\n"));
      value.erase(value.find_last_not_of(" \t\r\n") + 1);
      Segment s{clock.frameAt(begin_ms), clock.frameAt(end_ms) - 1, value};
      if (s.end_frame < s.begin_frame) s.end_frame = s.begin_frame;  // shorter than a frame
      try {
        checkLabels({s}, task, "");
      } catch (const Error&) {
        std::string names;
        for (const auto& n : task.classNames()) names += (names.empty() ? "" : ", ") + n;
        throw error(a, "tier '" + t.name + "': '" + value + "' is no action of the task; expected one of " + names);
      }
      if (!t.segments.empty() && s.begin_frame <= t.segments.back().end_frame)
        throw error(a, "tier '" + t.name + "': annotation at " + std::to_string(begin_ms) +
                           " ms overlaps or comes before the one before it");
      t.segments.push_back(s);
    }
    tiers.push_back(std::move(t));
  }
  if (tiers.empty()) throw fileError(path, "has no TIER");
  return tiers;
}

}  // namespace triact
