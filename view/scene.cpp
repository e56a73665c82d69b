#include "view/scene.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "io/json_writer.hpp"

namespace jetddp {

SceneJoint SceneJoint::floatingRpy(int first) {
  SceneJoint j;
  j.type = Type::FloatingRpy;
  for (int i = 0; i < 6; ++i) j.states.push_back(first + i);
  return j;
}

SceneJoint SceneJoint::floatingQuaternion(int first) {
  SceneJoint j;
  j.type = Type::FloatingQuaternion;
  for (int i = 0; i < 7; ++i) j.states.push_back(first + i);
  return j;
}

const char* to_string(SceneJoint::Type type) {
  switch (type) {
    case SceneJoint::Type::Fixed: return "fixed";
    case SceneJoint::Type::Revolute: return "revolute";
    case SceneJoint::Type::Prismatic: return "prismatic";
    case SceneJoint::Type::Planar: return "planar";
    case SceneJoint::Type::FloatingRpy: return "floating_rpy";
    case SceneJoint::Type::FloatingQuaternion: return "floating_quaternion";
  }
  return "unknown";
}

namespace {

const char* shapeName(SceneShape::Type type) {
  switch (type) {
    case SceneShape::Type::Box: return "box";
    case SceneShape::Type::Sphere: return "sphere";
    case SceneShape::Type::Cylinder: return "cylinder";
    case SceneShape::Type::Capsule: return "capsule";
  }
  return "unknown";
}

const char* effectorName(SceneEffector::Type type) {
  switch (type) {
    case SceneEffector::Type::Plume: return "plume";
    case SceneEffector::Type::Rotor: return "rotor";
    case SceneEffector::Type::Arrow: return "arrow";
  }
  return "unknown";
}

std::size_t expectedStates(SceneJoint::Type type) {
  switch (type) {
    case SceneJoint::Type::Fixed: return 0;
    case SceneJoint::Type::Revolute:
    case SceneJoint::Type::Prismatic: return 1;
    case SceneJoint::Type::Planar: return 3;
    case SceneJoint::Type::FloatingRpy: return 6;
    case SceneJoint::Type::FloatingQuaternion: return 7;
  }
  return 0;
}

std::string vec(const Eigen::Vector3d& v) {
  return "[" + JsonWriter::number(v.x()) + ", " + JsonWriter::number(v.y()) + ", " +
         JsonWriter::number(v.z()) + "]";
}

std::string list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ",\n" : "") + items[i];
  return out + "]";
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Colours are "#rgb" or "#rrggbb": what every browser reads the same way.
void requireColour(const std::string& colour, const std::string& what) {
  bool ok = (colour.size() == 4 || colour.size() == 7) && colour[0] == '#';
  for (std::size_t i = 1; ok && i < colour.size(); ++i)
    ok = std::isxdigit(static_cast<unsigned char>(colour[i])) != 0;
  require(ok, "scene: ", what, ": colour '", colour, "', expected #rgb or #rrggbb");
}

}  // namespace

int Scene::addFrame(const std::string& name, int parent, const SceneJoint& joint,
                    const Eigen::Vector3d& origin_position, const SceneRotation& origin_rotation) {
  frames.push_back({name, parent, joint, origin_position, origin_rotation});
  return static_cast<int>(frames.size()) - 1;
}

namespace {
// A shape of `type` in `frame`; the caller sets its geometry.
SceneShape shapeIn(SceneShape::Type type, int frame, const std::string& colour, int control) {
  SceneShape s;
  s.type = type;
  s.frame = frame;
  s.colour = colour;
  s.control = control;
  return s;
}
}  // namespace

int Scene::addBox(int frame, const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                  const std::string& colour, int control) {
  SceneShape s = shapeIn(SceneShape::Type::Box, frame, colour, control);
  s.center = center;
  s.size = size;
  shapes.push_back(s);
  return static_cast<int>(shapes.size()) - 1;
}

int Scene::addSphere(int frame, const Eigen::Vector3d& center, double radius,
                     const std::string& colour, int control) {
  SceneShape s = shapeIn(SceneShape::Type::Sphere, frame, colour, control);
  s.center = center;
  s.radius = radius;
  shapes.push_back(s);
  return static_cast<int>(shapes.size()) - 1;
}

int Scene::addCylinder(int frame, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       double radius, const std::string& colour, int control) {
  SceneShape s = shapeIn(SceneShape::Type::Cylinder, frame, colour, control);
  s.from = from;
  s.to = to;
  s.radius = radius;
  shapes.push_back(s);
  return static_cast<int>(shapes.size()) - 1;
}

int Scene::addCapsule(int frame, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                      double radius, const std::string& colour, int control) {
  const int i = addCylinder(frame, from, to, radius, colour, control);
  shapes[static_cast<std::size_t>(i)].type = SceneShape::Type::Capsule;
  return i;
}

