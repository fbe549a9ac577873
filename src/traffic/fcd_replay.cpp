#include "traffic/fcd_replay.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "traffic/bridge_geometry.hpp"
#include "traffic/xml_scan.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shm::traffic {

namespace {

// SUMO 1.15 vClass default sizes, for vTypes that name a class but no size.
VehicleSize classDefault(std::string_view vclass) {
  if (vclass == "delivery") return {6.5, 2.16};
  if (vclass == "truck") return {7.1, 2.4};
  if (vclass == "trailer") return {16.5, 2.55};
  if (vclass == "bus") return {12.0, 2.5};
  if (vclass == "coach") return {14.0, 2.6};
  if (vclass == "motorcycle") return {2.2, 0.9};
  if (vclass == "moped") return {2.1, 0.8};
  if (vclass == "bicycle") return {1.6, 0.65};
  return {5.0, 1.8};
}

}  // namespace

std::map<std::string, VehicleSize> readVehicleSizes(const std::vector<std::string>& files) {
  std::map<std::string, VehicleSize> sizes{{"DEFAULT_VEHTYPE", {5.0, 1.8}}};
  for (const auto& file : files) {
    const std::string text = core::readInputFile(file, "fcd", core::kMaxFcdBytes);
    XmlScanner scan(text);
    XmlTag tag;
    try {
      while (scan.next(tag)) {
        if (tag.closing || tag.name != "vType") continue;
        VehicleSize s = classDefault(tag.attr("vClass").value_or("passenger"));
        if (auto l = tag.attr("length")) s.length = parseNumber(*l, "vType length", "fcd");
        if (auto w = tag.attr("width")) s.width = parseNumber(*w, "vType width", "fcd");
        sizes[xmlUnescape(tag.attr("id").value_or(""))] = s;
      }
    } catch (const core::Error& e) {
      throw core::Error("fcd", "'" + file + "': " + e.what());
    }
  }
  return sizes;
}

void writeVehicleSizes(const std::string& path, const std::map<std::string, VehicleSize>& sizes) {
  std::ostringstream x;
  x.precision(10);
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- vehicle sizes for the FCD file next to this one -->\n"
    << "<additional>\n";
  for (const auto& [id, s] : sizes)
    x << "    <vType id=\"" << xmlEscape(id) << "\" length=\"" << s.length << "\" width=\"" << s.width << "\"/>\n";
  x << "</additional>\n";
  std::ofstream out(path, std::ios::binary);
  out << x.str();
  out.close();
  if (!out) throw core::Error("traffic", "cannot write '" + path + "'");
}

std::string vehicleSizesPath(const std::string& fcd) { return fcd + ".vtypes.xml"; }

FcdReplay::FcdReplay(const std::string& fcd, const core::BridgeGeometry& deck, double warmup_s,
                     std::vector<std::string> type_files)
    : path_(fcd), warmup_(warmup_s) {
  // The sidecar is read when it is there: a plain FCD file of SUMO's default type needs none.
  if (type_files.empty() && std::filesystem::exists(vehicleSizesPath(fcd))) type_files.push_back(vehicleSizesPath(fcd));
  const auto sizes = readVehicleSizes(type_files);
  const std::string text = core::readInputFile(fcd, "traffic.fcd_input", core::kMaxFcdBytes);
  XmlScanner scan(text);
  XmlTag tag;
  const auto here = [&] { return fcd + ":" + std::to_string(scan.line()) + ": "; };
  const auto number = [&](std::string_view text, const char* key) {
    try {
      return parseNumber(text, key, "fcd");
    } catch (const core::Error&) {
      throw core::Error("fcd", here() + key + " '" + std::string(text) + "' is not a number");
    }
  };
  try {
    while (scan.next(tag)) {
      if (tag.closing) continue;
      if (tag.name == "timestep") {
        const auto t = tag.attr("time");
        if (!t) throw core::Error("fcd", here() + "<timestep> without time");
        const double time = number(*t, "time");
        if (!frames_.empty() && !(time > frames_.back().time))
          throw core::Error("fcd", here() + "timestep " + std::string(*t) + " s does not follow " +
                                       std::to_string(frames_.back().time) + " s (timesteps must increase)");
        frames_.push_back({time, {}});
      } else if (tag.name == "vehicle" && !frames_.empty()) {
        Footprint f;
        f.id = xmlUnescape(tag.attr("id").value_or(""));
        f.type = xmlUnescape(tag.attr("type").value_or("DEFAULT_VEHTYPE"));
        const auto size = sizes.find(f.type);
        if (size == sizes.end())
          throw core::Error("fcd", "vehicle type '" + f.type + "' has no size: give the route file that defines it");
        const auto num = [&](const char* key) {
          const auto v = tag.attr(key);
          if (!v) throw core::Error("fcd", here() + "vehicle without " + key);
          return number(*v, key);
        };
        f.box = footprintFromSumo(num("x"), num("y"), num("angle"), size->second.length, size->second.width, deck.frame);
        f.speed_mps = tag.attr("speed") ? num("speed") : 0.0;
        if (overlapsDeck(f.box, deck)) frames_.back().footprints.push_back(std::move(f));
      }
    }
  } catch (const core::Error& e) {
    if (e.where() == "fcd") throw;
    throw core::Error("fcd", "'" + fcd + "': " + e.what());
  }
  if (frames_.size() >= 2) step_ = frames_[1].time - frames_[0].time;
  if (!(step_ > 0.0)) throw core::Error("fcd", "'" + fcd + "' has timesteps out of order");
  while (current_ < frames_.size() && frames_[current_].time + step_ < warmup_ - 0.5 * step_) ++current_;
  if (current_ == frames_.size())
    throw core::Error("fcd", "'" + fcd + "' ends before the warm-up of " + std::to_string(warmup_s) + " s");
}

void FcdReplay::advance(double seconds) {
  const double target = frames_[current_].time + double(stepsFor(seconds, step_)) * step_;
  size_t i = current_;
  while (i < frames_.size() && frames_[i].time < target - 0.5 * step_) ++i;
  if (i == frames_.size())
    throw RecordingEnded("fcd", "'" + path_ + "' ends at " + std::to_string(frames_.back().time + step_ - warmup_) +
                                 " s after warm-up, the run needs " + std::to_string(target + step_ - warmup_) + " s");
  current_ = i;
}

}  // namespace shm::traffic
