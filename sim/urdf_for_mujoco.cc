#include "sim/urdf_for_mujoco.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/urdf_shape.h"
#include "sim/mesh_convert.h"

namespace augtask {
namespace {

using sim_files::BaseName;
using sim_files::DirName;
using sim_files::IsDir;
using sim_files::IsFile;
using tinyxml2::XMLElement;

std::vector<double> ParseXyz(const XMLElement* origin) {
  std::vector<double> xyz = {0.0, 0.0, 0.0};
  const char* text = origin != nullptr ? origin->Attribute("xyz") : nullptr;
  if (text != nullptr) {
    std::stringstream in(text);
    in >> xyz[0] >> xyz[1] >> xyz[2];
  }
  return xyz;
}

std::string Format(double a, double b, double c) {
  std::ostringstream out;
  out.precision(9);
  out << a << " " << b << " " << c;
  return out.str();
}

// Adds <visual> cylinder + spheres from the link's origin to `to` (the link frame), radius r.
void AddCapsule(tinyxml2::XMLDocument* doc, XMLElement* link, const std::vector<double>& to,
                double r) {
  const double len = std::sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
  auto visual = [&](const std::string& xyz, const std::string& rpy) {
    XMLElement* v = doc->NewElement("visual");
    XMLElement* o = doc->NewElement("origin");
    o->SetAttribute("xyz", xyz.c_str());
    o->SetAttribute("rpy", rpy.c_str());
    v->InsertEndChild(o);
    XMLElement* g = doc->NewElement("geometry");
    v->InsertEndChild(g);
    link->InsertEndChild(v);
    return g;
  };
  XMLElement* sphere = doc->NewElement("sphere");
  sphere->SetAttribute("radius", r);
  visual(Format(0, 0, 0), Format(0, 0, 0))->InsertEndChild(sphere);
  if (len < 1e-4) return;
  // A cylinder along z rotated onto the segment: R = Rz(yaw) Ry(pitch) takes z to to/len.
  const double pitch = std::acos(std::clamp(to[2] / len, -1.0, 1.0));
  const double yaw = std::atan2(to[1], to[0]);
  XMLElement* cylinder = doc->NewElement("cylinder");
  cylinder->SetAttribute("radius", r);
  cylinder->SetAttribute("length", len);
  visual(Format(to[0] / 2, to[1] / 2, to[2] / 2), Format(0, pitch, yaw))->InsertEndChild(cylinder);
  XMLElement* end = doc->NewElement("sphere");
  end->SetAttribute("radius", r);
  visual(Format(to[0], to[1], to[2]), Format(0, 0, 0))->InsertEndChild(end);
}

// Whether a converted mesh file gives its materials colours.
bool HasColors(const std::string& file) {
  for (const MeshPart& part : ConvertMeshParts(file)) {
    if (part.has_color) return true;
  }
  return false;
}

// The visual `v` (a converted mesh, `file`) as one visual per material of the file, each with
// its part's mesh and the material's colour (the file's colours win over the URDF's material,
// as in RViz), inserted after `v` in `link`; their meshes added to `meshes`.
void DrawPartsInTheirColors(tinyxml2::XMLDocument* doc, XMLElement* link, XMLElement* v,
                            const std::string& file, std::vector<MujocoUrdf::Mesh>* meshes) {
  const std::vector<MeshPart>& parts = ConvertMeshParts(file);
  XMLElement* after = v;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string name = "mesh" + std::to_string(meshes->size()) + "_part" +
                             std::to_string(k) + "_" + BaseName(file) + ".stl";
    meshes->push_back({name, file, static_cast<int>(k)});
    XMLElement* part = v->DeepClone(doc)->ToElement();
    part->FirstChildElement("geometry")->FirstChildElement("mesh")->SetAttribute("filename",
                                                                                   name.c_str());
    while (XMLElement* m = part->FirstChildElement("material")) part->DeleteChild(m);
    if (parts[k].has_color) {
      XMLElement* material = doc->NewElement("material");
      material->SetAttribute("name", ("augtask_" + name).c_str());
      XMLElement* color = doc->NewElement("color");
      const float* c = parts[k].rgba;
      color->SetAttribute("rgba", (std::to_string(c[0]) + " " + std::to_string(c[1]) + " " +
                                   std::to_string(c[2]) + " " + std::to_string(c[3])).c_str());
      material->InsertEndChild(color);
      part->InsertEndChild(material);
    }
    link->InsertAfterChild(after, part);
    after = part;
  }
}

}  // namespace