namespace {
SceneEffector effector(SceneEffector::Type type, int frame, const Eigen::Vector3d& position,
                       const Eigen::Vector3d& direction, int control, double max, double length,
                       double radius) {
  SceneEffector e;
  e.type = type;
  e.frame = frame;
  e.position = position;
  e.direction = direction;
  e.control = control;
  e.max = max;
  e.length = length;
  e.radius = radius;
  return e;
}
}  // namespace

int Scene::addPlume(int frame, const Eigen::Vector3d& position,
                    const Eigen::Vector3d& push_direction, int control, double max, double length,
                    double radius) {
  effectors.push_back(effector(SceneEffector::Type::Plume, frame, position, push_direction, control,
                               max, length, radius));
  return static_cast<int>(effectors.size()) - 1;
}

int Scene::addRotor(int frame, const Eigen::Vector3d& position, const Eigen::Vector3d& normal,
                    int control, double max, double length, double radius) {
  effectors.push_back(
      effector(SceneEffector::Type::Rotor, frame, position, normal, control, max, length, radius));
  return static_cast<int>(effectors.size()) - 1;
}

int Scene::addArrow(int frame, const Eigen::Vector3d& position, const Eigen::Vector3d& direction,
                    int control, double max, double length, double radius) {
  effectors.push_back(effector(SceneEffector::Type::Arrow, frame, position, direction, control, max,
                               length, radius));
  return static_cast<int>(effectors.size()) - 1;
}

int Scene::addMarker(int frame, const Eigen::Vector3d& position, double radius,
                     const std::string& colour, const std::string& label) {
  markers.push_back({frame, position, radius, colour, label});
  return static_cast<int>(markers.size()) - 1;
}

void Scene::validate(int nx, int nu) const {
  const int nframes = static_cast<int>(frames.size());
  auto frameRef = [&](int frame, const std::string& what, int limit) {
    require(frame >= -1 && frame < limit, "scene: ", what, " is in frame ", frame,
            ", expected -1 (the world) to ", limit - 1);
  };
  for (int f = 0; f < nframes; ++f) {
    const SceneFrame& fr = frames[static_cast<std::size_t>(f)];
    const std::string what = concat("frame '", fr.name, "'");
    require(fr.parent >= -1 && fr.parent < f, "scene: ", what, " has parent ", fr.parent,
            ", expected -1 (the world) or a frame added before it (< ", f, ")");
    const std::size_t want = expectedStates(fr.joint.type);
    require(fr.joint.states.size() == want, "scene: ", what, ": a ", to_string(fr.joint.type),
            " joint reads ", want, " states, got ", fr.joint.states.size());
    for (int s : fr.joint.states)
      require(s >= 0 && s < nx, "scene: ", what, " reads state ", s, ", expected 0 to ", nx - 1);
    require(finite(fr.origin_position) && fr.origin_rotation.coeffs().allFinite() &&
                std::abs(fr.origin_rotation.norm() - 1.0) < 1e-6,
            "scene: ", what, ": its origin must be finite with a unit quaternion");
    if (fr.joint.type == SceneJoint::Type::Revolute || fr.joint.type == SceneJoint::Type::Prismatic)
      require(finite(fr.joint.axis) && fr.joint.axis.norm() > 0.0, "scene: ", what,
              ": the joint axis must be finite and non-zero");
    require(std::isfinite(fr.joint.scale) && std::isfinite(fr.joint.offset), "scene: ", what,
            ": scale and offset must be finite");
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const SceneShape& s = shapes[i];
    const std::string what = concat("shape ", i, " (", shapeName(s.type), ")");
    frameRef(s.frame, what, nframes);
    require(s.control >= -1 && s.control < nu, "scene: ", what, " is coloured by control ",
            s.control, ", expected -1 (none) or 0 to ", nu - 1);
    require(finite(s.center) && finite(s.from) && finite(s.to), "scene: ", what,
            ": its points must be finite");
    require(s.opacity > 0.0 && s.opacity <= 1.0, "scene: ", what,
            ": opacity must be in (0, 1], got ", s.opacity);
    requireColour(s.colour, what);
    if (s.type == SceneShape::Type::Box)
      require(finite(s.size) && (s.size.array() > 0.0).all(), "scene: ", what,
              ": its sizes must be > 0");
    else
      require(std::isfinite(s.radius) && s.radius > 0.0, "scene: ", what,
              ": its radius must be > 0, got ", s.radius);
  }
  for (std::size_t i = 0; i < effectors.size(); ++i) {
    const SceneEffector& e = effectors[i];
    const std::string what = concat("effector ", i, " (", effectorName(e.type), ")");
    frameRef(e.frame, what, nframes);
    require(e.control >= 0 && e.control < nu, "scene: ", what, " shows control ", e.control,
            ", expected 0 to ", nu - 1);
    require(finite(e.position) && finite(e.direction) && e.direction.norm() > 0.0, "scene: ", what,
            ": position and direction must be finite, the direction non-zero");
    require(std::isfinite(e.max) && e.max >= 0.0, "scene: ", what,
            ": max must be >= 0 (0: the run's largest |u|), got ", e.max);
    require(std::isfinite(e.length) && e.length > 0.0 && std::isfinite(e.radius) && e.radius > 0.0,
            "scene: ", what, ": length and radius must be > 0");
  }
  for (std::size_t i = 0; i < markers.size(); ++i) {
    frameRef(markers[i].frame, concat("marker ", i), nframes);
    require(finite(markers[i].position) && markers[i].radius > 0.0, "scene: marker ", i,
            ": a finite position and a radius > 0");
    requireColour(markers[i].colour, concat("marker ", i));
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (const auto& p : paths[i].points)
      require(finite(p), "scene: path ", i, " has a non-finite point");
    requireColour(paths[i].colour, concat("path ", i));
  }
  require(std::isfinite(grid_size) && grid_size > 0.0 && std::isfinite(grid_height),
          "scene: grid_size must be > 0 and grid_height finite");
  require(std::isfinite(min_view) && min_view > 0.0, "scene: min_view must be > 0, got ", min_view);
  require(finite(view_direction) && view_direction.norm() > 0.0,
          "scene: view_direction must be finite and non-zero");
  for (int t : traces)
    require(t >= 0 && t < nframes, "scene: trace of frame ", t, ", expected 0 to ", nframes - 1);
}

