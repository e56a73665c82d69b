#include "view/scene_reader.hpp"

#include <cmath>

#include "core/error.hpp"

namespace jetddp {

namespace {

// Reads one object's fields, naming them as path.field in messages.
class Fields {
 public:
  Fields(const JsonValue& object, std::string path) : json_(object), path_(std::move(path)) {
    json_.members(path_);
  }
  const JsonValue* find(const std::string& key) const { return json_.find(key); }
  std::string name(const std::string& key) const { return path_ + "." + key; }

  double number(const std::string& key, double fallback) const {
    const JsonValue* v = find(key);
    return v ? v->number(name(key)) : fallback;
  }
  int index(const std::string& key, int fallback) const {
    const JsonValue* v = find(key);
    if (!v) return fallback;
    return integer(*v, name(key));
  }
  static int integer(const JsonValue& v, const std::string& what) {
    const double x = v.number(what);
    require(std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e9, what,
            ": expected an integer, got ", x);
    return static_cast<int>(x);
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    const JsonValue* v = find(key);
    return v ? v->string(name(key)) : fallback;
  }
  bool flag(const std::string& key, bool fallback) const {
    const JsonValue* v = find(key);
    return v ? v->boolean(name(key)) : fallback;
  }
  Eigen::Vector3d vector(const std::string& key, const Eigen::Vector3d& fallback) const {
    const JsonValue* v = find(key);
    return v ? vector3(*v, name(key)) : fallback;
  }
  static Eigen::Vector3d vector3(const JsonValue& v, const std::string& what) {
    const auto& items = v.array(what);
    require(items.size() == 3, what, ": expected 3 numbers, got ", items.size());
    return {items[0].number(what + "[0]"), items[1].number(what + "[1]"),
            items[2].number(what + "[2]")};
  }
  const std::vector<JsonValue>& list(const std::string& key) const {
    static const std::vector<JsonValue> none;
    const JsonValue* v = find(key);
    return v ? v->array(name(key)) : none;
  }
  const std::string& path() const { return path_; }

 private:
  const JsonValue& json_;
  std::string path_;
};

std::string item(const std::string& list, std::size_t i) { return concat(list, "[", i, "]"); }

SceneJoint::Type jointType(const std::string& name, const std::string& what) {
  for (auto t : {SceneJoint::Type::Fixed, SceneJoint::Type::Revolute, SceneJoint::Type::Prismatic,
                 SceneJoint::Type::Planar, SceneJoint::Type::FloatingRpy,
                 SceneJoint::Type::FloatingQuaternion})
    if (name == to_string(t)) return t;
  throw InvalidInput(concat(what, ": unknown joint type '", name,
                            "' (expected fixed, revolute, prismatic, planar, floating_rpy or "
                            "floating_quaternion)"));
}

}  // namespace

Scene sceneFromJson(const JsonValue& json, const std::string& source) {
  const Fields top(json, source + ": scene");
  const std::string format = top.text("format", "");
  require(format == "jetddp-scene-1", source,
          ": expected a scene of format 'jetddp-scene-1', got '", format, "'");
  Scene s;
  s.title = top.text("title", "");
  const auto& frames = top.list("frames");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Fields f(frames[i], item(top.name("frames"), i));
    SceneFrame frame;
    frame.name = f.text("name", "");
    frame.parent = f.index("parent", -1);
    frame.origin_position = f.vector("origin_position", Eigen::Vector3d::Zero());
    if (const JsonValue* q = f.find("origin_quaternion")) {
      const auto& c = q->array(f.name("origin_quaternion"));
      require(c.size() == 4, f.name("origin_quaternion"), ": expected 4 numbers (x y z w), got ",
              c.size());
      frame.origin_rotation =
          Eigen::Quaterniond(c[3].number(), c[0].number(), c[1].number(), c[2].number());
    }
    if (const JsonValue* j = f.find("joint")) {
      const Fields joint(*j, f.name("joint"));
      frame.joint.type = jointType(joint.text("type", "fixed"), joint.name("type"));
      for (const JsonValue& v : joint.list("states"))
        frame.joint.states.push_back(Fields::integer(v, joint.name("states")));
      frame.joint.axis = joint.vector("axis", Eigen::Vector3d::UnitX());
      frame.joint.scale = joint.number("scale", 1.0);
      frame.joint.offset = joint.number("offset", 0.0);
    }
    s.frames.push_back(frame);
  }
  const auto& shapes = top.list("shapes");
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Fields f(shapes[i], item(top.name("shapes"), i));
    SceneShape shape;
    const std::string type = f.text("type", "");
    if (type == "box")
      shape.type = SceneShape::Type::Box;
    else if (type == "sphere")
      shape.type = SceneShape::Type::Sphere;
    else if (type == "cylinder")
      shape.type = SceneShape::Type::Cylinder;
    else if (type == "capsule")
      shape.type = SceneShape::Type::Capsule;
    else
      throw InvalidInput(concat(f.name("type"), ": unknown shape type '", type,
                                "' (expected box, sphere, cylinder or capsule)"));
    shape.frame = f.index("frame", -1);
    shape.center = f.vector("center", shape.center);
    shape.size = f.vector("size", shape.size);
    shape.from = f.vector("from", shape.from);
    shape.to = f.vector("to", shape.to);
    shape.radius = f.number("radius", shape.radius);
    shape.colour = f.text("colour", shape.colour);
    shape.opacity = f.number("opacity", 1.0);
    shape.control = f.index("control", -1);
    s.shapes.push_back(shape);
  }
  const auto& effectors = top.list("effectors");
  for (std::size_t i = 0; i < effectors.size(); ++i) {
    const Fields f(effectors[i], item(top.name("effectors"), i));
    SceneEffector e;
    const std::string type = f.text("type", "");
    if (type == "plume")
      e.type = SceneEffector::Type::Plume;
    else if (type == "rotor")
      e.type = SceneEffector::Type::Rotor;
    else if (type == "arrow")
      e.type = SceneEffector::Type::Arrow;
    else
      throw InvalidInput(concat(f.name("type"), ": unknown effector type '", type,
                                "' (expected plume, rotor or arrow)"));
    e.frame = f.index("frame", -1);
    e.control = f.index("control", 0);
    e.position = f.vector("position", e.position);
    e.direction = f.vector("direction", e.direction);
    e.max = f.number("max", e.max);
    e.length = f.number("length", e.length);
    e.radius = f.number("radius", e.radius);
    s.effectors.push_back(e);
  }
  const auto& markers = top.list("markers");
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const Fields f(markers[i], item(top.name("markers"), i));
    s.markers.push_back({f.index("frame", -1), f.vector("position", Eigen::Vector3d::Zero()),
                         f.number("radius", 0.05), f.text("colour", "#2ca02c"),
                         f.text("label", "")});
  }
  const auto& paths = top.list("paths");
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Fields f(paths[i], item(top.name("paths"), i));
    ScenePath p;
    const auto& points = f.list("points");
    for (std::size_t k = 0; k < points.size(); ++k)
      p.points.push_back(Fields::vector3(points[k], item(f.name("points"), k)));
    p.colour = f.text("colour", p.colour);
    s.paths.push_back(p);
  }
  for (const JsonValue& v : top.list("traces"))
    s.traces.push_back(Fields::integer(v, top.name("traces")));
  s.grid = top.flag("grid", s.grid);
  s.grid_size = top.number("grid_size", s.grid_size);
  s.grid_height = top.number("grid_height", s.grid_height);
  s.view_direction = top.vector("view_direction", s.view_direction);
  s.min_view = top.number("min_view", s.min_view);
  return s;
}

}  // namespace jetddp
