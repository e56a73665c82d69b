#include "models/srdf_group.hpp"

#include <tinyxml.h>

#include <map>

#include "core/error.hpp"
#include "models/urdf_reading.hpp"

namespace jetddp {

namespace {

struct VirtualJoint {
  std::string type, child_link;
};

const char* attribute(const TiXmlElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value != nullptr ? value : "";
}

class GroupReader {
 public:
  GroupReader(const TiXmlElement* robot, std::string source) : source_(std::move(source)) {
    for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string tag = e->Value();
      if (tag == "group") groups_[attribute(e, "name")] = e;
      if (tag == "virtual_joint")
        virtual_joints_[attribute(e, "name")] = {attribute(e, "type"), attribute(e, "child_link")};
    }
  }

  SrdfGroup read(const std::string& name) {
    SrdfGroup out;
    out.name = name;
    expand(name, out, {});
    return out;
  }

 private:
  void expand(const std::string& name, SrdfGroup& out, std::vector<std::string> open) {
    const auto it = groups_.find(name);
    require(it != groups_.end(), "SRDF ", source_, ": no group '", name, "'");
    for (const std::string& g : open)
      require(g != name, "SRDF ", source_, ": group '", name, "' contains itself");
    open.push_back(name);
    for (const TiXmlElement* e = it->second->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string tag = e->Value();
      const std::string member = attribute(e, "name");
      if (tag == "group") {
        expand(member, out, open);
      } else if (tag == "joint") {
        require(!member.empty(), "SRDF ", source_, ": group '", name,
                "' has a <joint> without a name");
        addJoint(name, member, out);
      } else {
        throw InvalidInput(concat("SRDF ", source_, ": group '", name, "' has a <", tag,
                                  "> member; only <joint> and <group> members are supported"));
      }
    }
  }

  void addJoint(const std::string& group, const std::string& joint, SrdfGroup& out) {
    for (const std::string& j : out.joints)
      require(j != joint, "SRDF ", source_, ": group '", group, "' lists joint '", joint,
              "' twice");
    const auto v = virtual_joints_.find(joint);
    if (v == virtual_joints_.end()) {
      out.joints.push_back(joint);
      return;
    }
    require(v->second.type == "floating", "SRDF ", source_, ": virtual joint '", joint,
            "' has type '", v->second.type, "'; only floating virtual joints are supported");
    require(out.floating_joint.empty() || out.floating_joint == joint, "SRDF ", source_,
            ": group '", group, "' has two floating bases ('", out.floating_joint, "', '", joint,
            "')");
    require(!v->second.child_link.empty(), "SRDF ", source_, ": virtual joint '", joint,
            "' has no child_link");
    out.floating_joint = joint;
    out.floating_link = v->second.child_link;
  }

  std::string source_;
  std::map<std::string, const TiXmlElement*> groups_;
  std::map<std::string, VirtualJoint> virtual_joints_;
};

}  // namespace

SrdfGroup readSrdfGroup(const std::string& path, const std::string& group) {
  return parseSrdfGroup(readModelFile("SRDF", path), path, group);
}

SrdfGroup parseSrdfGroup(const std::string& xml, const std::string& source,
                         const std::string& group) {
  const std::string not_text = invalidXmlText(xml);
  require(not_text.empty(), "SRDF ", source, ": not UTF-8 text (", not_text, ")");
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  // TinyXML knows no line for errors at the end of the text (row 0).
  require(!doc.Error(), "SRDF ", source, ": malformed XML",
          doc.ErrorRow() > 0 ? concat(" at line ", doc.ErrorRow()) : std::string(), ": ",
          doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  require(robot != nullptr && std::string(robot->Value()) == "robot", "SRDF ", source,
          ": the root element is not <robot>");
  return GroupReader(robot, source).read(group);
}

}  // namespace jetddp
