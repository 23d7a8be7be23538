#include "sim/world_model.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include "sim/scratch_dir.h"
#include "sim/sim_error.h"

namespace nodlab::sim {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string Where(const std::string& path, const XMLElement* e) {
  return path + ":" + std::to_string(e->GetLineNum());
}

// Elements that would give the world moving parts or its own physics settings.
void CheckStatic(const std::string& path, const XMLElement* e) {
  static const std::set<std::string> kForbidden = {"joint",    "freejoint", "actuator",
                                                   "tendon",   "equality",  "sensor",
                                                   "keyframe", "include",   "composite"};
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (kForbidden.count(c->Name())) {
      throw SimError(Where(path, c) + ": a world holds static geometry only; <" +
                     std::string(c->Name()) + "> is not allowed");
    }
    CheckStatic(path, c);
  }
}

// MuJoCo reads "nan" or "inf" as a number, only warning on stdout, and the flight then ends in a
// crash at a NaN position: refused here, naming the element and its attribute. Attributes that
// name things are skipped (a geom may be called "inf").
void CheckFinite(const std::string& path, const XMLElement* e) {
  static const std::set<std::string> kNames = {"name", "class",   "childclass", "file",  "material",
                                               "mesh", "texture", "hfield",     "joint", "body",
                                               "site", "geom",    "target",     "type",  "content"};
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    for (const tinyxml2::XMLAttribute* a = c->FirstAttribute(); a; a = a->Next()) {
      if (kNames.count(a->Name())) continue;
      std::istringstream tokens(a->Value());
      std::string token;
      while (tokens >> token) {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (*end == '\0' && !std::isfinite(v)) {
          throw SimError(Where(path, c) + ": <" + std::string(c->Name()) + "> " + a->Name() +
                         ": '" + token + "' is not a finite number");
        }
      }
    }
    CheckFinite(path, c);
  }
}

// Converts euler and axis-angle attributes from degrees to radians throughout.
void AnglesToRadians(XMLElement* e) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    for (const char* attr : {"euler", "axisangle"}) {
      const char* text = c->Attribute(attr);
      if (!text) continue;
      std::istringstream in(text);
      std::ostringstream out;
      out.precision(17);
      double v[4];
      int n = 0;
      while (n < 4 && in >> v[n]) ++n;
      const int first_angle = std::string(attr) == "euler" ? 0 : 3;
      for (int i = 0; i < n; ++i) {
        out << (i ? " " : "") << (i >= first_angle ? v[i] * M_PI / 180.0 : v[i]);
      }
      c->SetAttribute(attr, out.str().c_str());
    }
    AnglesToRadians(c);
  }
}

// Reads the world's <compiler>, returns the absolute mesh directory, and strips the settings the
// wrapper takes over.
std::string TakeOverCompiler(XMLElement* root, const fs::path& world_dir, bool* degrees) {
  fs::path mesh_dir = world_dir;
  *degrees = true;  // MuJoCo's default
  for (XMLElement* c = root->FirstChildElement("compiler"); c;
       c = c->NextSiblingElement("compiler")) {
    // meshdir wins over assetdir, as in MuJoCo.
    if (const char* dir = c->Attribute("assetdir")) mesh_dir = world_dir / dir;
    if (const char* dir = c->Attribute("meshdir")) mesh_dir = world_dir / dir;
    if (const char* angle = c->Attribute("angle")) *degrees = std::string(angle) != "radian";
    for (const char* attr : {"meshdir", "texturedir", "angle", "assetdir"})
      c->DeleteAttribute(attr);
  }
  return mesh_dir.lexically_normal().string();
}

void RemoveElements(XMLElement* root, const char* name) {
  while (XMLElement* e = root->FirstChildElement(name)) root->DeleteChild(e);
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw SimError(path.string() + ": cannot write the generated model");
}

void ParseFile(const std::string& path, const char* what, XMLDocument* doc) {
  if (!fs::is_regular_file(path))
    throw SimError(std::string(what) + " '" + path + "': no such file");
  if (doc->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw SimError(path + ":" + std::to_string(doc->ErrorLineNum()) + ": " + doc->ErrorStr());
  }
  if (!doc->RootElement() || std::string(doc->RootElement()->Name()) != "mujoco") {
    throw SimError(path + ": not an MJCF file (its root element is not <mujoco>)");
  }
}

XMLElement* FindNamed(XMLElement* e, const char* tag, const std::string& name) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == tag && c->Attribute("name", name.c_str())) return c;
    if (XMLElement* found = FindNamed(c, tag, name)) return found;
  }
  return nullptr;
}

void SetServoAxis(const std::string& path, XMLDocument* vehicle, ServoAxis axis) {
  XMLElement* joint = FindNamed(vehicle->RootElement(), "joint", "uav_servo");
  if (!joint) throw SimError(path + ": no hinge joint named 'uav_servo' (the LiDAR servo)");
  // The LiDAR body's frame is the sensor's: y is the pitch axis, x the beam at step 540.
  joint->SetAttribute("axis", axis == ServoAxis::kNod ? "0 1 0" : "1 0 0");
}

}  // namespace

WorldModel WorldModel::Load(const std::string& world_path, const std::string& vehicle_path,
                            ServoAxis servo_axis) {
  const fs::path world = fs::absolute(world_path).lexically_normal();
  XMLDocument doc;
  ParseFile(world.string(), "world", &doc);
  XMLElement* root = doc.RootElement();
  CheckStatic(world.string(), root);
  CheckFinite(world.string(), root);
  bool degrees = true;
  const std::string mesh_dir = TakeOverCompiler(root, world.parent_path(), &degrees);
  if (degrees) AnglesToRadians(root);
  for (const char* settings : {"option", "size", "visual", "statistic"}) {
    RemoveElements(root, settings);
  }

  // The generated model files live only for the load.
  const std::optional<ScratchDir> scratch = ScratchDir::Create("nodlab-model");
  if (!scratch) throw SimError("cannot create a temporary directory for the model");
  tinyxml2::XMLPrinter world_text;
  doc.Print(&world_text);
  WriteFile(scratch->path() / "world.xml", world_text.CStr());
  XMLDocument vehicle;
  ParseFile(fs::absolute(vehicle_path).string(), "vehicle model", &vehicle);
  CheckFinite(fs::absolute(vehicle_path).string(), vehicle.RootElement());
  SetServoAxis(fs::absolute(vehicle_path).string(), &vehicle, servo_axis);
  tinyxml2::XMLPrinter vehicle_text;
  vehicle.Print(&vehicle_text);
  WriteFile(scratch->path() / "vehicle.xml", vehicle_text.CStr());
  WriteFile(scratch->path() / "model.xml",
            "<mujoco model=\"nodlab\">\n  <compiler angle=\"radian\" meshdir=\"" + mesh_dir +
                "\" texturedir=\"" + mesh_dir +
                "\"/>\n  <include file=\"world.xml\"/>\n  <include file=\"vehicle.xml\"/>\n"
                "</mujoco>\n");

  char error[1024] = "";
  mjModel* model =
      mj_loadXML((scratch->path() / "model.xml").c_str(), nullptr, error, sizeof(error));
  if (!model) {
    std::string message(error);
    for (char& ch : message) {
      if (ch == '\n') ch = ' ';
    }
    throw SimError("world '" + world.string() + "': MuJoCo cannot load it: " + message);
  }
  WorldModel result(model, world.string());
  return result;
}

}  // namespace nodlab::sim