std::string sceneJson(const Scene& scene) {
  std::vector<std::string> frames, shapes, effectors, markers, paths;
  for (const SceneFrame& f : scene.frames) {
    JsonWriter joint;
    joint.field("type", to_string(f.joint.type));
    std::vector<double> states(f.joint.states.begin(), f.joint.states.end());
    joint.field("states", states);
    joint.rawField("axis", vec(f.joint.axis));
    joint.field("scale", f.joint.scale).field("offset", f.joint.offset);
    JsonWriter w;
    w.field("name", f.name).field("parent", f.parent).rawField("joint", joint.str());
    w.rawField("origin_position", vec(f.origin_position));
    const SceneRotation& q = f.origin_rotation;
    w.field("origin_quaternion", std::vector<double>{q.x(), q.y(), q.z(), q.w()});
    frames.push_back(w.str());
  }
  for (const SceneShape& s : scene.shapes) {
    JsonWriter w;
    w.field("type", shapeName(s.type)).field("frame", s.frame);
    if (s.type == SceneShape::Type::Box) w.rawField("size", vec(s.size));
    if (s.type == SceneShape::Type::Box || s.type == SceneShape::Type::Sphere)
      w.rawField("center", vec(s.center));
    if (s.type == SceneShape::Type::Cylinder || s.type == SceneShape::Type::Capsule)
      w.rawField("from", vec(s.from)).rawField("to", vec(s.to));
    if (s.type != SceneShape::Type::Box) w.field("radius", s.radius);
    w.field("colour", s.colour).field("opacity", s.opacity).field("control", s.control);
    shapes.push_back(w.str());
  }
  for (const SceneEffector& e : scene.effectors) {
    JsonWriter w;
    w.field("type", effectorName(e.type)).field("frame", e.frame).field("control", e.control);
    w.rawField("position", vec(e.position)).rawField("direction", vec(e.direction));
    w.field("max", e.max).field("length", e.length).field("radius", e.radius);
    effectors.push_back(w.str());
  }
  for (const SceneMarker& m : scene.markers) {
    JsonWriter w;
    w.field("frame", m.frame).rawField("position", vec(m.position)).field("radius", m.radius);
    w.field("colour", m.colour).field("label", m.label);
    markers.push_back(w.str());
  }
  for (const ScenePath& p : scene.paths) {
    std::vector<std::string> points;
    for (const auto& x : p.points) points.push_back(vec(x));
    JsonWriter w;
    w.rawField("points", list(points)).field("colour", p.colour);
    paths.push_back(w.str());
  }
  JsonWriter w;
  w.field("format", "jetddp-scene-1").field("title", scene.title);
  w.rawField("frames", list(frames)).rawField("shapes", list(shapes));
  w.rawField("effectors", list(effectors)).rawField("markers", list(markers));
  w.rawField("paths", list(paths));
  w.field("traces", std::vector<double>(scene.traces.begin(), scene.traces.end()));
  w.field("grid", scene.grid).field("grid_size", scene.grid_size);
  w.field("grid_height", scene.grid_height);
  w.rawField("view_direction", vec(scene.view_direction)).field("min_view", scene.min_view);
  return w.str();
}

}  // namespace jetddp