MujocoUrdf PrepareUrdfForMujoco(const std::string& urdf_path,
                                const std::vector<std::string>& package_path,
                                const std::vector<std::string>& chain_joints) {
  auto fail = [&](const std::string& problem) -> void {
    throw std::runtime_error(urdf_path + ": " + problem);
  };
  const std::string text = ReadUrdfFile(urdf_path);  // bounded, shape pre-scanned
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    fail(std::string("cannot read it as XML: ") + doc.ErrorStr());
  }
  XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) fail("no <robot> element: not a URDF");

  // What MuJoCo cannot simulate here.
  std::map<std::string, std::vector<std::vector<double>>> child_origins;  // link -> joint origins
  std::vector<XMLElement*> mimic_joints;
  for (XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "?";
    const std::string type = j->Attribute("type") ? j->Attribute("type") : "";
    if (type == "floating" || type == "planar") {
      fail("joint '" + name + "' is " + type +
           ": only fixed, revolute, continuous and prismatic "
           "joints are supported (a floating base is not)");
    }
    if (j->FirstChildElement("mimic") != nullptr) mimic_joints.push_back(j);
    const XMLElement* parent = j->FirstChildElement("parent");
    if (parent != nullptr && parent->Attribute("link")) {
      child_origins[parent->Attribute("link")].push_back(ParseXyz(j->FirstChildElement("origin")));
    }
  }

  // Branches off the chain: their movable joints become fixed (held at zero).
  MujocoUrdf out;
  if (!chain_joints.empty()) {
    for (XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const std::string type = j->Attribute("type") ? j->Attribute("type") : "";
      const std::string name = j->Attribute("name") ? j->Attribute("name") : "?";
      if (type != "revolute" && type != "continuous" && type != "prismatic") continue;
      if (std::find(chain_joints.begin(), chain_joints.end(), name) != chain_joints.end()) continue;
      j->SetAttribute("type", "fixed");
      out.frozen_joints.push_back(name);
    }
  }
  // Mimic joints (a gripper's second finger): off the chain they are held fixed like the rest of
  // their branch, the <mimic> tag dropped with the motion; on the chain (or with no chain given)
  // the controller could not command them.
  for (XMLElement* j : mimic_joints) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "?";
    const bool frozen = std::find(out.frozen_joints.begin(), out.frozen_joints.end(), name) !=
                        out.frozen_joints.end();
    const bool fixed = j->Attribute("type") && std::string(j->Attribute("type")) == "fixed";
    if (chain_joints.empty() && !fixed) {
      fail("joint '" + name + "' is a mimic joint: mimic joints are supported only off the " +
           "base-to-tip chain (where they are held fixed)");
    }
    if (!frozen && !fixed) {
      fail("joint '" + name + "' is a mimic joint on the base-to-tip chain: the controller " +
           "commands every chain joint itself, so a joint that follows another is not supported");
    }
    j->DeleteChild(j->FirstChildElement("mimic"));
  }

  // The <mujoco> extension: keep the URDF's compiler settings, add what the chain needs.
  XMLElement* mujoco = robot->FirstChildElement("mujoco");
  if (mujoco == nullptr) {
    mujoco = doc.NewElement("mujoco");
    robot->InsertFirstChild(mujoco);
  }
  XMLElement* compiler = mujoco->FirstChildElement("compiler");
  if (compiler == nullptr) {
    compiler = doc.NewElement("compiler");
    mujoco->InsertFirstChild(compiler);
  }
  compiler->SetAttribute("fusestatic", "false");
  compiler->SetAttribute("discardvisual", "false");
  if (!compiler->Attribute("boundmass")) compiler->SetAttribute("boundmass", "1e-4");
  if (!compiler->Attribute("boundinertia")) compiler->SetAttribute("boundinertia", "1e-8");
  // A meshdir of the URDF's own <mujoco> block is where MuJoCo would look for each mesh's file
  // name: kept as a last place to look; the meshes then go by unique names in the VFS.
  std::string meshdir;
  if (const char* dir = compiler->Attribute("meshdir")) {
    meshdir = dir[0] == '/' ? dir : DirName(urdf_path) + "/" + dir;
  }
  compiler->DeleteAttribute("meshdir");

  // Meshes: resolve each; a missing one goes, and its link is drawn as capsules.
  std::map<std::string, std::string> vfs_name_of;  // file on disk -> its name in the VFS
  std::set<std::string> links_to_draw;
  for (XMLElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    for (const char* kind : {"visual", "collision"}) {
      for (XMLElement* v = link->FirstChildElement(kind); v;) {
        XMLElement* next = v->NextSiblingElement(kind);
        XMLElement* geometry = v->FirstChildElement("geometry");
        XMLElement* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
        if (mesh != nullptr) {
          const std::string ref = mesh->Attribute("filename") ? mesh->Attribute("filename") : "";
          ResolvedMesh found = ResolveMesh(ref, urdf_path, package_path);
          if (found.file.empty() && !meshdir.empty() && IsFile(meshdir + "/" + BaseName(ref))) {
            found = {meshdir + "/" + BaseName(ref), ""};
          }
          bool convert = false;
          if (!found.file.empty() && !MujocoReadsMesh(found.file)) {
            convert = true;
            try {
              ConvertMeshToStl(found.file);  // cached: LoadMujocoModel takes it from there
            } catch (const std::runtime_error& e) {
              found = {"", CanConvertMesh(found.file) ? e.what() : "a format neither MuJoCo 2.2 "
                                                                   "nor assimp reads"};
            }
          }
          const std::string file = found.file;
          if (file.empty()) {
            if (std::find(out.missing_meshes.begin(), out.missing_meshes.end(), ref) ==
                out.missing_meshes.end()) {
              out.missing_meshes.push_back(ref);
              out.missing_why.push_back(found.problem);
            }
            if (std::string(kind) == "visual") links_to_draw.insert(link->Attribute("name"));
            link->DeleteChild(v);
          } else if (convert && std::string(kind) == "visual" && HasColors(file)) {
            DrawPartsInTheirColors(&doc, link, v, file, &out.meshes);
            link->DeleteChild(v);
          } else {
            auto named = vfs_name_of.find(file);
            if (named == vfs_name_of.end()) {
              const std::string name = "mesh" + std::to_string(out.meshes.size()) + "_" +
                                       BaseName(file) + (convert ? ".stl" : "");
              named = vfs_name_of.emplace(file, name).first;
              out.meshes.push_back({name, file});
            }
            mesh->SetAttribute("filename", named->second.c_str());
          }
        }
        v = next;
      }
    }
  }
  // Capsules for the links that lost their mesh: to each child joint, size from the segment.
  for (XMLElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (name == nullptr || !links_to_draw.count(name)) continue;
    const auto& children = child_origins[name];
    double longest = 0.0;
    for (const auto& d : children) longest = std::max(longest, std::hypot(d[0], d[1], d[2]));
    const double r = std::clamp(0.12 * longest, 0.015, 0.05);
    if (children.empty()) AddCapsule(&doc, link, {0, 0, 0}, r);
    for (const auto& d : children) AddCapsule(&doc, link, d, r);
  }

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  return out;
}

}  // namespace augtask
